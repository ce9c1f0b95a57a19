// vibcon: entry point.
#include "cli/app.hpp"

int main(int argc, char** argv) { return vibcon::cli::run_vibcon(argc, argv); }
