// Registration of the subcommands of the one `vibcon` executable. Each command lives in its own
// file and only parses options, calls the libraries and prints or writes.
#pragma once
#include <CLI/CLI.hpp>

namespace vibcon::cli {

void register_predict_command(CLI::App& app);
void register_sweep_command(CLI::App& app);
void register_optimize_command(CLI::App& app);
void register_compare_command(CLI::App& app);
void register_models_command(CLI::App& app);
void register_dem_command(CLI::App& app);
void register_campaign_command(CLI::App& app);
void register_calibrate_command(CLI::App& app);
void register_verify_command(CLI::App& app);
void register_correct_command(CLI::App& app);
void register_cache_command(CLI::App& app);
void register_facts_command(CLI::App& app);
void register_report_command(CLI::App& app);

}  // namespace vibcon::cli
