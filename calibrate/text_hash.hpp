// FNV-1a 64 of a text as 16 hex digits: the same hash core uses for scenarios, here for
// datasets and campaign cache keys.
#pragma once
#include <cstdint>
#include <iomanip>
#include <sstream>
#include <string>

namespace vibcon::calibrate {

inline std::string text_hash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  std::ostringstream out;
  out << std::hex << std::setw(16) << std::setfill('0') << h;
  return out.str();
}

}  // namespace vibcon::calibrate
