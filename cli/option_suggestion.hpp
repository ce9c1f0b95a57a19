// "Did you mean": for a long option a command does not have, the closest one it has, so a
// user who typed --amplitude sees --amplitude-mm instead of a bare refusal.
#pragma once
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace vibcon::cli {

// The option names (with their dashes) of `command` closest to `given` ("--amplitude"): those
// that begin with it, else those within a small edit distance; empty when none is close.
std::vector<std::string> closest_options(const std::vector<std::string>& known, const std::string& given);

// Every long option of the command, "--name".
std::vector<std::string> long_options(const CLI::App& command);

// One line per unknown long option among `arguments` naming the closest options of the command
// that was being parsed (the innermost subcommand given), and one per option of one value given
// a list or range where the command has the option of the list (--amplitude-mm 0.1:1:0.1 on
// sweep: --amplitudes-mm); empty when there is nothing to suggest.
std::string option_suggestions(const CLI::App& app, const std::vector<std::string>& arguments);

}  // namespace vibcon::cli
