// Reading the keys of one JSON object of a result file, naming the file, the kind of object
// and the key when one is missing or of the wrong type (std::runtime_error: a result file is
// output vibcon wrote, not the user's input).
#pragma once
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace vibcon {

struct JsonFields {
  const nlohmann::json& j;
  const std::string& where;  // the file
  const char* what;          // "DEM result", "model result"

  const nlohmann::json& at(const char* key) const {
    if (!j.contains(key)) throw std::runtime_error(where + ": " + what + " without \"" + key + "\"");
    return j.at(key);
  }
  template <class T>
  T get(const char* key) const {
    try {
      return at(key).get<T>();
    } catch (const nlohmann::json::exception&) {
      throw std::runtime_error(where + ": " + what + " key \"" + key + "\" holds " + at(key).dump() +
                               ", not the expected type");
    }
  }
  template <class T>
  T get_or(const char* key, T fallback) const {
    return j.contains(key) ? get<T>(key) : fallback;
  }
};

}  // namespace vibcon
