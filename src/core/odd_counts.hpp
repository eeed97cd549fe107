// Crossing parity: the values that occur an odd number of times in a list (the loops, regions
// or cycles a ray from a point crosses oddly often are those around the point).
#pragma once

#include <algorithm>
#include <vector>

namespace mixquad {

// The values occurring an odd number of times in `values`, in increasing order.
template <class T>
std::vector<T> odd_counts(std::vector<T> values) {
  std::sort(values.begin(), values.end());
  std::vector<T> odd;
  for (std::size_t i = 0; i < values.size();) {
    std::size_t j = i;
    while (j < values.size() && values[j] == values[i]) ++j;
    if ((j - i) % 2 == 1) odd.push_back(values[i]);
    i = j;
  }
  return odd;
}

}  // namespace mixquad
