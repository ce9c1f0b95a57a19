// mpirun of a LIGGGHTS case.
#include "dem/liggghts/runner.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "dem/liggghts/case.hpp"
#include "dem/liggghts/reader.hpp"

namespace vibcon::dem::liggghts {

namespace fs = std::filesystem;

std::string find_on_path(const std::string& name) {
  if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return "";
}

Toolchain find_toolchain() {
  auto pick = [](const char* env, const char* name, const char* package) {
    const char* override_name = std::getenv(env);
    const std::string wanted = override_name && *override_name ? override_name : name;
    const std::string found = find_on_path(wanted);
    if (found.empty())
      throw std::runtime_error(std::string("--engine liggghts: `") + wanted +
                               "` not found on PATH; install the Debian packages liggghts and openmpi-bin "
                               "(apt-get install liggghts openmpi-bin, or VIBCON_WITH_LIGGGHTS=1 scripts/setup.sh), "
                               "or set " + env + " (missing: " + package + ")");
    return found;
  };
  return {pick("VIBCON_LIGGGHTS", "liggghts", "liggghts"), pick("VIBCON_MPIRUN", "mpirun", "openmpi-bin")};
}

std::string file_tail(const fs::path& path, int lines) {
  std::ifstream in(path);
  std::deque<std::string> last;
  std::string line;
  while (std::getline(in, line)) {
    last.push_back(line);
    if (static_cast<int>(last.size()) > lines) last.pop_front();
  }
  std::string out;
  for (const std::string& l : last) out += "  | " + l + "\n";
  return out;
}

namespace {

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string liggghts_version(const Toolchain& tools) {
  // Without mpirun: one process is enough to print the banner, and it takes a second.
  const std::string cmd = quoted(tools.liggghts) + " -echo none -log none -in /dev/null < /dev/null 2>&1";
  std::string out;
  if (FILE* pipe = popen(cmd.c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, pipe)) out += buf;
    pclose(pipe);
  }
  const std::string v = version_from_banner(out);
  if (v.empty())
    throw std::runtime_error("`" + tools.liggghts + " -in /dev/null` printed no LIGGGHTS version banner; it printed:\n" +
                             out.substr(0, 2000));
  return v;
}

void run_case(const fs::path& case_dir, int ranks, const Toolchain& tools) {
  if (ranks < 1) throw std::runtime_error("--np must be >= 1");
  if (!fs::exists(case_dir / deck_file))
    throw std::runtime_error("LIGGGHTS case " + case_dir.string() + ": no " + deck_file + " to run");
  std::string cmd = "cd " + quoted(case_dir.string()) + " && " + quoted(tools.mpirun);
  // Open MPI refuses root without being told, and more ranks than cores without oversubscribing.
  if (geteuid() == 0) cmd += " --allow-run-as-root";
  if (static_cast<unsigned>(ranks) > std::max(1u, std::thread::hardware_concurrency())) cmd += " --oversubscribe";
  cmd += " -np " + std::to_string(ranks) + ' ' + quoted(tools.liggghts) + " -echo none -in " + deck_file + " -log " +
         log_file + " > " + stdout_file + " 2>&1";
  const int status = std::system(cmd.c_str());
  const int code = status == -1 ? -1 : (WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
  if (code != 0) {
    std::string tail = file_tail(case_dir / stdout_file, 20);
    if (tail.empty()) tail = file_tail(case_dir / log_file, 20);
    throw std::runtime_error("LIGGGHTS run in " + case_dir.string() + " exited with code " + std::to_string(code) +
                             "; the end of " + stdout_file + ":\n" + tail);
  }
}

}  // namespace vibcon::dem::liggghts
