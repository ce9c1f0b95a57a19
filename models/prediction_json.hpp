// A model's result as JSON: the one writer (predict --json, optimize's results) and the one
// reader (golden outputs, scripts' files read back). The trajectory is not part of it: it is
// written as CSV beside (cli/result_output.hpp).
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "models/model.hpp"

namespace vibcon {

nlohmann::json to_json(const Prediction& p);
// std::runtime_error naming `where` and the key for a missing or mistyped field, or a value
// outside its range (a state other than 1-3, a stick fraction outside [0, 1]).
Prediction prediction_from_json(const nlohmann::json& j, const std::string& where);

}  // namespace vibcon
