// Strict reading of human-written TOML tables: every key is checked against the ones the reader
// asks for, so a misspelled key is an error naming the file, the table and the nearest valid
// key, never a silently ignored value. Integers are accepted where numbers are expected.
#pragma once
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <toml.hpp>

namespace vibcon {

class TomlTable {
 public:
  // `where` names the file and table for messages, e.g. "paper.toml [drive]".
  TomlTable(const toml::value& table, std::string file, std::string table_name);

  bool has(const std::string& key) const;
  double number(const std::string& key, double fallback);
  std::optional<double> optional_number(const std::string& key);
  long integer(const std::string& key, long fallback);
  // An array of numbers; empty when absent.
  std::vector<double> numbers(const std::string& key);
  std::string string(const std::string& key, const std::string& fallback);
  bool boolean(const std::string& key, bool fallback);
  // A sub-table; an absent one reads as empty.
  TomlTable table(const std::string& key);
  // Names of the sub-tables present, for sections with free names.
  std::set<std::string> keys() const;

  // Throws InputError for every key that no call above asked for.
  void reject_unknown_keys() const;

  // "file [table] key" for messages.
  std::string where(const std::string& key) const;
  // Field name as messages print it: "table.key".
  std::string field(const std::string& key) const;

 private:
  const toml::value* find(const std::string& key);
  std::map<std::string, toml::value> values_;
  std::set<std::string> asked_;
  std::string file_;
  std::string table_name_;
};

// Limits checked before a text reaches the TOML parser, which recurses on nesting and slows
// down on very long dotted keys: a hostile or broken file gets a clear refusal, not a stack
// overflow or seconds of parsing.
inline constexpr std::size_t max_toml_bytes = 1 << 20;
inline constexpr int max_toml_nesting = 32;   // arrays and inline tables inside each other
inline constexpr int max_toml_key_dots = 32;  // parts of one dotted key, less one

// Parses TOML text; InputError naming `origin` for text over the limits above or not TOML,
// syntax errors with their line and column ("file:3:18: not valid TOML: ...").
toml::value parse_toml_text(const std::string& text, const std::string& origin);
// Reads and parses a TOML file; unreadable files become InputError naming the file.
toml::value parse_toml_file(const std::string& path);

}  // namespace vibcon
