// Fuzzing the command line: seeded argument lists for vibcon's commands (predict, sweep,
// compare, facts, models, and the DEM, campaign, calibration, optimisation and report commands with a
// value they must refuse), each run as the vibcon program itself (cli/app.hpp) in a forked
// child, in an empty folder of its own, with its output captured. Outcomes:
//   refused   exit 2, "vibcon: error:" naming an option or a field, and nothing written
//   answered  exit 0, and no nan or inf in what it printed or wrote (CSV, JSON)
//   failed    exit 1 with a physical bound named (an answer the model could not give)
//   finding   anything else: a crash, an input over the per-input cap, exit 1 for another
//             reason, a refusal that names nothing or leaves a file, nan or inf in an answer
// The generator keeps the work it asks for small (sweeps of at most a few dozen points, DEM
// and optimisation commands only with a value they refuse): the run's length limits are not
// what is fuzzed here. Exit status 1 when there is any finding, or when fewer inputs than asked
// ran within the time cap.
// Usage: cli_fuzz [--inputs N] [--seed S] [--jobs J] [--time-cap-s T] [--input-cap-s C]
//                 [--dump-input K]   (print input K of the seed's sequence, to rerun it by hand)
#include <CLI/CLI.hpp>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli/app.hpp"

namespace fs = std::filesystem;

namespace {

using Rng = std::mt19937_64;
std::size_t pick(Rng& rng, std::size_t n) { return static_cast<std::size_t>(rng() % n); }
template <class T>
const T& one_of(Rng& rng, const std::vector<T>& v) {
  return v[pick(rng, v.size())];
}

// Values no number option should take silently.
const std::vector<std::string> bad_numbers = {
    "0", "-1", "-0", "1e308", "-1e308", "1e309", "1e-320", "nan", "inf", "-inf", "", "abc", "0x1p3",
    "1,5", "99999999999999999999", "1e5", "0.0004", " 1", "+", "--", "1e", "2.5.1", "\u00b5"};

// An option and the values it typically takes (valid or near).
struct Option {
  std::string flag;
  std::vector<std::string> typical;  // empty: a flag without value
};

std::string data_dir() {
  const char* d = std::getenv("VIBCON_DATA_DIR");
  return d && *d ? d : "data";
}

std::vector<Option> scenario_options() {
  const std::string scenarios = data_dir() + "/scenarios/";
  return {
      {"--scenario", {scenarios + "paper.toml", scenarios + "moon.toml", scenarios + "mars.toml",
                      scenarios + "paper-with-modes.toml", "no-such-scenario.toml", "paper"}},
      {"--amplitude-mm", {"0.2", "0.4", "0.6", "0.8", "1", "0.05", "2"}},
      {"--frequency-hz", {"25", "40", "50", "65", "70", "10", "120"}},
      {"--incline-deg", {"0", "5", "10", "-5", "20"}},
      {"--tan-alpha", {"2.75", "1", "5", "0.5"}},
      {"--tan-beta", {"0.36", "0.1", "1", "3"}},
      {"--fin-height-mm", {"0.4", "0.2", "1", "3"}},
      {"--smooth", {}},
      {"--normal-ratio", {"0", "0.1", "0.2", "1"}},
      {"--normal-phase-deg", {"0", "90", "-90", "180"}},
      {"--trough-modes", {}},
      {"--mode-frequency-hz", {"63", "40", "454"}},
      {"--mode-damping-ratio", {"0.05", "0.01", "0.5"}},
      {"--mode-coupling", {"0.0222", "-0.0222", "0.1"}},
      {"--planet", {"earth", "moon", "mars", "Moon", "MARS", "venus"}},
      {"--gravity-m-s2", {"9.8", "1.62", "3.71", "0.1", "30"}},
      {"--friction", {"0.5", "0.2", "1", "2"}},
      {"--restitution", {"0.5", "0.1", "0.9", "1"}},
      {"--particle-diameter-mm", {"0.1", "0.05", "0.5", "1"}},
      {"--bed-depth-mm", {"0.6", "1.2", "3", "10", "100"}},
  };
}

std::vector<Option> model_options() {
  return {
      {"--model", {"single-body", "layered", "oblique", "Layered", "singlebody"}},
      {"--param", {"layers=2", "layers=2.5", "gentle_throw=on", "gentle_throw=off", "gentle_throw=0.5",
                   "bulk_friction=0.3", "coupling=0", "friction_factor=1", "no_such=1", "layers", "=1"}},
      {"--calibration", {"none", data_dir() + "/calibrations/layered.json", "missing.json"}},
  };
}

// One command's options: its own, plus the scenario and model options where it takes them.
struct Command {
  std::string name;
  std::vector<Option> options;
  bool must_refuse = false;  // generated with at least one value it refuses (bounded work)
};

std::vector<Command> commands() {
  std::vector<Option> predict = scenario_options(), sweep = scenario_options(), compare = scenario_options();
  for (const Option& o : model_options()) {
    predict.push_back(o);
    sweep.push_back(o);
  }
  predict.insert(predict.end(), {{"--json", {}},
                                 {"--trajectory", {"trajectory.csv", "", "no/such/dir/t.csv", "/proc/t.csv"}},
                                 {"--dem-correction", {"shipped", "missing.json"}},
                                 {"--tolerance", {"1e-8", "1e-3", "0", "1"}},
                                 {"--max-periods", {"50", "4", "3", "0"}}});
  sweep.insert(sweep.end(), {{"--amplitudes-mm", {"0.2:0.6:0.2", "0.2,0.4", "0.4", "0.6:0.2:0.2", "0.2:0.6:0",
                                                  "a:b:c", "0.1:1:-0.1", "0.2::0.4", "nan:1:0.5"}},
                             {"--frequencies-hz", {"40", "30:50:10", "40,70", "50:30:10", "0:10:5"}},
                             {"--inclines-deg", {"0,5", "5", "-90:90:45"}},
                             {"--preset", {"table1-no3", "table1-no5", "no-such-preset"}},
                             {"--output", {"sweep.csv", "", "no/such/dir/s.csv"}},
                             {"--plot", {"map.svg", "map.png"}},
                             {"--no-plot", {}},
                             {"--threads", {"1", "2", "0"}},
                             {"--max-periods", {"50", "4", "3"}},
                             {"--quiet", {}}});
  compare.insert(compare.end(), {{"--models", {"single-body,layered", "oblique", "all", "layered,nope"}},
                                 {"--param", {"layered.layers=2", "oblique.coupling=0", "layers=2", "x.y=1"}},
                                 {"--frequencies-hz", {"40", "30:50:10"}},
                                 {"--output", {"compare.csv", ""}},
                                 {"--no-plot", {}},
                                 {"--max-periods", {"50", "4"}}});
  std::vector<Option> facts = model_options();
  facts.insert(facts.end(), {{"--observe-s", {"60", "20", "0", "-5"}},
                             {"--json", {"facts.json", "", "no/such/dir/f.json"}},
                             {"--dem", {data_dir() + "/datasets/facts-slice-dem.json", "missing.json"}}});
  return {
      {"predict", predict},
      {"sweep", sweep},
      {"compare", compare},
      {"facts", facts},
      {"models", {{"--json", {}}}},
      {"dem", {{"--duration-s", {"0", "-1", "nan"}}, {"--particles", {"0", "-5"}}, {"-o", {"run"}},
               {"--amplitude-mm", {"-1", "0"}}}, true},
      {"optimize", {{"--max-gamma", {"-1", "nan"}}, {"--free", {"amplitude=1", "nope"}}, {"--starts", {"0", "-1"}}}, true},
      {"campaign", {{"--shard", {"0/2", "3/2", "x"}}, {"-o", {"d.json"}}}, true},
      {"calibrate", {{"--model", {"nope"}}, {"-d", {"missing.json"}}, {"--free", {"nope"}}}, true},
      {"verify", {{"-d", {"missing.json", ""}}, {"--model", {"nope"}}}, true},
      {"report", {{"--span", {"0", "-1", "nan", "2"}}, {"--map-points", {"2", "0", "11"}}, {"-o", {"r.html", "no/such/dir/r.html"}},
                  {"--dem", {"missing"}}, {"--amplitude-mm", {"-1", "0.4"}}}, true},
  };
}

std::string misspelt(std::string flag, Rng& rng) {
  if (flag.size() > 3) flag.erase(2 + pick(rng, flag.size() - 2), 1);
  return flag;
}

// The argument list of input k.
std::vector<std::string> make_input(std::uint64_t seed, std::size_t k) {
  Rng rng(seed * 1000003u + k);
  static const std::vector<Command> all = commands();
  std::vector<std::string> args = {"vibcon"};
  const std::size_t roll = pick(rng, 100);
  if (roll < 3) {  // no command, an unknown one, or the top-level flags
    const std::vector<std::string> top = {"", "--version", "--help", "frobnicate", "-x", "predict --help"};
    std::istringstream in(one_of(rng, top));
    for (std::string w; in >> w;) args.push_back(w);
    return args;
  }
  // Weights: predict most, then sweep and compare, then the rest.
  const std::size_t c = roll < 55 ? 0 : roll < 70 ? 1 : roll < 80 ? 2 : roll < 85 ? 3 : roll < 87 ? 4 : 5 + pick(rng, all.size() - 5);
  const Command& cmd = all[c];
  args.push_back(cmd.name);
  const std::size_t n = pick(rng, 6);
  for (std::size_t i = 0; i < n; ++i) {
    const Option& o = one_of(rng, cmd.options);
    const bool misspell = pick(rng, 20) == 0;
    args.push_back(misspell ? misspelt(o.flag, rng) : o.flag);
    if (o.typical.empty()) continue;
    args.push_back(pick(rng, 10) < 6 ? one_of(rng, o.typical) : one_of(rng, bad_numbers));
  }
  if (cmd.must_refuse) {
    // A refused value first makes the run refuse, whatever follows.
    const Option& o = cmd.options.front();
    args.push_back(o.flag);
    args.push_back(o.typical.front());
  }
  return args;
}

enum class Outcome { Refused, Answered, Failed, Finding };

struct Run {
  pid_t pid = 0;
  std::size_t index = 0;
  fs::path dir;
  std::chrono::steady_clock::time_point started;
  bool killed = false;
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

// nan or inf as a value (JSON, CSV, printed numbers), not inside a word.
bool has_non_finite(const std::string& text) {
  static const std::regex pattern(R"((^|[^A-Za-z_])[-+]?(nan|inf|infinity)([^A-Za-z_]|$))", std::regex::icase);
  return std::regex_search(text, pattern);
}

pid_t start(const std::vector<std::string>& args, const fs::path& dir) {
  fs::create_directories(dir / "work");
  const pid_t pid = fork();
  if (pid != 0) return pid;
  // The child: vibcon itself, in an empty folder, its output in files beside that folder.
  if (chdir((dir / "work").c_str()) != 0) _exit(99);
  const int out = open((dir / "stdout").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int err = open((dir / "stderr").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (out < 0 || err < 0) _exit(99);
  dup2(out, 1);
  dup2(err, 2);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int rc = vibcon::cli::run_vibcon(static_cast<int>(args.size()), argv.data());
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  _exit(rc);
}

struct Verdict {
  Outcome outcome;
  std::string why;
};

Verdict judge(const Run& r, int status) {
  const std::string out = read_file(r.dir / "stdout"), err = read_file(r.dir / "stderr");
  std::vector<fs::path> written;
  for (const auto& e : fs::recursive_directory_iterator(r.dir / "work"))
    if (e.is_regular_file()) written.push_back(e.path());
  if (r.killed) return {Outcome::Finding, "over the per-input cap"};
  if (WIFSIGNALED(status)) return {Outcome::Finding, "crashed with signal " + std::to_string(WTERMSIG(status))};
  const int rc = WEXITSTATUS(status);
  if (rc == 2) {
    // Warnings (plausibility) may come first; the error is one line of its own.
    const std::size_t at = err.rfind("vibcon: error:", 0) == 0 ? 0 : err.find("\nvibcon: error:");
    if (at == std::string::npos) return {Outcome::Finding, "exit 2 without an error line: " + first_line(err)};
    const std::string line = first_line(err.substr(at == 0 ? 0 : at + 1));
    if (line.find("--") == std::string::npos && line.find(" = ") == std::string::npos &&
        line.find('.') == std::string::npos && line.find(':', 15) == std::string::npos)
      return {Outcome::Finding, "a refusal naming nothing: " + line};
    if (!written.empty()) return {Outcome::Finding, "refused but wrote " + written.front().filename().string()};
    return {Outcome::Refused, ""};
  }
  if (rc == 1) {
    if (err.find("physical bound") != std::string::npos) return {Outcome::Failed, ""};
    return {Outcome::Finding, "exit 1: " + first_line(err)};
  }
  if (rc != 0) return {Outcome::Finding, "exit " + std::to_string(rc) + ": " + first_line(err)};
  if (has_non_finite(out)) return {Outcome::Finding, "nan or inf printed"};
  for (const fs::path& p : written) {
    const std::string ext = p.extension().string();
    if ((ext == ".csv" || ext == ".json") && has_non_finite(read_file(p)))
      return {Outcome::Finding, "nan or inf in " + p.filename().string()};
  }
  return {Outcome::Answered, ""};
}

std::string joined(const std::vector<std::string>& args) {
  std::string s;
  for (const std::string& a : args) s += (s.empty() ? "" : " ") + (a.empty() || a.find(' ') != std::string::npos ? "'" + a + "'" : a);
  return s;
}

struct Args {
  std::size_t inputs = 10000;
  std::uint64_t seed = 1;
  int jobs = 2;
  double time_cap_s = 600.0;
  double input_cap_s = 20.0;
  long dump_input = -1;
};

}  // namespace

int main(int argc, char** argv) {
  Args args;
  CLI::App app{"Fuzz the vibcon command line"};
  app.add_option("--inputs", args.inputs, "How many inputs")->check(CLI::PositiveNumber);
  app.add_option("--seed", args.seed, "Seed of the input sequence");
  app.add_option("--jobs", args.jobs, "Inputs run at once")->check(CLI::Range(1, 64));
  app.add_option("--time-cap-s", args.time_cap_s, "Time for the whole run [s]")->check(CLI::PositiveNumber);
  app.add_option("--input-cap-s", args.input_cap_s, "Time for one input [s]")->check(CLI::PositiveNumber);
  app.add_option("--dump-input", args.dump_input, "Print input K and stop");
  CLI11_PARSE(app, argc, argv);
  if (args.dump_input >= 0) {
    std::printf("%s\n", joined(make_input(args.seed, static_cast<std::size_t>(args.dump_input))).c_str());
    return 0;
  }
  const fs::path root = fs::temp_directory_path() / ("vibcon-cli-fuzz-" + std::to_string(getpid()));
  fs::remove_all(root);
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  std::map<Outcome, std::size_t> counts;
  std::vector<std::string> findings;
  std::vector<Run> running;
  std::size_t next = 0, done = 0;
  while (done < next || (next < args.inputs && elapsed() < args.time_cap_s)) {
    while (static_cast<int>(running.size()) < args.jobs && next < args.inputs && elapsed() < args.time_cap_s) {
      Run r;
      r.index = next++;
      r.dir = root / std::to_string(r.index);
      r.pid = start(make_input(args.seed, r.index), r.dir);
      r.started = std::chrono::steady_clock::now();
      running.push_back(r);
    }
    bool reaped = false;
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      if (waitpid(it->pid, &status, WNOHANG) == it->pid) {
        const Verdict v = judge(*it, status);
        ++counts[v.outcome];
        if (v.outcome == Outcome::Finding)
          findings.push_back("input " + std::to_string(it->index) + " (" + joined(make_input(args.seed, it->index)) +
                             "): " + v.why);
        fs::remove_all(it->dir);
        ++done;
        reaped = true;
        it = running.erase(it);
        continue;
      }
      if (!it->killed && std::chrono::duration<double>(std::chrono::steady_clock::now() - it->started).count() >
                             args.input_cap_s) {
        kill(it->pid, SIGKILL);
        it->killed = true;
      }
      ++it;
    }
    if (!reaped) usleep(200);
  }
  fs::remove_all(root);
  std::printf("cli_fuzz: %zu inputs (seed %llu) in %.1f s: %zu refused, %zu answered, %zu failed with a physical "
              "bound named, %zu findings\n",
              done, static_cast<unsigned long long>(args.seed), elapsed(), counts[Outcome::Refused],
              counts[Outcome::Answered], counts[Outcome::Failed], counts[Outcome::Finding]);
  for (const std::string& f : findings) std::printf("  finding: %s\n", f.c_str());
  if (done < args.inputs) std::printf("cli_fuzz: only %zu of %zu inputs ran within %.0f s\n", done, args.inputs, args.time_cap_s);
  return findings.empty() && done == args.inputs ? 0 : 1;
}
