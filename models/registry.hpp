// The one list of reduced models. A new model is a new file pair plus one line in registry.cpp.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "models/model.hpp"

namespace vibcon {

const std::vector<std::unique_ptr<Model>>& all_models();
// InputError listing the known names when `name` is not one of them.
const Model& find_model(const std::string& name);
std::vector<std::string> model_names();

}  // namespace vibcon
