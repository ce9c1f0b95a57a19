// Atomic output: a temporary file left by a process that is gone (a run killed while it wrote)
// is removed by the next run in that folder; a live process's temporary file and every other
// file stay.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/text_file.hpp"

using namespace vibcon;
namespace fs = std::filesystem;

namespace {
void touch(const fs::path& p) { std::ofstream(p) << "x"; }

// The pid of a child that has exited and been reaped: no process has it now.
pid_t dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}
}  // namespace

TEST_CASE("stale partial files of dead processes are removed, live ones kept", "[core][files]") {
  const fs::path dir = fs::temp_directory_path() / ("vibcon_partial_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string dead = std::to_string(dead_pid()), alive = std::to_string(::getpid());
  touch(dir / ("timeseries.csv.partial-" + dead));
  touch(dir / ("result.json.partial-" + dead));
  touch(dir / ("checkpoint.bin.partial-" + alive));
  touch(dir / "timeseries.csv");
  touch(dir / "notes.partial-draft");  // not a pid: not ours
  CHECK(remove_stale_partial_files(dir) == 2);
  CHECK_FALSE(fs::exists(dir / ("timeseries.csv.partial-" + dead)));
  CHECK(fs::exists(dir / ("checkpoint.bin.partial-" + alive)));
  CHECK(fs::exists(dir / "timeseries.csv"));
  CHECK(fs::exists(dir / "notes.partial-draft"));
  CHECK(remove_stale_partial_files(dir) == 0);
  fs::remove_all(dir);
}
