// `vibcon facts`: the paper's facts, one by one, against a reduced model (the same choice of
// model and calibration as `predict`) or against a DEM dataset's points at the same operating
// points: the flow states of the experiment and of the paper's DEM, the two R_c values and the
// inclination trend, with the count of each that is right.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "calibrate/calibration_file.hpp"
#include "calibrate/facts_check.hpp"
#include "cli/commands.hpp"
#include "cli/model_options.hpp"
#include "core/data_paths.hpp"
#include "core/input_error.hpp"
#include "core/provenance.hpp"
#include "core/text_file.hpp"
#include "core/units.hpp"

namespace vibcon::cli {

namespace {

struct FactsOptionsCli {
  std::string facts_path;  // empty: the shipped facts
  std::string dem_path;    // a DEM dataset instead of a model
  ModelOptions model;
  std::string json_path;
  std::optional<double> observe_s;  // none: vibcon's velocity rule
};

std::string expected_text(const calibrate::FactVerdict& v) {
  std::string t;
  if (v.expected.size() == 2) t = "State 1 or 2 (not conveyed)";
  else if (v.expected.size() == 1) t = "State " + std::to_string(state_number(v.expected[0]));
  if (v.expected_rate_per_s) t += (t.empty() ? "" : ", ") + format_number(*v.expected_rate_per_s, 3) + " /s";
  if (v.expected_v_c_m_s) t += ", " + format_number(units::m_to_mm(*v.expected_v_c_m_s), 4) + " mm/s";
  return t;
}

void print_report(const calibrate::FactsReport& r, const std::string& observer, const std::string& rule) {
  std::printf("vibcon facts: the paper's facts against %s\nstates: %s\n\n", observer.c_str(), rule.c_str());
  std::printf("| fact | paper | v_c mm/s (sd, periods) | state | R_c /s | right |\n|---|---|---|---|---|---|\n");
  for (const auto& v : r.verdicts) {
    if (!v.observed) {
      std::printf("| %s | %s | not observed | - | - | - |\n", v.id.c_str(), expected_text(v).c_str());
      continue;
    }
    std::string right = v.expected.empty() ? "" : v.state_right ? "state yes" : "state no";
    if (v.rate_within_tolerance) right += std::string(right.empty() ? "" : ", ") + (*v.rate_within_tolerance ? "R_c yes" : "R_c no");
    std::printf("| %s | %s | %+.3f (%.3f, %d) | %d | %.4f | %s |\n", v.id.c_str(), expected_text(v).c_str(),
                units::m_to_mm(v.observed->v_c_m_s), units::m_to_mm(v.observed->spread_m_s), v.observed->periods,
                state_number(v.observed_state), v.observed_rate_per_s, right.c_str());
  }
  auto tally = [](const char* what, const calibrate::FactsTally& t) {
    std::printf("%-32s %d of %d right", what, t.right, t.total);
    if (t.judged < t.total) std::printf(" (%d not observed)", t.total - t.judged);
    std::printf("\n");
  };
  std::printf("\n");
  tally("experiment's flow states:", r.experiment_states);
  tally("paper's DEM flow states:", r.paper_dem_states);
  std::printf("%-32s %d of %d within %.0f %%", "experiment's R_c:", r.rates.right, r.rates.total, 100.0 * calibrate::rate_tolerance);
  if (r.rates.judged < r.rates.total) std::printf(" (%d not observed)", r.rates.total - r.rates.judged);
  std::printf("\n%-32s %d of %d conveyed", "0.6 mm, 50 and 70 Hz conveyed:", r.conveyed_at_0_6_mm.right, r.conveyed_at_0_6_mm.total);
  if (!r.conveyed_at_0_6_mm_v_c_m_s.empty()) {
    std::printf(" (v_c");
    for (const auto& [f, v] : r.conveyed_at_0_6_mm_v_c_m_s) std::printf(" %+.3f", units::m_to_mm(v));
    std::printf(" mm/s)");
  }
  std::printf("\n%-32s ", "R_c falls as theta grows:");
  if (!r.incline_falls) {
    std::printf("not observed (0.6 mm, 50 Hz at 1 / 5 / 10 deg)\n");
    return;
  }
  std::printf("%s (v_c", *r.incline_falls ? "yes" : "no");
  for (const auto& [deg, v] : r.incline_v_c_m_s) std::printf(" %+.3f", units::m_to_mm(v));
  std::printf(" mm/s at");
  for (const auto& [deg, v] : r.incline_v_c_m_s) std::printf(" %g", deg);
  std::printf(" deg)\n");
}

void run(const FactsOptionsCli& o) {
  if (!o.json_path.empty()) require_writable_output("--json", o.json_path);
  const std::string facts_file = o.facts_path.empty() ? data_file("datasets/paper-facts.json").string() : o.facts_path;
  const calibrate::Dataset facts = calibrate::read_dataset(facts_file);
  if (o.observe_s) require_in_closed("--observe-s", *o.observe_s, 1.0, 1e6);
  const calibrate::StateRule rule{o.observe_s.value_or(0.0)};
  const std::string rule_text = rule.describe(facts.base);  // refuses a heap that cannot be watched
  calibrate::FactsReport report;
  std::string observer;
  nlohmann::json source;
  if (!o.dem_path.empty()) {
    const calibrate::Dataset dem = calibrate::read_dataset(o.dem_path);
    report = calibrate::judge_facts(facts, calibrate::dataset_observer(dem), rule);
    observer = "DEM dataset " + dem.name + " (" + o.dem_path + ")";
    source = {{"dem_dataset", o.dem_path}, {"dem_dataset_hash", dem.hash}};
  } else {
    const Model& model = chosen_model(o.model);
    const ModelChoice choice = chosen_parameters(o.model, model);
    const PredictOptions po;
    report = calibrate::judge_facts(facts, [&](const Scenario& s) -> std::optional<calibrate::FactObservation> {
      const Prediction p = model.predict(s, choice.parameters, po);
      return calibrate::FactObservation{p.conveying_velocity_m_s, p.period_spread_m_s, 0};
    }, rule);
    observer = "model " + model.name() + " (" + choice.calibration + ")";
    source = {{"model", model.name()}, {"calibration", choice.calibration}, {"parameters", calibrate::parameters_to_json(model, choice.parameters)}};
  }
  print_report(report, observer, rule_text);
  if (!o.json_path.empty()) {
    nlohmann::json j = calibrate::facts_report_to_json(report);
    j["observer"] = source;
    j["facts"] = {{"file", facts_file}, {"hash", facts.hash}, {"judged", j["facts"]}};
    j["state_rule"] = calibrate::state_rule_to_json(rule, facts.base);
    j["provenance"] = provenance(facts.base, 0);
    write_file_atomically(o.json_path, j.dump(2) + "\n");
  }
}

}  // namespace

void register_facts_command(CLI::App& app) {
  auto o = std::make_shared<FactsOptionsCli>();
  CLI::App* cmd = app.add_subcommand("facts", "The paper's facts, one by one, against a model (as predict chooses it) or a DEM dataset");
  add_model_options(*cmd, o->model);
  CLI::Option* dem = cmd->add_option("--dem", o->dem_path, "Judge this DEM dataset's points (vibcon campaign) instead of a model");
  for (const char* model_option : {"--model", "--calibration", "--param"}) dem->excludes(cmd->get_option(model_option));
  cmd->add_option("--facts", o->facts_path, "Facts dataset (default: the shipped data/datasets/paper-facts.json)");
  cmd->add_option("--json", o->json_path, "Also write the verdicts as JSON");
  cmd->add_option("--observe-s", o->observe_s,
                  "Judge states as the paper's experiment did, over a run this long [s]: State 3 when the heap reaches the "
                  "discharge hole, State 2 the bottom end (default: vibcon's |v_c| > 0.05 mm/s rule)");
  cmd->callback([o] { run(*o); });
}

}  // namespace vibcon::cli
