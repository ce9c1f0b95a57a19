// Judging the paper's facts: an observer that answers each fact as the paper does scores every
// fact, one wrong sign costs exactly that fact, R_c counts only within 30 %, the inclination
// trend is read from 1 / 5 / 10 deg and needs conveying, and a DEM dataset is matched by operating point (drive,
// inclination, floor), not by its bed or set-up.
#include <catch2/catch.hpp>

#include <cmath>

#include "calibrate/facts_check.hpp"
#include "calibrate/point_overrides.hpp"
#include "core/data_paths.hpp"
#include "core/observed_state.hpp"
#include "core/units.hpp"

using namespace vibcon;
using namespace vibcon::calibrate;

namespace {

const Dataset& facts() {
  static const Dataset d = read_dataset(data_file("datasets/paper-facts.json").string());
  return d;
}

const DataPoint& fact(const std::string& id) {
  for (const auto& p : facts().points)
    if (p.id == id) return p;
  throw std::runtime_error("no fact " + id);
}

bool same_drive(const Scenario& a, const Scenario& b) {
  return std::abs(a.drive.amplitude_m() - b.drive.amplitude_m()) < 1e-12 &&
         std::abs(a.drive.frequency_hz() - b.drive.frequency_hz()) < 1e-9 &&
         a.trough.fins.is_smooth() == b.trough.fins.is_smooth();
}

// The paper's own answer at each fact: 0 where the heap stays or is not conveyed, -1 mm/s
// where it flows down, the v_c of the paper's R_c (or +5 mm/s) where it is conveyed; along the
// inclination series a v_c that falls with theta.
std::optional<FactObservation> paper_answer(const Scenario& s) {
  const double theta_deg = units::rad_to_deg(s.trough.incline_rad);
  if (std::abs(theta_deg - 5.0) > 1e-9) return FactObservation{units::mm_to_m(20.0 - theta_deg), 0.0, 0};
  for (const DataPoint& f : facts().points) {
    if (!same_drive(f.scenario, s)) continue;
    if (f.source == Source::Dem && f.velocity_m_s) return FactObservation{*f.velocity_m_s, 0.0, 0};
    if (f.rate_per_s) return FactObservation{*f.rate_per_s / conveying_rate_per_s(1.0, f.scenario), 0.0, 0};
    const FlowState want = f.allowed_states.front();
    const double v = want == FlowState::Stationary ? 0.0 : want == FlowState::DownToBottom ? -1e-3 : 5e-3;
    return FactObservation{v, 0.0, 0};
  }
  for (double f_hz : {50.0, 70.0})  // Fig. 5's point (the series' own 5 deg) and the peak near 70 Hz
    if (same_drive(s, apply_overrides(facts().base, {{"amplitude_mm", 0.6}, {"frequency_hz", f_hz}}, "test")))
      return FactObservation{15e-3, 0.0, 0};
  return std::nullopt;
}

}  // namespace

TEST_CASE("the paper's own answers score every fact", "[calibrate][facts]") {
  const FactsReport r = judge_facts(facts(), paper_answer);
  CHECK(r.experiment_states.total == 10);
  CHECK(r.experiment_states.right == 10);
  CHECK(r.paper_dem_states.total == 3);
  CHECK(r.paper_dem_states.right == 3);
  CHECK(r.rates.total == 2);
  CHECK(r.rates.right == 2);
  REQUIRE(r.incline_falls);
  CHECK(*r.incline_falls);
  CHECK(r.conveyed_at_0_6_mm.right == 2);
}

TEST_CASE("one wrong answer costs exactly its fact; R_c counts within 30 % only", "[calibrate][facts]") {
  const Scenario state2 = fact("state2-50hz").scenario, rate70 = fact("rate-gamma3.9-70hz").scenario;
  const double rate_to_v = 1.0 / conveying_rate_per_s(1.0, rate70);
  auto observer = [&](double rate_factor, double state2_v_m_s) {
    return [=](const Scenario& s) -> std::optional<FactObservation> {
      if (same_drive(s, state2) && std::abs(s.trough.incline_rad - state2.trough.incline_rad) < 1e-12)
        return FactObservation{state2_v_m_s, 0.0, 0};
      if (same_drive(s, rate70)) return FactObservation{rate_factor * 0.072 * rate_to_v, 0.0, 0};
      return paper_answer(s);
    };
  };
  const FactsReport creeping_up = judge_facts(facts(), observer(1.0, +0.5e-3));  // vibcon's 0.05 mm/s rule: State 3
  CHECK(creeping_up.experiment_states.right == 9);
  CHECK(judge_facts(facts(), observer(1.0, 0.0)).experiment_states.right == 9);  // stays: not State 2 either
  CHECK(judge_facts(facts(), observer(1.29, -1e-3)).rates.right == 2);
  CHECK(judge_facts(facts(), observer(1.31, -1e-3)).rates.right == 1);
  CHECK(judge_facts(facts(), observer(0.69, -1e-3)).rates.right == 1);
}

TEST_CASE("an inclination series that does not fall is judged so", "[calibrate][facts]") {
  const FactsReport r = judge_facts(facts(), [](const Scenario& s) -> std::optional<FactObservation> {
    return FactObservation{units::mm_to_m(units::rad_to_deg(s.trough.incline_rad)), 0.0, 0};  // rises with theta
  });
  REQUIRE(r.incline_v_c_m_s.size() == 3);
  REQUIRE(r.incline_falls);
  CHECK_FALSE(*r.incline_falls);
  // Flowing down faster on a steeper trough is not the paper's trend: R_c = 0 throughout.
  const FactsReport down = judge_facts(facts(), [](const Scenario& s) -> std::optional<FactObservation> {
    return FactObservation{-units::mm_to_m(units::rad_to_deg(s.trough.incline_rad)), 0.0, 0};
  });
  REQUIRE(down.incline_falls);
  CHECK_FALSE(*down.incline_falls);
  CHECK(down.conveyed_at_0_6_mm.right == 0);
  CHECK(down.conveyed_at_0_6_mm.total == 2);
  const FactsReport none = judge_facts(facts(), [](const Scenario&) { return std::optional<FactObservation>{}; });
  CHECK_FALSE(none.incline_falls);
  CHECK(none.experiment_states.judged == 0);
  CHECK(none.experiment_states.right == 0);
}

TEST_CASE("a DEM dataset is matched by operating point, whatever its bed", "[calibrate][facts]") {
  Dataset dem;
  dem.base = facts().base;
  DataPoint p;
  p.id = "deep-bed";
  p.scenario = apply_overrides(facts().base, {{"amplitude_mm", 0.2}, {"frequency_hz", 25.0}, {"particle_count", 6000.0}}, "test");
  p.velocity_m_s = 2e-3;
  p.velocity_spread_m_s = 1e-4;
  p.periods = 7;
  dem.points.push_back(p);
  p.id = "steeper";
  p.scenario = apply_overrides(facts().base, {{"amplitude_mm", 0.2}, {"frequency_hz", 50.0}, {"incline_deg", 6.0}}, "test");
  dem.points.push_back(p);
  const FactObserver observe = dataset_observer(dem);
  const auto at25 = observe(fact("state1-25hz").scenario);
  REQUIRE(at25);
  CHECK(at25->periods == 7);
  CHECK_FALSE(observe(fact("state2-50hz").scenario));   // 6 deg is not the fact's 5 deg
  CHECK_FALSE(observe(fact("smooth-trough-70hz").scenario));
  const FactsReport r = judge_facts(facts(), observe);
  CHECK(r.experiment_states.judged == 1);
  CHECK(r.experiment_states.right == 0);  // +2 mm/s where the heap stays
}

TEST_CASE("judged as the paper watched its runs, a creep too slow to reach the hole is not State 3", "[calibrate][facts]") {
  const Scenario below = fact("amplitude-threshold-below").scenario, state3 = fact("rate-gamma3.9-70hz").scenario;
  const StateRule watched{60.0};
  const ObservationWindow w = paper_observation(facts().base, 60.0);
  const double v_min = observable_velocity_m_s(w);  // 30.4 mm in 60 s: 0.51 mm/s
  CHECK_THAT(v_min, Catch::Matchers::WithinRel(0.507e-3, 1e-2));
  // Below A_c the heap creeps up at 0.3 mm/s; everywhere else the paper's own answers.
  auto creeping = [&](double creep_m_s) {
    return [=](const Scenario& s) -> std::optional<FactObservation> {
      if (same_drive(s, below)) return FactObservation{creep_m_s, 0.0, 0};
      return paper_answer(s);
    };
  };
  CHECK(judge_facts(facts(), creeping(0.3e-3)).experiment_states.right == 9);            // velocity rule: State 3
  CHECK(judge_facts(facts(), creeping(0.3e-3), watched).experiment_states.right == 10);  // never reaches the hole
  CHECK(judge_facts(facts(), creeping(1.2 * v_min), watched).experiment_states.right == 9);
  // A conveying fact must also be fast enough to be seen: the paper's State 3 at 0.2 mm, 70 Hz
  // at half the watched threshold is a miss, its R_c zero.
  auto slow_state3 = [&](const Scenario& s) -> std::optional<FactObservation> {
    if (same_drive(s, state3)) return FactObservation{0.5 * v_min, 0.0, 0};
    return paper_answer(s);
  };
  const FactsReport r = judge_facts(facts(), slow_state3, watched);
  CHECK(r.experiment_states.right == 9);  // the State 3 fact, whose R_c is then zero too
  CHECK(r.rates.right == 1);
  // The paper's DEM facts are its 4 s v_c signs: the watched rule does not apply to them.
  CHECK(judge_facts(facts(), paper_answer, watched).paper_dem_states.right == 3);
  CHECK(judge_facts(facts(), paper_answer, watched).experiment_states.right == 10);
}
