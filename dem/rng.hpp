// Counter-based random numbers: each value is a hash of (seed, stream, particle id, counter),
// so what a particle draws never depends on thread count, draw order or where a run resumed.
#pragma once
#include <cstdint>

namespace vibcon::dem {

inline std::uint64_t mix64(std::uint64_t z) {  // splitmix64 finaliser
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Streams keep unrelated uses apart.
enum class RngStream : std::uint64_t { Jitter = 1, Radius = 2, Shuffle = 3 };

// Uniform in [0, 1) with 53 random bits.
inline double uniform01(std::uint64_t seed, RngStream stream, std::uint64_t id, std::uint64_t counter) {
  std::uint64_t h = mix64(seed ^ 0x9e3779b97f4a7c15ULL);
  h = mix64(h ^ static_cast<std::uint64_t>(stream));
  h = mix64(h ^ id);
  h = mix64(h ^ counter);
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

}  // namespace vibcon::dem
