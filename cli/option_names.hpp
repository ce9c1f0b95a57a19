// Library messages name the setting they are about by its field name ("starts",
// "velocity_floor_mm_s"), as a scenario or campaign file would; a command that filled those
// settings from its options names them as the user typed them. This maps one onto the other.
#pragma once
#include <functional>
#include <map>
#include <string>

namespace vibcon::cli {

using OptionNames = std::map<std::string, std::string>;  // field -> option ("starts" -> "--starts")

// The message with every whole-word occurrence of a field replaced by its option.
std::string with_option_names(const std::string& message, const OptionNames& names);

// Runs `work`; an InputError it throws is thrown again with the options' names.
void naming_options(const OptionNames& names, const std::function<void()>& work);

}  // namespace vibcon::cli
