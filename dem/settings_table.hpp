// The one list of DEM settings: every DemSettings field with its [dem] key (unit in the name),
// its `vibcon dem` option, its kind, allowed values and help. settings_to_json, the [dem] table
// of campaign files and the CLI options are all generated from it, so a new setting is one
// entry here (a contact law's coefficients come from the law itself, dem/laws/registry.hpp).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "dem/settings.hpp"

namespace vibcon {
class TomlTable;
}

namespace vibcon::dem {

enum class SettingKind { Number, Integer, Flag, Name };

// The range a number must lie in; messages name the [dem] key.
struct SettingRange {
  enum class Type { Unchecked, Finite, Positive, NonNegative, Open, AtLeast, Above } type = Type::Unchecked;
  double lo = 0.0, hi = 0.0;
};

struct DemSettingEntry {
  std::string key;     // [dem] key: "hopper_radius_mm"
  std::string option;  // `vibcon dem` long option without the dashes: "hopper-radius-mm"
  SettingKind kind = SettingKind::Number;
  std::string help;
  SettingRange range;
  // In settings_to_json even at its default value (the settings that run hashes and cache
  // keys were made with before the table); the others appear only when changed.
  bool always_written = true;
  std::vector<std::string> choices;  // Name: the valid names
  // Number, Integer and Flag (0/1) in the key's unit; Name as text (set_name refuses others).
  std::function<double(const DemSettings&)> get;
  std::function<void(DemSettings&, double)> set;
  std::function<std::string(const DemSettings&)> get_name;
  std::function<void(DemSettings&, const std::string&)> set_name;
};

const std::vector<DemSettingEntry>& dem_settings_table();
const DemSettingEntry* find_dem_setting(const std::string& key);

// Reads every key of the table present in a [dem] table (other keys are left for the caller,
// who asks for its own and then rejects the rest).
void read_dem_settings(TomlTable& t, DemSettings& d);

// The message of a library InputError with "[dem] key" replaced by the CLI option, for the
// front end that took the value from its command line.
std::string with_cli_option_names(const std::string& message);

}  // namespace vibcon::dem
