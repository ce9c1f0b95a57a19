// Judging the paper's facts against a DEM dataset or a model (see facts_check.hpp).
#include "calibrate/facts_check.hpp"

#include <algorithm>
#include <cmath>

#include "calibrate/point_overrides.hpp"
#include "core/metrics.hpp"
#include "core/input_error.hpp"
#include "core/observed_state.hpp"
#include "core/units.hpp"

namespace vibcon::calibrate {

namespace {

bool close(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)) + 1e-15; }

// The same operating point: drive, inclination, floor and gravity. The bed, the material and
// the DEM set-up are the observer's own (they are what a set-up varies).
bool same_point(const Scenario& a, const Scenario& b) {
  const FinProfile &fa = a.trough.fins, &fb = b.trough.fins;
  const bool same_floor = fa.is_smooth() == fb.is_smooth() &&
                          (fa.is_smooth() || (close(fa.tan_alpha(), fb.tan_alpha()) &&
                                              close(fa.tan_beta(), fb.tan_beta()) && close(fa.height_m(), fb.height_m())));
  return same_floor && close(a.drive.amplitude_m(), b.drive.amplitude_m()) &&
         close(a.drive.frequency_hz(), b.drive.frequency_hz()) && close(a.trough.incline_rad, b.trough.incline_rad) &&
         close(a.gravity(), b.gravity());
}

bool allowed(const std::vector<FlowState>& states, FlowState s) {
  return std::find(states.begin(), states.end(), s) != states.end();
}

}  // namespace

FlowState StateRule::state(double v_c, const Scenario& fact) const {
  if (observation_s <= 0.0) return classify_flow(v_c);
  return observed_flow_state(v_c, paper_observation(fact, observation_s));
}

std::string StateRule::describe(const Scenario& fact) const {
  if (observation_s <= 0.0)
    return "velocity rule: State 3 when v_c >= +" + format_number(units::m_to_mm(stationary_velocity_m_s), 3) +
           " mm/s, State 2 when v_c <= -" + format_number(units::m_to_mm(stationary_velocity_m_s), 3) + " mm/s";
  const ObservationWindow w = paper_observation(fact, observation_s);
  return "observed as the paper does, over a " + format_number(observation_s, 4) + " s run: the heap (" +
         format_number(units::m_to_mm(heap_length_m(fact)), 3) + " mm long) must move " +
         format_number(units::m_to_mm(w.distance_to_hole_m), 3) + " mm to reach the hole or the bottom end, so |v_c| >= " +
         format_number(units::m_to_mm(observable_velocity_m_s(w)), 3) + " mm/s";
}

nlohmann::json state_rule_to_json(const StateRule& rule, const Scenario& fact) {
  if (rule.observation_s <= 0.0) return {{"rule", "velocity"}, {"threshold_mm_s", units::m_to_mm(stationary_velocity_m_s)}};
  const ObservationWindow w = paper_observation(fact, rule.observation_s);
  return {{"rule", "observed"},
          {"observation_s", rule.observation_s},
          {"heap_length_mm", units::m_to_mm(heap_length_m(fact))},
          {"distance_to_hole_mm", units::m_to_mm(w.distance_to_hole_m)},
          {"distance_to_bottom_mm", units::m_to_mm(w.distance_to_bottom_m)},
          {"threshold_mm_s", units::m_to_mm(observable_velocity_m_s(w))}};
}

FactObserver dataset_observer(const Dataset& dem) {
  return [&dem](const Scenario& s) -> std::optional<FactObservation> {
    for (const DataPoint& p : dem.points) {
      if (!p.velocity_m_s || !same_point(p.scenario, s)) continue;
      return FactObservation{*p.velocity_m_s, p.velocity_spread_m_s, p.periods};
    }
    return std::nullopt;
  };
}

FactsReport judge_facts(const Dataset& facts, const FactObserver& observe, const StateRule& rule) {
  FactsReport r;
  for (const DataPoint& f : facts.points) {
    FactVerdict v;
    v.id = f.id;
    v.note = f.note;
    v.source = f.source;
    v.expected = f.allowed_states;
    v.expected_rate_per_s = f.rate_per_s;
    if (f.source == Source::Dem) v.expected_v_c_m_s = f.velocity_m_s;
    v.observed = observe(f.scenario);
    FactsTally& states = f.source == Source::Experiment ? r.experiment_states : r.paper_dem_states;
    if (!v.expected.empty()) ++states.total;
    if (v.expected_rate_per_s) ++r.rates.total;
    if (v.observed) {
      // The paper's own DEM states are its v_c signs over a 4 s run, not a watched heap.
      const StateRule& judged_by = f.source == Source::Dem ? StateRule{} : rule;
      v.observed_state = judged_by.state(v.observed->v_c_m_s, f.scenario);
      // Nothing reaches the silo unless the heap is seen to reach the hole.
      v.observed_rate_per_s =
          v.observed_state == FlowState::Conveyed ? conveying_rate_per_s(v.observed->v_c_m_s, f.scenario) : 0.0;
      if (!v.expected.empty()) {
        ++states.judged;
        v.state_right = allowed(v.expected, v.observed_state);
        if (v.state_right) ++states.right;
      }
      if (v.expected_rate_per_s) {
        ++r.rates.judged;
        v.rate_within_tolerance =
            std::abs(v.observed_rate_per_s - *v.expected_rate_per_s) <= rate_tolerance * *v.expected_rate_per_s;
        if (*v.rate_within_tolerance) ++r.rates.right;
      }
    }
    r.verdicts.push_back(std::move(v));
  }
  // Table 1 No. 4: 0.6 mm, 50 Hz, theta from 1 to 10 deg; the text gives the trend only.
  for (double theta_deg : {1.0, 5.0, 10.0}) {
    const nlohmann::json at = {{"amplitude_mm", 0.6}, {"frequency_hz", 50.0}, {"incline_deg", theta_deg}};
    const auto o = observe(apply_overrides(facts.base, at, "inclination series"));
    if (o) r.incline_v_c_m_s.emplace_back(theta_deg, o->v_c_m_s);
  }
  if (r.incline_v_c_m_s.size() >= 2) {
    // R_c falls: conveyed (R_c > 0) at every inclination, and less so at each steeper one. A
    // bed that flows down faster on a steeper trough has R_c = 0 throughout.
    bool falls = true;
    for (std::size_t k = 0; k < r.incline_v_c_m_s.size(); ++k) {
      falls = falls && rule.state(r.incline_v_c_m_s[k].second, facts.base) == FlowState::Conveyed;
      if (k > 0) falls = falls && r.incline_v_c_m_s[k].second < r.incline_v_c_m_s[k - 1].second;
    }
    r.incline_falls = falls;
  }
  // Two more conveying points the text gives: Fig. 5's silo filling at 0.6 mm, 50 Hz, and the
  // highest R_c near 70 Hz at 0.6 mm (Table 1 No. 2).
  for (double f_hz : {50.0, 70.0}) {
    const nlohmann::json at = {{"amplitude_mm", 0.6}, {"frequency_hz", f_hz}};
    const auto o = observe(apply_overrides(facts.base, at, "conveying points"));
    ++r.conveyed_at_0_6_mm.total;
    if (!o) continue;
    ++r.conveyed_at_0_6_mm.judged;
    r.conveyed_at_0_6_mm_v_c_m_s.emplace_back(f_hz, o->v_c_m_s);
    if (rule.state(o->v_c_m_s, facts.base) == FlowState::Conveyed) ++r.conveyed_at_0_6_mm.right;
  }
  return r;
}

nlohmann::json facts_report_to_json(const FactsReport& r) {
  auto tally = [](const FactsTally& t) { return nlohmann::json{{"right", t.right}, {"judged", t.judged}, {"total", t.total}}; };
  nlohmann::json facts = nlohmann::json::array();
  for (const FactVerdict& v : r.verdicts) {
    nlohmann::json j = {{"id", v.id}, {"source", source_name(v.source)}, {"note", v.note}};
    nlohmann::json expected = nlohmann::json::array();
    for (FlowState s : v.expected) expected.push_back(state_number(s));
    j["expected_states"] = expected;
    if (v.expected_rate_per_s) j["expected_rate_per_s"] = *v.expected_rate_per_s;
    if (v.expected_v_c_m_s) j["expected_v_c_mm_s"] = units::m_to_mm(*v.expected_v_c_m_s);
    if (v.observed) {
      j["v_c_mm_s"] = units::m_to_mm(v.observed->v_c_m_s);
      j["v_c_spread_mm_s"] = units::m_to_mm(v.observed->spread_m_s);
      j["periods"] = v.observed->periods;
      j["state"] = state_number(v.observed_state);
      j["rate_per_s"] = v.observed_rate_per_s;
      if (!v.expected.empty()) j["state_right"] = v.state_right;
      if (v.rate_within_tolerance) j["rate_within_tolerance"] = *v.rate_within_tolerance;
    } else {
      j["observed"] = false;
    }
    facts.push_back(j);
  }
  nlohmann::json incline = nlohmann::json::array();
  for (const auto& [deg, v] : r.incline_v_c_m_s) incline.push_back({{"incline_deg", deg}, {"v_c_mm_s", units::m_to_mm(v)}});
  nlohmann::json j = {{"experiment_states", tally(r.experiment_states)},
                      {"paper_dem_states", tally(r.paper_dem_states)},
                      {"rates_within_tolerance", tally(r.rates)},
                      {"rate_tolerance", rate_tolerance},
                      {"incline_series", incline},
                      {"conveyed_at_0_6_mm", tally(r.conveyed_at_0_6_mm)},
                      {"facts", facts}};
  j["incline_falls"] = r.incline_falls ? nlohmann::json(*r.incline_falls) : nlohmann::json(nullptr);
  return j;
}

}  // namespace vibcon::calibrate
