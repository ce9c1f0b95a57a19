// `vibcon models`: the registered reduced models and their free parameters (name, unit,
// bounds, default), the names that --param, calibration and optimisation use.
#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "models/registry.hpp"

namespace vibcon::cli {

void register_models_command(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("models", "List the reduced models and their free parameters");
  cmd->add_flag("--json", *json, "Print as JSON");
  cmd->callback([json] {
    nlohmann::json all = nlohmann::json::array();
    for (const auto& m : all_models()) {
      nlohmann::json params = nlohmann::json::array();
      for (const auto& p : m->parameters())
        params.push_back({{"name", p.name}, {"unit", p.unit}, {"lower", p.lower},
                          {"upper", p.upper}, {"default", p.default_value},
                          {"description", p.description}});
      all.push_back({{"name", m->name()}, {"description", m->description()}, {"parameters", params}});
      if (*json) continue;
      std::printf("%s: %s\n", m->name().c_str(), m->description().c_str());
      for (const auto& p : m->parameters())
        std::printf("  %-22s [%s] in [%g, %g], default %g: %s\n", p.name.c_str(), p.unit.c_str(),
                    p.lower, p.upper, p.default_value, p.description.c_str());
    }
    if (*json) std::cout << all.dump(2) << "\n";
  });
}

}  // namespace vibcon::cli
