// Recursive difference of two JSON objects.
#include "core/json_difference.hpp"

namespace vibcon {

nlohmann::json difference_from(const nlohmann::json& value, const nlohmann::json& reference) {
  if (!value.is_object() || !reference.is_object()) return value;
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [key, v] : value.items()) {
    const auto it = reference.find(key);
    if (it == reference.end()) {
      out[key] = v;
    } else if (v.is_object() && it->is_object()) {
      nlohmann::json inner = difference_from(v, *it);
      if (!inner.empty()) out[key] = std::move(inner);
    } else if (v != *it) {
      out[key] = v;
    }
  }
  return out;
}

}  // namespace vibcon
