// Nearest option names for a misspelled flag.
#include "cli/option_suggestion.hpp"

#include <algorithm>

namespace vibcon::cli {

namespace {

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

const CLI::App* innermost_command(const CLI::App& app) {
  const CLI::App* current = &app;
  for (bool deeper = true; deeper;) {
    deeper = false;
    for (const CLI::App* sub : current->get_subcommands())
      if (sub->parsed()) {
        current = sub;
        deeper = true;
        break;
      }
  }
  return current;
}

}  // namespace

std::vector<std::string> closest_options(const std::vector<std::string>& known, const std::string& given) {
  std::vector<std::string> starting;
  for (const auto& k : known)
    if (k.size() > given.size() && k.compare(0, given.size(), given) == 0) starting.push_back(k);
  if (!starting.empty()) return starting;
  // Typing slips: a few letters wrong, missing or swapped, for names of any length.
  const size_t allowed = std::max<size_t>(2, given.size() / 4);
  size_t best = allowed + 1;
  std::vector<std::string> closest;
  for (const auto& k : known) {
    const size_t d = edit_distance(k, given);
    if (d < best) {
      best = d;
      closest = {k};
    } else if (d == best) {
      closest.push_back(k);
    }
  }
  return closest;
}

std::vector<std::string> long_options(const CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::Option* o : command.get_options())
    for (const auto& n : o->get_lnames()) names.push_back("--" + n);
  return names;
}

namespace {

// "--frequency-hz" -> {"--frequencies-hz", "--frequency-hzs"}: each word made plural in turn,
// the names under which a command takes a list of what the option gives one of.
std::vector<std::string> plural_forms(const std::string& option) {
  std::vector<std::string> forms;
  for (size_t start = 2; start < option.size();) {
    size_t end = option.find('-', start);
    if (end == std::string::npos) end = option.size();
    const std::string word = option.substr(start, end - start);
    const bool y = word.size() > 1 && word.back() == 'y';
    const std::string plural = y ? word.substr(0, word.size() - 1) + "ies" : word + "s";
    forms.push_back(option.substr(0, start) + plural + option.substr(end));
    start = end + 1;
  }
  return forms;
}

// For an option of one value given a list or a range ("--amplitude-mm 0.1:1:0.1" on sweep),
// the command's option that takes the list.
std::string list_option_hints(const std::vector<std::string>& known, const std::vector<std::string>& arguments) {
  std::string out;
  for (size_t i = 0; i + 1 < arguments.size(); ++i) {
    const std::string& given = arguments[i];
    const std::string& value = arguments[i + 1];
    if (std::find(known.begin(), known.end(), given) == known.end()) continue;
    if (value.find(':') == std::string::npos && value.find(',') == std::string::npos) continue;
    for (const std::string& plural : plural_forms(given))
      if (std::find(known.begin(), known.end(), plural) != known.end())
        out += "vibcon: " + given + " takes one value; a list or a range goes to " + plural + " (" + plural + " " + value + ")\n";
  }
  return out;
}

}  // namespace

std::string option_suggestions(const CLI::App& app, const std::vector<std::string>& arguments) {
  const CLI::App* command = innermost_command(app);
  const std::vector<std::string> known = long_options(*command);
  std::string out;
  for (const auto& argument : arguments) {
    if (argument.size() < 3 || argument.compare(0, 2, "--") != 0) continue;
    const std::string given = argument.substr(0, argument.find('='));
    if (std::find(known.begin(), known.end(), given) != known.end()) continue;
    const std::vector<std::string> close = closest_options(known, given);
    if (close.empty()) continue;
    out += "vibcon: " + given + " is not an option of " +
           (command->get_parent() ? "`vibcon " + command->get_name() + "`" : std::string("vibcon")) +
           "; did you mean ";
    for (size_t i = 0; i < close.size(); ++i) out += (i ? (i + 1 == close.size() ? " or " : ", ") : "") + close[i];
    out += "?\n";
  }
  return out + list_option_hints(known, arguments);
}

}  // namespace vibcon::cli
