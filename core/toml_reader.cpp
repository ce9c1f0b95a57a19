// Strict TOML table access with clear messages.
#include "core/toml_reader.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <filesystem>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/input_error.hpp"

namespace vibcon {

namespace {
// Edit distance, to suggest the intended key for a misspelled one.
size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}
// toml11 stores a number too large for its type as the type's largest value (an integer
// literal of 20 digits as 9223372036854775807, 1e309 as 1.797e308): such a value is refused
// here rather than read as a silently different number.
bool overflowed(const toml::value& v) {
  if (v.is_integer())
    return v.as_integer() == std::numeric_limits<std::int64_t>::max() ||
           v.as_integer() == std::numeric_limits<std::int64_t>::min();
  if (v.is_floating()) return std::abs(v.as_floating()) == std::numeric_limits<double>::max();
  return false;
}

}  // namespace

TomlTable::TomlTable(const toml::value& table, std::string file, std::string table_name)
    : file_(std::move(file)), table_name_(std::move(table_name)) {
  if (!table.is_table())
    throw InputError(file_ + ": [" + table_name_ + "] must be a table");
  for (const auto& [k, v] : table.as_table()) values_.emplace(k, v);
}

std::string TomlTable::field(const std::string& key) const {
  return table_name_.empty() ? key : table_name_ + "." + key;
}

std::string TomlTable::where(const std::string& key) const {
  return file_ + ": " + field(key);
}

bool TomlTable::has(const std::string& key) const { return values_.count(key) > 0; }

const toml::value* TomlTable::find(const std::string& key) {
  asked_.insert(key);
  auto it = values_.find(key);
  return it == values_.end() ? nullptr : &it->second;
}

std::optional<double> TomlTable::optional_number(const std::string& key) {
  const toml::value* v = find(key);
  if (!v) return std::nullopt;
  if (overflowed(*v)) throw InputError(where(key) + ": the number is too large to be represented");
  double x;
  if (v->is_floating()) x = v->as_floating();
  else if (v->is_integer()) x = static_cast<double>(v->as_integer());
  else throw InputError(where(key) + " must be a number");
  if (!std::isfinite(x)) throw InputError(where(key) + " = " + std::to_string(x) + ": must be a finite number");
  return x;
}

double TomlTable::number(const std::string& key, double fallback) {
  return optional_number(key).value_or(fallback);
}

std::vector<double> TomlTable::numbers(const std::string& key) {
  const toml::value* v = find(key);
  std::vector<double> out;
  if (!v) return out;
  if (!v->is_array()) throw InputError(where(key) + " must be an array of numbers");
  for (const auto& item : v->as_array()) {
    if (overflowed(item)) throw InputError(where(key) + ": a number is too large to be represented");
    double x;
    if (item.is_floating()) x = item.as_floating();
    else if (item.is_integer()) x = static_cast<double>(item.as_integer());
    else throw InputError(where(key) + " must be an array of numbers");
    if (!std::isfinite(x)) throw InputError(where(key) + ": every value must be finite");
    out.push_back(x);
  }
  return out;
}

long TomlTable::integer(const std::string& key, long fallback) {
  const toml::value* v = find(key);
  if (!v) return fallback;
  if (!v->is_integer()) throw InputError(where(key) + " must be a whole number");
  if (overflowed(*v)) throw InputError(where(key) + ": the number is too large to be represented");
  return static_cast<long>(v->as_integer());
}

std::string TomlTable::string(const std::string& key, const std::string& fallback) {
  const toml::value* v = find(key);
  if (!v) return fallback;
  if (!v->is_string()) throw InputError(where(key) + " must be a string");
  return v->as_string().str;
}

bool TomlTable::boolean(const std::string& key, bool fallback) {
  const toml::value* v = find(key);
  if (!v) return fallback;
  if (!v->is_boolean()) throw InputError(where(key) + " must be true or false");
  return v->as_boolean();
}

TomlTable TomlTable::table(const std::string& key) {
  const toml::value* v = find(key);
  if (!v) return TomlTable(toml::value(toml::table{}), file_, field(key));
  if (!v->is_table()) throw InputError(where(key) + " must be a table [" + field(key) + "]");
  return TomlTable(*v, file_, field(key));
}

std::set<std::string> TomlTable::keys() const {
  std::set<std::string> out;
  for (const auto& kv : values_) out.insert(kv.first);
  return out;
}

void TomlTable::reject_unknown_keys() const {
  for (const auto& [key, value] : values_) {
    if (asked_.count(key)) continue;
    std::string best;
    size_t best_d = 4;  // suggest only close matches
    for (const auto& known : asked_) {
      const size_t d = edit_distance(key, known);
      if (d < best_d) { best_d = d; best = known; }
    }
    std::string msg = where(key) + ": unknown key";
    if (!best.empty()) msg += " (did you mean '" + best + "'?)";
    throw InputError(msg);
  }
}

namespace {

// One pass over the text as TOML's lexer sees it (strings, comments, brackets), refusing
// nesting and dotted keys beyond the limits. Exact enough: it only has to keep the parser out
// of recursion and quadratic work, and never refuses a file the project writes.
void check_toml_limits(const std::string& text, const std::string& origin) {
  if (text.size() > max_toml_bytes)
    throw InputError(origin + ": " + std::to_string(text.size()) + " bytes, more than the " +
                     std::to_string(max_toml_bytes) + " a scenario, campaign or design file may hold");
  enum class In { Code, Basic, Literal, MultiBasic, MultiLiteral, Comment } in = In::Code;
  int depth = 0, key_dots = 0, line = 1;
  bool in_value = false;
  const std::string triple_double(3, '"'), triple_single(3, '\'');
  auto at = [&](size_t i, const std::string& s) { return text.compare(i, s.size(), s) == 0; };
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    switch (in) {
      case In::Comment:
        if (c == '\n') in = In::Code;
        break;
      case In::Basic:
        if (c == '\\') ++i;
        else if (c == '"' || c == '\n') in = In::Code;
        break;
      case In::Literal:
        if (c == '\'' || c == '\n') in = In::Code;
        break;
      case In::MultiBasic:
        if (c == '\\') ++i;
        else if (at(i, triple_double)) { in = In::Code; i += 2; }
        break;
      case In::MultiLiteral:
        if (at(i, triple_single)) { in = In::Code; i += 2; }
        break;
      case In::Code:
        if (c == '#') {
          in = In::Comment;
        } else if (at(i, triple_double)) {
          in = In::MultiBasic;
          i += 2;
        } else if (at(i, triple_single)) {
          in = In::MultiLiteral;
          i += 2;
        } else if (c == '"') {
          in = In::Basic;
        } else if (c == '\'') {
          in = In::Literal;
        } else if (c == '[' || c == '{') {
          if (++depth > max_toml_nesting)
            throw InputError(origin + ":" + std::to_string(line) + ": arrays and tables nested deeper than " +
                             std::to_string(max_toml_nesting));
          if (c == '{') {
            in_value = false;
            key_dots = 0;
          }
        } else if (c == ']' || c == '}') {
          if (depth > 0) --depth;
        } else if (c == '=') {
          in_value = true;
        } else if (c == ',' || (c == '\n' && depth == 0)) {
          in_value = false;
          key_dots = 0;
        } else if (c == '.' && !in_value && ++key_dots > max_toml_key_dots) {
          throw InputError(origin + ":" + std::to_string(line) + ": a dotted key of more than " +
                           std::to_string(max_toml_key_dots + 1) + " parts");
        }
        break;
    }
  }
}

// toml11's message: "[error] what\n --> file\n   |\n 3 | text\n   |    ^--- detail". Its
// first line, the line number, the caret's column and the detail make one line.
std::string one_line_toml_error(const std::string& what, const std::string& origin) {
  const std::string first = what.substr(0, what.find('\n'));
  std::istringstream lines(what);
  std::string l, detail;
  long line_number = 0, column = 0;
  while (std::getline(lines, l)) {
    const auto bar = l.find(" | ");
    if (bar == std::string::npos) continue;
    const std::string head = l.substr(0, bar);
    const auto digit = head.find_first_not_of(' ');
    if (line_number == 0 && digit != std::string::npos && std::isdigit(static_cast<unsigned char>(head[digit]))) {
      line_number = std::strtol(head.c_str() + digit, nullptr, 10);
      continue;
    }
    const auto caret = l.find('^');
    if (line_number > 0 && caret != std::string::npos && caret > bar) {
      column = static_cast<long>(caret - (bar + 3)) + 1;
      const auto dashes = l.find("--- ", caret);
      if (dashes != std::string::npos) detail = l.substr(dashes + 4);
      break;
    }
  }
  std::string out = origin;
  if (line_number > 0) out += ":" + std::to_string(line_number) + (column > 0 ? ":" + std::to_string(column) : "");
  out += ": not valid TOML: " + first;
  if (!detail.empty()) out += " (" + detail + ")";
  return out;
}

}  // namespace

toml::value parse_toml_text(const std::string& text, const std::string& origin) {
  check_toml_limits(text, origin);
  try {
    std::istringstream in(text);
    return toml::parse(in, origin);
  } catch (const std::exception& e) {
    throw InputError(one_line_toml_error(e.what(), origin));
  }
}

toml::value parse_toml_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": cannot read the file (missing or not a regular file)");
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_toml_bytes)
    throw InputError(path + ": " + std::to_string(size) + " bytes, more than the " +
                     std::to_string(max_toml_bytes) + " a scenario, campaign or design file may hold");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_toml_text(text.str(), path);
}

}  // namespace vibcon
