// Sorting on the threads OpenMP has (GCC's parallel mode), one thread without OpenMP.
#pragma once

#include <algorithm>
#include <vector>
#if defined(_OPENMP) && defined(__GLIBCXX__)
#include <parallel/algorithm>
#endif

namespace mixquad {

// The result is std::sort's whatever the thread count, for a comparison under which equal
// elements are identical (a total order on the values): nothing else may depend on it.
template <class T>
void parallel_sort(std::vector<T>& v) {
#if defined(_OPENMP) && defined(__GLIBCXX__)
  __gnu_parallel::sort(v.begin(), v.end());
#else
  std::sort(v.begin(), v.end());
#endif
}

}  // namespace mixquad
