// Strict TOML table access with clear messages.
#include "core/toml_reader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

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

toml::value parse_toml_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": cannot read the file (missing or not a regular file)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file for reading");
  try {
    return toml::parse(in, path);
  } catch (const std::exception& e) {
    // toml11's message spans lines; keep the first one for a one-line error.
    std::string what = e.what();
    const auto nl = what.find('\n');
    throw InputError(path + ": not valid TOML: " + what.substr(0, nl));
  }
}

}  // namespace vibcon
