#include "atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace mixquad::detail {
namespace {

// errno is not guaranteed to be set by iostreams; say so rather than print "Success".
std::string last_error(const char* fallback) {
  return errno != 0 ? std::strerror(errno) : fallback;
}

}  // namespace

AtomicFile::AtomicFile(std::string target)
    : target_(std::move(target)), temp_(target_ + ".tmp." + std::to_string(::getpid())) {
  errno = 0;
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) fail(last_error("cannot create the temporary file"));
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::remove(temp_.c_str());
}

void AtomicFile::commit() {
  errno = 0;
  out_.flush();
  if (!out_) fail(last_error("write error"));
  out_.close();
  if (!out_) fail(last_error("write error on close"));
  if (std::rename(temp_.c_str(), target_.c_str()) != 0) fail(last_error("rename failed"));
  committed_ = true;
}

void AtomicFile::fail(const std::string& reason) const {
  throw std::runtime_error("cannot write " + target_ + ": " + reason);
}

}  // namespace mixquad::detail
