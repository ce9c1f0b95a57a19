// Version, commit and run provenance.
#include "core/provenance.hpp"

#include <chrono>
#include <ctime>

#include "core/scenario.hpp"
#include "core/scenario_io.hpp"
#include "vibcon_version.hpp"

namespace vibcon {

namespace {
std::string& stored_command_line() {
  static std::string line;
  return line;
}
}  // namespace

std::string vibcon_version() { return build::version; }
std::string vibcon_commit() { return build::commit; }

void set_command_line(int argc, char** argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) {
    if (i) line += ' ';
    line += argv[i];
  }
  stored_command_line() = line;
}

const std::string& command_line() { return stored_command_line(); }

std::string utc_timestamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

nlohmann::json provenance(const Scenario& s, std::uint64_t seed) {
  return {{"tool", "vibcon"},
          {"version", vibcon_version()},
          {"commit", vibcon_commit()},
          {"scenario", s.name},
          {"scenario_source", s.source},
          {"scenario_hash", scenario_hash(s)},
          {"seed", seed},
          {"created_utc", utc_timestamp()},
          {"command", command_line()}};
}

nlohmann::json without_making_stamp(nlohmann::json provenance) {
  if (provenance.is_object())
    for (const char* stamp : {"commit", "created_utc", "command"}) provenance.erase(stamp);
  return provenance;
}

}  // namespace vibcon
