// The vibcon command line as a function, so that the executable and the CLI fuzz driver
// (tests/fuzz/cli_fuzz.cpp) run the very same program. Bad input anywhere ends with one line
// on stderr and exit code 2.
#include "cli/app.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

#include "cli/commands.hpp"
#include "cli/option_suggestion.hpp"
#include "core/input_error.hpp"
#include "core/provenance.hpp"

namespace vibcon::cli {

namespace {

// What CLI11's message leaves out: the commands there are when none was named, and where the
// named command's arguments are listed ("campaign is required" names a positional argument).
std::string parse_error_context(const CLI::App& app) {
  const auto chosen = app.get_subcommands();
  if (chosen.empty()) {
    std::string names;
    for (const CLI::App* c : app.get_subcommands({})) names += (names.empty() ? "" : ", ") + c->get_name();
    return "; the commands are " + names + " (vibcon --help)";
  }
  return " (vibcon " + chosen.front()->get_name() + " --help lists its arguments)";
}

}  // namespace

int run_vibcon(int argc, char** argv) {
  set_command_line(argc, argv);
  CLI::App app{"vibcon: design tool for vibratory conveyors of planetary regolith on finned troughs"};
  app.set_version_flag("--version", "vibcon " + vibcon_version() + " (commit " +
                                        vibcon_commit() + ")");
  app.require_subcommand(1);
  register_predict_command(app);
  register_sweep_command(app);
  register_optimize_command(app);
  register_compare_command(app);
  register_models_command(app);
  register_dem_command(app);
  register_campaign_command(app);
  register_calibrate_command(app);
  register_verify_command(app);
  register_correct_command(app);
  register_cache_command(app);
  register_facts_command(app);
  register_report_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "vibcon: error: " << e.what() << parse_error_context(app) << "\n";
    std::cerr << option_suggestions(app, std::vector<std::string>(argv + 1, argv + argc));
    return 2;
  } catch (const InputError& e) {
    std::cerr << "vibcon: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vibcon: failed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace vibcon::cli
