// The default bound on the mesh size: what this machine's memory holds.
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <string>

#include "mixquad/options.hpp"

namespace mixquad {

namespace {

// The memory this process may use: the machine's, or its control group's limit where lower.
std::size_t usable_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  std::size_t bytes = pages > 0 && page > 0 ? static_cast<std::size_t>(pages) * static_cast<std::size_t>(page) : 0;
  std::ifstream limit("/sys/fs/cgroup/memory.max");
  std::string text;
  if (limit >> text && !text.empty() && text.find_first_not_of("0123456789") == std::string::npos) {
    const std::size_t cgroup = std::stoull(text);
    if (cgroup > 0) bytes = bytes ? std::min(bytes, cgroup) : cgroup;
  }
  return bytes;
}

}  // namespace

// Every Options asks (its member's default): the memory is looked up once.
std::size_t default_max_elements() {
  static const std::size_t bound = [] {
    const std::size_t memory = usable_memory_bytes();
    if (memory == 0) return kMinDefaultMaxElements;
    return std::clamp(memory / 10 * 8 / kPeakBytesPerElement, kMinDefaultMaxElements, kMaxElementsLimit);
  }();
  return bound;
}

}  // namespace mixquad
