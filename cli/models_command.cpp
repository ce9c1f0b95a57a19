// `vibcon models`: the registered reduced models and their free parameters (name, unit,
// bounds, default), the names that --param, calibration and optimisation use.
#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "models/registry.hpp"

namespace vibcon::cli {

namespace {

const char* kind_name(ParameterKind k) {
  switch (k) {
    case ParameterKind::Real: return "real";
    case ParameterKind::WholeNumber: return "whole number";
    case ParameterKind::Switch: return "switch";
  }
  return "?";
}

}  // namespace

void register_models_command(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("models", "List the reduced models and their free parameters");
  cmd->add_flag("--json", *json, "Print as JSON");
  cmd->callback([json] {
    nlohmann::json all = nlohmann::json::array();
    for (const auto& m : all_models()) {
      nlohmann::json params = nlohmann::json::array();
      for (const auto& p : m->parameters()) {
        nlohmann::json j = {{"name", p.name}, {"kind", kind_name(p.kind)}, {"unit", p.unit}, {"description", p.description}};
        if (p.kind == ParameterKind::Switch) {
          j["default"] = p.default_value == 1.0;
        } else {
          j["lower"] = p.lower;
          j["upper"] = p.upper;
          j["default"] = p.default_value;
        }
        params.push_back(j);
      }
      all.push_back({{"name", m->name()}, {"description", m->description()}, {"parameters", params}});
      if (*json) continue;
      std::printf("%s: %s\n", m->name().c_str(), m->description().c_str());
      for (const auto& p : m->parameters()) {
        if (p.kind == ParameterKind::Switch)
          std::printf("  %-22s on or off, default %s: %s\n", p.name.c_str(), p.default_value == 1.0 ? "on" : "off",
                      p.description.c_str());
        else
          std::printf("  %-22s [%s] in [%g, %g]%s, default %g: %s\n", p.name.c_str(), p.unit.c_str(), p.lower,
                      p.upper, p.kind == ParameterKind::WholeNumber ? " whole" : "", p.default_value,
                      p.description.c_str());
      }
    }
    if (*json) std::cout << all.dump(2) << "\n";
  });
}

}  // namespace vibcon::cli
