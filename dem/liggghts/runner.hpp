// Running a LIGGGHTS case folder with mpirun: finding the executables, the command line, and a
// clear failure (with the tail of the log) when the run does not end well.
#pragma once
#include <filesystem>
#include <string>

namespace vibcon::dem::liggghts {

struct Toolchain {
  std::string liggghts;  // path of the LIGGGHTS executable
  std::string mpirun;
};

// Looks up `liggghts` and `mpirun` on PATH (VIBCON_LIGGGHTS and VIBCON_MPIRUN override them).
// std::runtime_error naming the Debian packages when either is missing.
Toolchain find_toolchain();
// The executable's full path on PATH, or "" where it is not found.
std::string find_on_path(const std::string& name);

// The version of the LIGGGHTS executable ("LIGGGHTS-PUBLIC 3.8.0"), from the banner it prints
// on an empty input; std::runtime_error with what it printed when there is none.
std::string liggghts_version(const Toolchain& tools);

// Runs the deck of the case folder with `ranks` MPI ranks; stdout and stderr go to
// liggghts.out there. std::runtime_error with the last lines of the log when it exits non-zero.
void run_case(const std::filesystem::path& case_dir, int ranks, const Toolchain& tools);

// The last `lines` lines of a text file ("" when it cannot be read).
std::string file_tail(const std::filesystem::path& path, int lines);

}  // namespace vibcon::dem::liggghts
