#pragma once
// Runs a loop body over [0, count) on a few threads that pull indices from a shared counter.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace pdk::capture_virtual {

/// Calls `body(i)` for every i in [0, count) on up to `threads` threads (the caller's included).
/// `body` must be safe to run concurrently for different i.
template <class Body>
void parallelFor(std::size_t count, int threads, const Body& body) {
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < count; i = next++) body(i);
  };
  const auto helpers = static_cast<std::size_t>(std::max(1, threads)) - 1;
  std::vector<std::jthread> pool;
  pool.reserve(std::min(helpers, count));
  for (std::size_t t = 0; t < helpers && t + 1 < count; ++t) pool.emplace_back(work);
  work();
}

}  // namespace pdk::capture_virtual
