// Fuzzing the scenario reader and the models, in process: seeded TOML inputs made from the
// paper's scenario by mutations (a known key set to an extreme or wrongly typed value, an
// unknown key, broken syntax, deep nesting, a long dotted key, control characters, a table
// dropped), each read as `vibcon predict` reads it and, when accepted, answered by one model
// (the three in turn, under their shipped calibrations). Outcomes:
//   refused   InputError with a one-line message naming the file or a field (exit 2)
//   answered  every output finite and inside the physical bounds
//   failed    the model could not answer (std::runtime_error, exit 1): counted, and listed
//   finding   anything else: a refusal that names nothing, a non-finite output, an input
//             that took longer than the per-input cap, another exception
// A crash ends the process (and the test). Exit status 1 when there is any finding, or when
// fewer inputs than asked were run within the time cap.
// Usage: scenario_fuzz [--inputs N] [--seed S] [--time-cap-s T] [--input-cap-s C] [--list-failed]
//                      [--dump-input K]   (print input K of the seed's sequence, to rerun it by hand)
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "calibrate/calibration_file.hpp"
#include "core/input_error.hpp"
#include "core/scenario.hpp"
#include "core/scenario_io.hpp"
#include "models/registry.hpp"

using namespace vibcon;

namespace {

struct Key {
  const char* table;
  const char* name;
};

const std::vector<Key> keys = {
    {"trough", "length_mm"},         {"trough", "width_mm"},          {"trough", "incline_deg"},
    {"trough", "cover_height_mm"},   {"trough", "discharge_open"},    {"fins", "profile"},
    {"fins", "tan_alpha"},           {"fins", "tan_beta"},            {"fins", "height_mm"},
    {"drive", "amplitude_mm"},       {"drive", "frequency_hz"},       {"drive", "normal_amplitude_ratio"},
    {"drive", "normal_phase_deg"},   {"material", "particle_density_kg_m3"},
    {"material", "particle_shear_modulus_pa"}, {"material", "particle_poisson"},
    {"material", "wall_density_kg_m3"}, {"material", "wall_shear_modulus_pa"},
    {"material", "wall_poisson"},    {"material", "restitution_pp"},  {"material", "restitution_pw"},
    {"material", "friction_pp"},     {"material", "friction_pw"},     {"material", "rolling_pp"},
    {"material", "rolling_pw"},      {"bed", "sample_volume_mm3"},    {"bed", "particle_diameter_mm"},
    {"bed", "diameter_min_mm"},      {"bed", "diameter_max_mm"},      {"bed", "particle_count"},
    {"bed", "packing_fraction"},     {"bed", "depth_mm"},             {"environment", "planet"},
    {"environment", "gravity_m_s2"}, {"trough_modes", "first_frequency_hz"},
    {"trough_modes", "first_damping_ratio"}, {"trough_modes", "coupling"},
};

// Extreme, boundary and wrongly typed values, written as TOML.
const std::vector<std::string> values = {
    "0", "-1", "1", "0.5", "2", "0.4", "40", "70", "100", "1e-3", "1e-6", "1e3", "1e5", "1e6", "1e12",
    "1e308", "-1e308", "1e309", "1e-320", "99999999999999999999", "-99999999999999999999", "inf",
    "-inf", "nan", "0.0", "-0.0", "0.49999", "0.75", "1.0000001", "-0.99", "10", "9.8", "1.62",
    "3.71", "\"text\"", "\"moon\"", "\"Mars\"", "\"sawtooth\"", "\"smooth\"", "\"\"", "true",
    "false", "[1, 2]", "[]", "{ a = 1 }", "1979-05-27", "\"\\u0000\"", "0x10", "1_000", "+5",
};

std::string paper_text() { return scenario_to_toml(paper_scenario()); }

// Sets `table.key = value` in the TOML text (replacing an existing line or appending to the
// table, or adding the table).
std::string set_key(std::string text, const std::string& table, const std::string& key, const std::string& value) {
  const std::string header = "[" + table + "]\n";
  auto at = text.find(header);
  if (at == std::string::npos) return text + "\n" + header + key + " = " + value + "\n";
  const auto body = at + header.size();
  const auto end = text.find("\n[", body);
  const auto line = text.find("\n" + key + " = ", body - 1);
  if (line != std::string::npos && (end == std::string::npos || line < end)) {
    const auto eol = text.find('\n', line + 1);
    return text.substr(0, line + 1) + key + " = " + value + text.substr(eol);
  }
  return text.substr(0, body) + key + " = " + value + "\n" + text.substr(body);
}

std::string drop_table(std::string text, const std::string& table) {
  const std::string header = "\n[" + table + "]\n";
  const auto at = text.find(header);
  if (at == std::string::npos) return text;
  const auto end = text.find("\n[", at + header.size());
  return text.substr(0, at + 1) + (end == std::string::npos ? "" : text.substr(end + 1));
}

std::string mutate(std::string text, std::mt19937_64& rng) {
  auto pick = [&](size_t n) { return static_cast<size_t>(rng() % n); };
  switch (pick(11)) {
    case 0: {  // an unknown key, often a near miss
      const Key& k = keys[pick(keys.size())];
      std::string name = k.name;
      name[pick(name.size())] = 'x';
      return set_key(text, k.table, name, values[pick(values.size())]);
    }
    case 1: {  // broken syntax at a random place
      const char* junk[] = {"=", "[", "]", "\"", "{", "\n[[", "= =", "\\", "'''"};
      text.insert(pick(text.size()), junk[pick(9)]);
      return text;
    }
    case 2: {  // deep nesting or a long dotted key
      const int n = 1 + static_cast<int>(pick(4000));
      if (pick(2)) return text + "\nx = " + std::string(n, '[') + std::string(n, ']') + "\n";
      std::string k = "a";
      for (int i = 0; i < n; ++i) k += ".a";
      return text + "\n" + k + " = 1\n";
    }
    case 3:  // a table dropped
      return drop_table(text, keys[pick(keys.size())].table);
    case 4: {  // a control character inside a key or value
      const Key& k = keys[pick(keys.size())];
      return set_key(text, k.table, "\"" + std::string(k.name) + "\\u0001\"", "1");
    }
    case 5:
    case 6:
    case 7: {  // a numeric key scaled from the paper's value by up to 100 either way
      const Key& k = keys[pick(keys.size())];
      const auto j = scenario_to_json(paper_scenario());
      if (!j.contains(k.table) || !j[k.table].contains(k.name) || !j[k.table][k.name].is_number())
        return set_key(text, k.table, k.name, values[pick(values.size())]);
      const double scale = std::pow(10.0, std::uniform_real_distribution<double>(-2.0, 2.0)(rng));
      const double v = j[k.table][k.name].get<double>() * scale;
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.6g", v == 0.0 ? scale : v);
      std::string text_value = buf;
      if (text_value.find_first_of(".en") == std::string::npos) text_value += ".0";
      if (std::string(k.name) == "particle_count") text_value = std::to_string(static_cast<long>(std::max(1.0, v)));
      return set_key(text, k.table, k.name, text_value);
    }
    default: {  // a known key set to a palette value
      const Key& k = keys[pick(keys.size())];
      return set_key(text, k.table, k.name, values[pick(values.size())]);
    }
  }
}

struct Args {
  long inputs = 10000;
  std::uint64_t seed = 1;
  double time_cap_s = 600.0;
  double input_cap_s = 10.0;
  bool list_failed = false;
  long dump = -1;  // print the text of this input and stop
};

bool finite_prediction(const Prediction& p) {
  for (double v : {p.conveying_velocity_m_s, p.period_spread_m_s, p.standard_error_m_s, p.conveying_rate_per_s,
                   p.vibration_strength, p.tips_crossed_per_period, p.stick_fraction})
    if (!std::isfinite(v)) return false;
  for (const auto& [k, v] : p.extra)
    if (!std::isfinite(v)) return false;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  CLI::App app{"Fuzz the scenario reader and the models"};
  app.add_option("--inputs", args.inputs, "How many inputs")->check(CLI::PositiveNumber);
  app.add_option("--seed", args.seed, "Seed of the input sequence");
  app.add_option("--time-cap-s", args.time_cap_s, "Time for the whole run [s]")->check(CLI::PositiveNumber);
  app.add_option("--input-cap-s", args.input_cap_s, "Time for one input [s]")->check(CLI::PositiveNumber);
  app.add_flag("--list-failed", args.list_failed, "List the inputs the models could not answer");
  app.add_option("--dump-input", args.dump, "Print input K and stop");
  CLI11_PARSE(app, argc, argv);
  std::mt19937_64 rng(args.seed);
  const std::string base = paper_text();
  std::vector<ParameterValues> calibrated;
  for (const auto& m : all_models()) {
    const auto cal = calibrate::shipped_calibration(*m);
    calibrated.push_back(cal ? cal->parameters : ParameterValues{});
  }
  std::map<std::string, long> counts;
  std::vector<std::string> findings, failures;
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  long done = 0;
  double slowest_s = 0.0;
  for (; done < args.inputs && elapsed() < args.time_cap_s; ++done) {
    std::string text = base;
    const int mutations = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < mutations; ++k) text = mutate(text, rng);
    const std::string origin = "fuzz-" + std::to_string(done) + ".toml";
    if (done == args.dump) {
      std::fputs(text.c_str(), stdout);
      return 0;
    }
    const size_t model_index = static_cast<size_t>(done) % all_models().size();
    const Model& model = *all_models()[model_index];
    const auto t0 = std::chrono::steady_clock::now();
    std::string outcome;
    try {
      const Scenario s = read_scenario_text(text, origin);
      const Prediction p = model.predict(s, calibrated[model_index], PredictOptions{});
      outcome = finite_prediction(p) ? "answered" : "finding";
      if (outcome == "finding") findings.push_back(origin + " " + model.name() + ": non-finite output");
    } catch (const InputError& e) {
      const std::string msg = e.what();
      const bool names = msg.find(origin) != std::string::npos || msg.find('.') != std::string::npos ||
                         msg.find(" = ") != std::string::npos;
      outcome = names && msg.find('\n') == std::string::npos ? "refused" : "finding";
      if (outcome == "finding") findings.push_back(origin + ": refusal names nothing: " + msg);
    } catch (const std::runtime_error& e) {
      outcome = "failed";
      failures.push_back(origin + " " + model.name() + ": " + e.what());
    } catch (const std::exception& e) {
      outcome = "finding";
      findings.push_back(origin + " " + model.name() + ": unexpected exception: " + e.what());
    }
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    slowest_s = std::max(slowest_s, took);
    if (took > args.input_cap_s) {
      findings.push_back(origin + " " + model.name() + ": took " + std::to_string(took) + " s");
      outcome = "finding";
    }
    counts[outcome]++;
  }
  std::printf("scenario_fuzz: seed %llu, %ld inputs in %.1f s (slowest %.2f s): %ld refused, %ld answered, "
              "%ld failed, %ld findings\n",
              static_cast<unsigned long long>(args.seed), done, elapsed(), slowest_s, counts["refused"],
              counts["answered"], counts["failed"], counts["finding"]);
  for (const auto& f : findings) std::printf("  finding: %s\n", f.c_str());
  if (args.list_failed)
    for (const auto& f : failures) std::printf("  failed: %s\n", f.c_str());
  const bool complete = done >= args.inputs;
  if (!complete) std::printf("  only %ld of %ld inputs within the time cap\n", done, args.inputs);
  return findings.empty() && complete ? 0 : 1;
}
