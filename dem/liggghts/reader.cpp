// LIGGGHTS dumps and log -> time series, per-period v_c and the result JSON.
#include "dem/liggghts/reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "core/metrics.hpp"
#include "core/provenance.hpp"
#include "core/scenario_io.hpp"
#include "core/text_file.hpp"
#include "dem/contact_law.hpp"
#include "dem/liggghts/case.hpp"
#include "dem/liggghts/deck.hpp"
#include "dem/probes.hpp"
#include "dem/period_stats.hpp"
#include "dem/result.hpp"
#include "dem/run.hpp"
#include "dem/time_step.hpp"

namespace vibcon::dem::liggghts {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void malformed(const fs::path& file, std::size_t line, const std::string& what) {
  throw std::runtime_error("LIGGGHTS output " + file.string() + ", line " + std::to_string(line) + ": " + what);
}

std::string expect_line(std::istream& in, const fs::path& file, std::size_t& line, const std::string& prefix) {
  std::string s;
  if (!std::getline(in, s)) malformed(file, line + 1, "ends before '" + prefix + "'");
  ++line;
  if (s.rfind(prefix, 0) != 0) malformed(file, line, "expected '" + prefix + "', found '" + s + "'");
  return s;
}

}  // namespace

Frame read_dump(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("LIGGGHTS output " + file.string() + ": cannot be read");
  std::size_t line = 0;
  Frame f;
  std::string s;
  expect_line(in, file, line, "ITEM: TIMESTEP");
  if (!(in >> f.step)) malformed(file, line + 1, "no time step");
  std::getline(in, s);
  ++line;
  expect_line(in, file, line, "ITEM: NUMBER OF ATOMS");
  std::int64_t count = -1;
  if (!(in >> count) || count < 0) malformed(file, line + 1, "no atom count");
  std::getline(in, s);
  ++line;
  expect_line(in, file, line, "ITEM: BOX BOUNDS");
  for (int k = 0; k < 3; ++k) expect_line(in, file, line, "");
  const std::string header = expect_line(in, file, line, "ITEM: ATOMS");
  std::istringstream names(header.substr(std::string("ITEM: ATOMS").size()));
  std::vector<std::string> cols{std::istream_iterator<std::string>(names), std::istream_iterator<std::string>()};
  if (cols != dump_columns()) malformed(file, line, "columns are not the ones the vibcon deck writes");
  f.rows.resize(static_cast<std::size_t>(count));
  for (DumpRow& r : f.rows) {
    if (!std::getline(in, s)) malformed(file, line + 1, "ends after " + std::to_string(line) + " lines, short of the atom count");
    ++line;
    std::istringstream row(s);
    double* v[] = {&r.x, &r.y, &r.z, &r.vx, &r.vy, &r.vz, &r.fx, &r.fy, &r.fz, &r.wx, &r.wy, &r.wz, &r.radius, &r.mass, &r.contacts};
    bool ok = static_cast<bool>(row >> r.id);
    for (double* p : v) ok = ok && static_cast<bool>(row >> *p) && std::isfinite(*p);
    if (!ok) malformed(file, line, "not " + std::to_string(dump_columns().size()) + " finite numbers");
  }
  return f;
}

std::string version_from_banner(const std::string& text) {
  static const std::regex banner(R"(LIGGGHTS \(Version ([^,)]+))");
  std::smatch m;
  return std::regex_search(text, m, banner) ? m[1].str() : std::string();
}

LogFacts read_log(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("LIGGGHTS log " + file.string() + " is missing: the case has not run");
  LogFacts facts;
  const std::regex loop(R"(Loop time of ([0-9.eE+-]+) on ([0-9]+) procs for ([0-9]+) steps)");
  const std::regex settled(R"(vibcon_settled time_s ([0-9.eE+-]+) ke_ratio ([0-9.eE+-]+))");
  const std::regex memory(R"(Memory usage per processor = ([0-9.eE+-]+) Mbytes)");
  std::string s;
  std::smatch m;
  while (std::getline(in, s)) {
    if (facts.version.empty()) facts.version = version_from_banner(s);
    if (std::regex_search(s, m, loop)) {
      facts.loop_time_s = std::stod(m[1]);
      facts.ranks = std::stoi(m[2]);
      facts.loop_steps = std::stoll(m[3]);
    } else if (std::regex_search(s, m, settled)) {
      facts.settle_time_s = std::stod(m[1]);
      facts.settle_ke_ratio = std::stod(m[2]);
    } else if (s == "vibcon_unsettled") {
      facts.unsettled = true;
    } else if (std::regex_search(s, m, memory)) {
      facts.memory_per_rank_mb = std::max(facts.memory_per_rank_mb, std::stod(m[1]));
    }
  }
  return facts;
}

namespace {

std::vector<std::pair<std::int64_t, fs::path>> dump_files(const fs::path& dir) {
  std::vector<std::pair<std::int64_t, fs::path>> files;
  if (!fs::is_directory(dir)) return files;
  const std::regex name(R"(vib_([0-9]+)\.txt)");
  for (const auto& e : fs::directory_iterator(dir)) {
    std::smatch m;
    const std::string n = e.path().filename().string();
    if (std::regex_match(n, m, name)) files.emplace_back(std::stoll(m[1]), e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// One time-series row of a frame, as dem/probes.cpp defines the columns. LIGGGHTS' force
// includes gravity; the embedded engine's F_px does not, so m g_x is taken off.
Sample sample_of(const Frame& f, double t, const Scenario& s, double discharged_mass, double last_vc,
                 double running_vc) {
  const std::size_t n = f.rows.size();
  const double vt = s.drive.x_velocity(t);
  double sum_v = 0.0, sum_f = 0.0, ke = 0.0, contacts = 0.0;
  for (const DumpRow& r : f.rows) {
    sum_v += r.vx;
    sum_f += r.fx - r.mass * s.gravity_along();
    const double inertia = 0.4 * r.mass * r.radius * r.radius;
    ke += 0.5 * r.mass * (r.vx * r.vx + r.vy * r.vy + r.vz * r.vz) +
          0.5 * inertia * (r.wx * r.wx + r.wy * r.wy + r.wz * r.wz);
    contacts += r.contacts;
  }
  const double inv_n = n ? 1.0 / static_cast<double>(n) : 0.0;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return f.rows[a].z != f.rows[b].z ? f.rows[a].z < f.rows[b].z : f.rows[a].id < f.rows[b].id;
  });
  std::array<double, 3> layer{};
  for (int l = 0; l < 3; ++l) {
    const std::size_t lo = n * l / 3, hi = n * (l + 1) / 3;
    double sum = 0.0;
    for (std::size_t k = lo; k < hi; ++k) sum += f.rows[order[k]].vx;
    layer[l] = hi > lo ? sum / static_cast<double>(hi - lo) - vt : 0.0;
  }
  Sample row;
  // contact/atom counts each particle-particle contact at both particles.
  row.v = {t, s.drive.x(t), vt, sum_v * inv_n - vt, last_vc, running_vc, sum_f * inv_n, ke, discharged_mass,
           layer[0], layer[1], layer[2], static_cast<double>(n), std::round(0.5 * contacts)};
  return row;
}

// The case file and scenario a vibcon case folder holds.
struct CaseInputs {
  nlohmann::json c;
  CasePlan plan;
  Scenario scenario;
  nlohmann::json settings;
};

CaseInputs read_case_inputs(const fs::path& dir) {
  if (!fs::exists(dir / case_file))
    throw std::runtime_error("LIGGGHTS case " + dir.string() + ": no " + case_file + " (not a vibcon case folder)");
  CaseInputs in;
  try {
    in.c = nlohmann::json::parse(read_text_file((dir / case_file).string()));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error((dir / case_file).string() + ": malformed JSON: " + e.what());
  }
  in.plan = plan_from_json(in.c.value("plan", nlohmann::json::object()));
  in.scenario = read_scenario_file((dir / scenario_file).string());
  in.settings = in.c.value("dem_settings", nlohmann::json::object());
  return in;
}

// std::runtime_error unless the log shows a settled bed and the whole vibration run.
void check_log_complete(const LogFacts& log, const CaseInputs& in, const fs::path& dir) {
  if (log.unsettled) {
    // The embedded engine's words (dem/preparation.cpp), so a campaign reads the same either way.
    std::ostringstream msg;
    msg << "the bed did not settle within " << in.settings.value("settle_max_time_s", 0.0)
        << " s: mean kinetic energy per particle is " << log.settle_ke_ratio << " m g d, the threshold "
        << in.settings.value("settle_ke_ratio", 0.0) << " (raise --settle-max-time-s or --settle-ke-ratio)";
    throw std::runtime_error(msg.str());
  }
  const CasePlan& p = in.plan;
  if (log.loop_steps != p.vibration_steps)
    throw std::runtime_error("LIGGGHTS log " + (dir / log_file).string() + ": the vibration run did not complete (" +
                             (log.loop_steps < 0 ? std::string("no finished run") : "last run " + std::to_string(log.loop_steps) + " steps") +
                             ", the deck asks for " + std::to_string(p.vibration_steps) + ")");
}

// What the dumps give: the time series, the per-period v_c and what left the trough.
struct DumpMeasurement {
  std::vector<Sample> rows;
  std::vector<double> period_vc;
  std::size_t particles_final = 0, discharged = 0;
  double discharged_mass = 0.0;
};

DumpMeasurement measure_dumps(const CaseInputs& in, const fs::path& dir) {
  const CasePlan& p = in.plan;
  const Scenario& s = in.scenario;
  const int transient = in.settings.value("transient_periods", 2);
  const auto files = dump_files(dir / dump_folder);
  const std::int64_t expected = p.vibration_steps / p.steps_per_sample + 1;
  if (static_cast<std::int64_t>(files.size()) != expected || files.front().first != 0 ||
      files.back().first != p.vibration_steps)
    throw std::runtime_error("LIGGGHTS output " + (dir / dump_folder).string() + ": " + std::to_string(files.size()) +
                             " dumps, the deck writes " + std::to_string(expected) + " (steps 0 to " +
                             std::to_string(p.vibration_steps) + ")");

  const double dt = p.time_step_s;
  std::unordered_map<std::int64_t, double> start_x;  // x of each id at the period start
  double start_t = 0.0, initial_mass = 0.0;
  DumpMeasurement m;
  for (const auto& [step, path] : files) {
    const Frame f = read_dump(path);
    if (f.step != step) malformed(path, 2, "time step " + std::to_string(f.step) + " differs from the file name");
    const double t = static_cast<double>(step) * dt;
    double mass = 0.0;
    for (const DumpRow& r : f.rows) mass += r.mass;
    if (step == 0) {
      if (static_cast<int>(f.rows.size()) != p.particles)
        throw std::runtime_error("LIGGGHTS inserted " + std::to_string(f.rows.size()) + " of the " +
                                 std::to_string(p.particles) + " particles the deck asks for (hopper too small or "
                                 "particles lost while settling); raise --hopper-radius-mm or --hopper-height-mm");
      initial_mass = mass;
    }
    m.discharged = static_cast<std::size_t>(p.particles) - f.rows.size();
    m.discharged_mass = initial_mass - mass;
    if (step == 0 || step % p.steps_per_period == 0) {
      if (step > 0) {
        double sum = 0.0;
        std::size_t n = 0;
        for (const DumpRow& r : f.rows) {
          const auto it = start_x.find(r.id);
          if (it == start_x.end()) continue;
          sum += r.x - it->second;
          ++n;
        }
        const double mean_dx = n ? sum / static_cast<double>(n) : 0.0;
        m.period_vc.push_back((mean_dx - (s.drive.x(t) - s.drive.x(start_t))) / (t - start_t));
      }
      start_x.clear();
      for (const DumpRow& r : f.rows) start_x[r.id] = r.x;
      start_t = t;
    }
    const PeriodStats st = period_stats(m.period_vc, transient);
    m.rows.push_back(sample_of(f, t, s, m.discharged_mass, m.period_vc.empty() ? 0.0 : m.period_vc.back(), st.mean_m_s));
    m.particles_final = f.rows.size();
  }
  return m;
}

// The settling this case's bed had: its own, or that of the settled state it started from
// (which then also gets its settled/heap.json when the case settled here).
void record_settling(const CaseInputs& in, const LogFacts& log, const fs::path& dir, DemResult& r) {
  const nlohmann::json from = in.c.value("settled_from", nlohmann::json());
  const bool settled_here = from.is_null();
  r.settle_time_s = settled_here ? log.settle_time_s : from.at("settle_time_s").get<double>();
  r.settle_kinetic_energy_ratio = settled_here ? log.settle_ke_ratio : from.at("settle_ke_ratio").get<double>();
  const fs::path own_settled = dir / settled_folder;
  if (settled_here && fs::exists(own_settled / settled_restart_file))
    write_file_atomically(own_settled / settled_info_file,
                          nlohmann::json{{"preparation_hash", in.c.value("preparation_hash", "")},
                                         {"settle_time_s", r.settle_time_s},
                                         {"settle_ke_ratio", r.settle_kinetic_energy_ratio},
                                         {"particles", in.plan.particles},
                                         {"liggghts_version", log.version},
                                         {"created_utc", utc_timestamp()}}
                                  .dump(2) + "\n");
  r.settled_from = settled_here ? own_settled.string() : from.at("path").get<std::string>();
  r.liggghts->settled_here = settled_here;
}

}  // namespace

DemResult read_case(const fs::path& dir) {
  const CaseInputs in = read_case_inputs(dir);
  const LogFacts log = read_log(dir / log_file);
  check_log_complete(log, in, dir);
  DumpMeasurement m = measure_dumps(in, dir);
  write_timeseries_csv(dir / timeseries_file, m.rows);

  const Scenario& s = in.scenario;
  const CasePlan& p = in.plan;
  const double steps = static_cast<double>(p.vibration_steps);
  DemResult r;
  r.engine = liggghts_engine_name;
  r.engine_version = log.version;
  r.measure(m.period_vc, in.settings.value("transient_periods", 2));
  r.vibration_strength = vibration_strength(s);
  r.vibrated_time_s = steps * p.time_step_s;
  r.particles_initial = static_cast<std::size_t>(p.particles);
  r.particles_final = m.particles_final;
  r.discharged_particles = m.discharged;
  r.discharged_mass_kg = m.discharged_mass;
  r.steps = static_cast<std::uint64_t>(p.vibration_steps);
  r.time_step_s = p.time_step_s;
  r.rayleigh_time_step_s = rayleigh_time_step(s);
  r.wall_time_s = log.loop_time_s;
  r.particle_steps_per_s =
      log.loop_time_s > 0 ? steps * static_cast<double>(m.particles_final) / log.loop_time_s : 0.0;
  r.threads = log.ranks;
  r.bond_number = bond_number(s, settings_from_json(in.settings));
  r.liggghts = LiggghtsRunFacts{log.ranks, log.memory_per_rank_mb, false, in.c.value("plan", nlohmann::json::object())};
  record_settling(in, log, dir, r);
  r.dem_settings = in.settings;
  r.scenario = scenario_to_json(s);
  r.provenance = provenance(s, in.c.value("seed", std::uint64_t{1}));
  write_dem_result(dir, r);
  return r;
}

}  // namespace vibcon::dem::liggghts
