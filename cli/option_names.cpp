// Field names in library messages onto the command's option names.
#include "cli/option_names.hpp"

#include <cctype>

#include "core/input_error.hpp"

namespace vibcon::cli {

namespace {
bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'; }
}  // namespace

std::string with_option_names(const std::string& message, const OptionNames& names) {
  std::string out;
  size_t i = 0;
  while (i < message.size()) {
    if (!word_char(message[i])) {
      out += message[i++];
      continue;
    }
    size_t j = i;
    while (j < message.size() && word_char(message[j])) ++j;
    const std::string word = message.substr(i, j - i);
    const auto it = names.find(word);
    out += it == names.end() ? word : it->second;
    i = j;
  }
  return out;
}

void naming_options(const OptionNames& names, const std::function<void()>& work) {
  try {
    work();
  } catch (const InputError& e) {
    throw InputError(with_option_names(e.what(), names));
  }
}

}  // namespace vibcon::cli
