// When a loop is worth the threads.
#pragma once

#include <cstdint>

namespace mixquad {

// Loops over fewer items run on one thread (OpenMP's `if` clause): a parallel region wakes the
// other threads, and on a loaded machine waits up to a scheduler slice for them. Measured: a
// mesh of 100 elements took 15-100 ms on two threads beside another busy process, 5 ms on one.
constexpr std::int64_t kMinParallelItems = 1 << 15;

}  // namespace mixquad
