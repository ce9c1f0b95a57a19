// A stable 64-bit FNV-1a hash of text as 16 hex digits: the key of caches (settled heaps,
// campaign runs) and the scenario hash of provenance. Stable across platforms and builds.
#pragma once
#include <cstdint>
#include <iomanip>
#include <sstream>
#include <string>

namespace vibcon {

inline std::string text_hash_hex(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  std::ostringstream out;
  out << std::hex << std::setw(16) << std::setfill('0') << h;
  return out.str();
}

}  // namespace vibcon
