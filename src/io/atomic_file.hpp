// Writes a file through a temporary beside it, renamed over the target on commit(), so a
// failed or interrupted run never leaves a truncated or half-written output (and never
// damages an existing file of that name).
#pragma once

#include <fstream>
#include <ostream>
#include <string>

namespace mixquad::detail {

class AtomicFile {
 public:
  // Opens TARGET.tmp.<pid>; throws std::runtime_error "cannot write TARGET: reason".
  explicit AtomicFile(std::string target);
  ~AtomicFile();  // removes the temporary unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  // Flushes, checks every write went through, closes and renames over the target.
  void commit();

 private:
  [[noreturn]] void fail(const std::string& reason) const;

  std::string target_;
  std::string temp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace mixquad::detail
