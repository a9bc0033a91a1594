#pragma once
// Counter-based random numbers: every pixel draws its own noise from (seed, pixel), so a frame is
// the same whatever the number of threads or the order rows are rendered in.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <utility>

namespace pdk::capture_virtual {

/// SplitMix64 finaliser: a well-mixed 64-bit value from any 64-bit input.
inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// Two independent standard normal values for pixel `index` of the frame seeded by `seed`.
inline std::pair<double, double> pixelGaussians(std::uint64_t seed, std::uint64_t index) {
  const std::uint64_t a = mix64(seed ^ mix64(2 * index));
  const std::uint64_t b = mix64(seed ^ mix64(2 * index + 1));
  // Uniforms in (0, 1]: never 0, so the logarithm is finite.
  const double u1 = (static_cast<double>(a >> 11) + 1.0) * 0x1.0p-53;
  const double u2 = static_cast<double>(b >> 11) * 0x1.0p-53;
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double t = 2.0 * std::numbers::pi * u2;
  return {r * std::cos(t), r * std::sin(t)};
}

}  // namespace pdk::capture_virtual
