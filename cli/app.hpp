// The whole vibcon command line: parses argv, runs the command, returns the exit status
// (0 done, 1 failed, 2 bad input).
#pragma once

namespace vibcon::cli {

int run_vibcon(int argc, char** argv);

}  // namespace vibcon::cli
