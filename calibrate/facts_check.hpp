// The paper's facts judged one by one against an observer: a DEM dataset's points at the
// same operating points, or a reduced model's predictions there. The facts themselves are a
// dataset (data/datasets/paper-facts.json: the experiment's ten flow states and its two R_c
// values, the paper's three DEM states with their v_c); the inclination trend (R_c falls as
// theta grows, 0.6 mm and 50 Hz) is judged on the observer's v_c at 1, 5 and 10 deg, and the
// conveying the text gives at 0.6 mm, 50 and 70 Hz on its v_c there.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibrate/dataset.hpp"

namespace vibcon::calibrate {

struct FactObservation {
  double v_c_m_s = 0.0;
  double spread_m_s = 0.0;  // period-to-period standard deviation (0: a model's periodic orbit)
  int periods = 0;          // periods behind the mean (0: not a sampled mean)
};

// What the observer sees at a scenario; none where it has no such point.
using FactObserver = std::function<std::optional<FactObservation>(const Scenario&)>;

struct FactVerdict {
  std::string id, note;
  Source source = Source::Experiment;  // Dem: a fact of the paper's own DEM
  std::vector<FlowState> expected;     // the states the fact allows (empty: a rate-only fact)
  std::optional<double> expected_rate_per_s, expected_v_c_m_s;
  std::optional<FactObservation> observed;
  FlowState observed_state = FlowState::Stationary;
  double observed_rate_per_s = 0.0;  // R_c through core's throughput relation
  bool state_right = false;
  std::optional<bool> rate_within_tolerance;  // R_c within rate_tolerance of the paper's
};

struct FactsTally {
  int right = 0, judged = 0, total = 0;
};

struct FactsReport {
  std::vector<FactVerdict> verdicts;
  FactsTally experiment_states, paper_dem_states, rates;
  // v_c at 0.6 mm, 50 Hz and theta = 1, 5, 10 deg (where observed) and whether it falls.
  std::vector<std::pair<double, double>> incline_v_c_m_s;
  std::optional<bool> incline_falls;  // conveyed at every theta, and less at each steeper one
  // Conveyed at 0.6 mm and 50 Hz (the paper's Fig. 5) and 70 Hz (the peak of Table 1 No. 2).
  FactsTally conveyed_at_0_6_mm;
  std::vector<std::pair<double, double>> conveyed_at_0_6_mm_v_c_m_s;  // (f_hz, v_c)
};

// R_c counts as right within this fraction of the paper's value (the ground-truth goal).
inline constexpr double rate_tolerance = 0.3;

// How an observed v_c becomes a flow state at a fact's scenario: vibcon's velocity rule
// (classify_flow), or the paper's own judgement of a run of given length (observed_state.hpp).
// The paper's DEM facts are always judged by the velocity rule: the paper read them so.
struct StateRule {
  // 0: the velocity rule; > 0: the heap must reach the hole (or the bottom end) within this.
  double observation_s = 0.0;
  FlowState state(double v_c_m_s, const Scenario& fact) const;
  std::string describe(const Scenario& fact) const;
};

FactsReport judge_facts(const Dataset& facts, const FactObserver& observe, const StateRule& rule = {});

// An observer that reads a DEM dataset: the point whose scenario has the same drive,
// inclination, fins and gravity (the first such point; none when there is none).
FactObserver dataset_observer(const Dataset& dem);

nlohmann::json facts_report_to_json(const FactsReport& r);
nlohmann::json state_rule_to_json(const StateRule& rule, const Scenario& fact);

}  // namespace vibcon::calibrate
