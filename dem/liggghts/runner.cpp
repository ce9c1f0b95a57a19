// mpirun of a LIGGGHTS case.
#include "dem/liggghts/runner.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>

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

namespace {

volatile std::sig_atomic_t interrupted_by = 0;  // the signal that asked vibcon to stop
volatile pid_t running_group = 0;               // process group of the mpirun in progress

extern "C" void pass_on_interrupt(int sig) {
  interrupted_by = sig;
  if (running_group > 0) kill(-running_group, sig);
}

// Runs the shell command in its own process group and waits for it. A SIGINT or SIGTERM to
// vibcon (Ctrl-C, a scheduler) is passed on to mpirun once, vibcon waits until LIGGGHTS has
// stopped (it winds down for a few seconds), then stops by that signal itself: the run is
// neither finished nor failed, and a restarted campaign runs it again. (std::system would
// ignore the signal while waiting, report the stopped mpirun as a failed run and go on.)
int run_interruptibly(const std::string& cmd) {
  struct sigaction pass {}, old_int {}, old_term {};
  pass.sa_handler = pass_on_interrupt;
  sigemptyset(&pass.sa_mask);
  sigaction(SIGINT, nullptr, &old_int);
  sigaction(SIGTERM, nullptr, &old_term);
  // A signal the caller ignores (a background job of a script) stays ignored.
  if (old_int.sa_handler != SIG_IGN) sigaction(SIGINT, &pass, nullptr);
  if (old_term.sa_handler != SIG_IGN) sigaction(SIGTERM, &pass, nullptr);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
  pid_t pid = 0;
  const int err = posix_spawn(&pid, "/bin/sh", nullptr, &attr, const_cast<char**>(argv), environ);
  posix_spawnattr_destroy(&attr);
  int status = 0;
  if (err == 0) {
    running_group = pid;
    if (interrupted_by) kill(-pid, interrupted_by);  // asked to stop while it was being started
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    running_group = 0;
  }
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  if (err != 0) throw std::runtime_error("cannot start /bin/sh for mpirun: " + std::string(std::strerror(err)));
  if (const int sig = interrupted_by) {
    interrupted_by = 0;
    std::raise(sig);  // with the caller's own handling of it restored: by default, vibcon stops
  }
  return status;
}

}  // namespace

void run_case(const fs::path& case_dir, int ranks, const Toolchain& tools) {
  if (ranks < 1) throw std::runtime_error("--np must be >= 1");
  if (!fs::exists(case_dir / deck_file))
    throw std::runtime_error("LIGGGHTS case " + case_dir.string() + ": no " + deck_file + " to run");
  std::string cmd = "cd " + quoted(case_dir.string()) + " && " + quoted(tools.mpirun);
  // Open MPI refuses root without being told, and more ranks than cores without oversubscribing.
  if (geteuid() == 0) cmd += " --allow-run-as-root";
  if (static_cast<unsigned>(ranks) > std::max(1u, std::thread::hardware_concurrency())) cmd += " --oversubscribe";
  cmd += " -np " + std::to_string(ranks) + ' ' + quoted(tools.liggghts) + " -echo none -in " + deck_file + " -log " +
         log_file + " < /dev/null > " + stdout_file + " 2>&1";
  const int status = run_interruptibly(cmd);
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  if (code != 0) {
    std::string tail = file_tail(case_dir / stdout_file, 20);
    if (tail.empty()) tail = file_tail(case_dir / log_file, 20);
    throw std::runtime_error("LIGGGHTS run in " + case_dir.string() + " exited with code " + std::to_string(code) +
                             "; the end of " + stdout_file + ":\n" + tail);
  }
}

}  // namespace vibcon::dem::liggghts
