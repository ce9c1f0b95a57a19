// The DEM correction on synthetic data with a known answer: it learns a map from the model's
// v_c to the DEM's that the model does not have, through the model's v_c where the design
// cannot tell; it answers only inside its training box, reads back what it wrote,
// cross-validates each dataset with a correction trained on the others alone, and verify
// judges it only on points it was not trained on, with its error counted in its own standard
// deviations.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <tuple>

#include "calibrate/dem_correction.hpp"
#include "calibrate/point_overrides.hpp"
#include "calibrate/verify.hpp"
#include "core/environment.hpp"
#include "core/input_error.hpp"
#include "core/units.hpp"
#include "calibrate_test_support.hpp"

using namespace vibcon;
using namespace vibcon::calibrate;

namespace {

// A stand-in for a model's v_c, smooth in the drive and the slope [m/s].
double fake_model_m_s(const Scenario& s) {
  const double a = units::m_to_mm(s.drive.amplitude_m()), f = s.drive.frequency_hz(), th = units::rad_to_deg(s.trough.incline_rad);
  return units::mm_to_m(12.0 * (a - 0.2) * std::sin(f / 20.0) - 0.8 * (th - 5.0));
}
// The "DEM": half the model plus 1 mm/s, which no model parameter gives.
double fake_dem_m_s(const Scenario& s) { return 0.5 * fake_model_m_s(s) + 1e-3; }

DataPoint point(const std::string& id, double a_mm, double f_hz, double theta_deg) {
  DataPoint p;
  p.id = id;
  p.overrides = {{"amplitude_mm", a_mm}, {"frequency_hz", f_hz}, {"incline_deg", theta_deg}};
  p.scenario = apply_overrides(paper_scenario(), p.overrides, id);
  p.velocity_m_s = fake_dem_m_s(p.scenario);
  p.velocity_spread_m_s = 0.05e-3;  // periods 0: the spread is the mean's uncertainty
  return p;
}

// n points on a seeded scatter over A 0.2-0.55 mm, f 35-65 Hz, theta 2-8 deg.
std::vector<DataPoint> scatter(const std::string& prefix, int n, unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<DataPoint> out;
  for (int i = 0; i < n; ++i)
    out.push_back(point(prefix + std::to_string(i), 0.2 + 0.35 * u(random), 35.0 + 30.0 * u(random), 2.0 + 6.0 * u(random)));
  return out;
}

DemCorrection train(const std::vector<DataPoint>& points, const std::vector<std::string>& datasets) {
  std::vector<double> model;
  for (const auto& p : points) model.push_back(fake_model_m_s(p.scenario));
  const Model& m = find_model("layered");
  return train_dem_correction(m.name(), "test", resolve_parameters(m, {}), points, datasets, model, GpFitSettings{});
}

std::vector<std::string> all_in(const std::string& name, size_t n) { return std::vector<std::string>(n, name); }

}  // namespace

TEST_CASE("dem correction: learns a map from the model's v_c to the DEM's that the model lacks",
          "[calibrate][correction]") {
  const auto points = scatter("p", 40, 3);
  const DemCorrection c = train(points, all_in("a", points.size()));
  for (const auto& [a, f, th] : {std::tuple{0.3, 45.0, 4.0}, std::tuple{0.45, 55.0, 6.0}, std::tuple{0.38, 40.0, 3.0}}) {
    const DataPoint q = point("new", a, f, th);
    const CorrectedVelocity v = corrected_velocity(c, q.scenario, fake_model_m_s(q.scenario));
    const double truth = fake_dem_m_s(q.scenario), plain = fake_model_m_s(q.scenario);
    INFO("A " << a << " f " << f << " theta " << th << ": truth " << truth << " corrected " << v.v_c_m_s << " +- "
              << v.standard_deviation_m_s << ", model " << plain);
    CHECK(std::abs(v.v_c_m_s - truth) < 0.3e-3);
    CHECK(std::abs(v.v_c_m_s - truth) < std::abs(plain - truth) / 3.0);
    CHECK(std::abs(v.v_c_m_s - truth) < 3.0 * v.standard_deviation_m_s + 0.05e-3);
    CHECK(v.state == classify_flow(v.v_c_m_s));
  }
}

TEST_CASE("dem correction: the model's v_c is an input, so it follows the model where the design cannot tell",
          "[calibrate][correction]") {
  // Each point's model v_c carries a seeded offset of up to 3 mm/s that no design quantity
  // explains, and the "DEM" follows it (half the model plus 1 mm/s): a correction that read the
  // design alone could not predict new points.
  std::mt19937_64 random(21);
  std::uniform_real_distribution<double> offset_mm_s(-3.0, 3.0);
  auto model_at = [&](const Scenario& s) { return fake_model_m_s(s) + units::mm_to_m(offset_mm_s(random)); };
  auto points = scatter("p", 40, 23);
  std::vector<double> model;
  for (auto& p : points) {
    model.push_back(model_at(p.scenario));
    p.velocity_m_s = 0.5 * model.back() + 1e-3;
  }
  const Model& m = find_model("layered");
  const DemCorrection c = train_dem_correction(m.name(), "test", resolve_parameters(m, {}), points,
                                               all_in("a", points.size()), model, GpFitSettings{});
  for (const auto& [a, f, th] : {std::tuple{0.3, 45.0, 4.0}, std::tuple{0.45, 55.0, 6.0}, std::tuple{0.38, 40.0, 3.0}}) {
    const DataPoint q = point("new", a, f, th);
    const double v_model = model_at(q.scenario), truth = 0.5 * v_model + 1e-3;
    const CorrectedVelocity v = corrected_velocity(c, q.scenario, v_model);
    INFO("A " << a << " f " << f << " theta " << th << ": truth " << truth << " corrected " << v.v_c_m_s);
    CHECK(std::abs(v.v_c_m_s - truth) < 0.3e-3);
  }
}

TEST_CASE("dem correction: answers only inside the box of its training points", "[calibrate][correction]") {
  const auto points = scatter("p", 12, 5);
  const DemCorrection c = train(points, all_in("a", points.size()));
  const DataPoint far = point("far", 0.9, 50.0, 5.0);
  CHECK_THROWS_WITH(corrected_velocity(c, far.scenario, 0.0), Catch::Contains("amplitude_mm"));
  // On the Moon at the same frequency: the similar Earth scenario has f x 2.46, outside the box.
  Scenario moon = points.front().scenario;
  moon.environment = environment_for_planet("moon");
  CHECK_THROWS_WITH(corrected_velocity(c, moon, 0.0), Catch::Contains("frequency_hz") && Catch::Contains("similar"));
  // A trough mode has no similar image: refused for the gravity.
  Scenario moded = points.front().scenario;
  moded.trough_modes = TroughModes{};
  moded.environment = environment_for_planet("moon");
  CHECK_THROWS_WITH(corrected_velocity(c, moded, 0.0), Catch::Contains("gravity_m_s2"));
  CHECK_NOTHROW(corrected_velocity(c, points.front().scenario, 0.0));
}

TEST_CASE("dem correction: under another gravity it answers the similar scenario's answer, scaled", "[calibrate][correction]") {
  const auto points = scatter("p", 20, 7);
  const DemCorrection c = train(points, all_in("a", points.size()));
  const DataPoint q = point("q", 0.33, 47.0, 5.5);
  const CorrectedVelocity earth = corrected_velocity(c, q.scenario, 2e-3);
  for (const char* planet : {"moon", "mars"}) {
    Scenario s = q.scenario;
    s.environment = environment_for_planet(planet);
    const double k = std::sqrt(s.gravity() / 9.8);
    s.drive = drive_at(s, s.drive.amplitude_m(), s.drive.frequency_hz() * k);  // same A, same Gamma
    const CorrectedVelocity there = corrected_velocity(c, s, 2e-3 * k);       // the model scales by k
    INFO(planet);
    CHECK(there.v_c_m_s == Approx(k * earth.v_c_m_s).epsilon(1e-9));
    CHECK(there.standard_deviation_m_s == Approx(k * earth.standard_deviation_m_s).epsilon(1e-9));
    CHECK(there.state == classify_flow(there.v_c_m_s));
  }
}

TEST_CASE("dem correction: trained at several gravities it learns each point as its similar image",
          "[calibrate][correction]") {
  // Earth points and lunar ones whose "DEM" and model obey the similarity law: each lunar run is
  // the image of an Earth scenario, with velocities sqrt(1.62 / 9.8) times the image's.
  const double k = std::sqrt(1.62 / 9.8);
  auto points = scatter("e", 20, 31);
  std::vector<std::string> datasets = all_in("earth", points.size());
  std::vector<double> model;
  for (const auto& p : points) model.push_back(fake_model_m_s(p.scenario));
  for (const DataPoint& image : scatter("m", 20, 37)) {
    DataPoint p = image;
    p.scenario.environment = environment_for_planet("moon");
    p.scenario.drive = drive_at(p.scenario, image.scenario.drive.amplitude_m(), image.scenario.drive.frequency_hz() * k);
    p.velocity_m_s = k * *image.velocity_m_s;
    p.velocity_spread_m_s = k * image.velocity_spread_m_s;
    points.push_back(p);
    datasets.push_back("moon");
    model.push_back(k * fake_model_m_s(image.scenario));
  }
  const Model& m = find_model("layered");
  const DemCorrection c = train_dem_correction(m.name(), "test", resolve_parameters(m, {}), points, datasets, model, GpFitSettings{});
  REQUIRE(c.range.image_gravity_m_s2);
  CHECK(*c.range.image_gravity_m_s2 == 9.8);
  // Each lunar point is stored as its image: the Earth frequency, velocities over k.
  const CorrectionPoint& lunar = c.training.back();
  CHECK(lunar.gravity_m_s2 == 1.62);
  CHECK(lunar.quantities[1] == Approx(points.back().overrides.at("frequency_hz").get<double>()).epsilon(1e-12));
  CHECK(lunar.dem_m_s == Approx(*points.back().velocity_m_s / k).epsilon(1e-12));
  CHECK(lunar.model_m_s == Approx(model.back() / k).epsilon(1e-12));
  // On Mars, inside the gravities measured, it answers k' times the Earth image's truth.
  const double k_mars = std::sqrt(3.71 / 9.8);
  for (const auto& [a, f, th] : {std::tuple{0.3, 45.0, 4.0}, std::tuple{0.45, 55.0, 6.0}}) {
    const DataPoint q = point("q", a, f, th);
    Scenario s = q.scenario;
    s.environment = environment_for_planet("mars");
    s.drive = drive_at(s, s.drive.amplitude_m(), f * k_mars);
    const CorrectedVelocity v = corrected_velocity(c, s, k_mars * fake_model_m_s(q.scenario));
    INFO("A " << a << " f " << f);
    CHECK(std::abs(v.v_c_m_s - k_mars * fake_dem_m_s(q.scenario)) < k_mars * 0.3e-3);
  }
  // Below the gravities it learnt from: refused, by name.
  Scenario low = points.front().scenario;
  low.environment.planet = "custom";
  low.environment.gravity_m_s2 = 1.0;
  low.drive = drive_at(low, low.drive.amplitude_m(), low.drive.frequency_hz() * std::sqrt(1.0 / 9.8));
  CHECK_THROWS_WITH(corrected_velocity(c, low, 0.0), Catch::Contains("gravity_m_s2 = 1 is below"));
  // Its file keeps the image gravity and each point's own.
  const auto path = std::filesystem::temp_directory_path() / "vibcon-dem-correction-gravities-test.json";
  std::ofstream(path) << dem_correction_to_json(c).dump(2);
  const DemCorrection back = read_dem_correction(path.string(), m);
  std::filesystem::remove(path);
  REQUIRE(back.range.image_gravity_m_s2);
  CHECK(*back.range.image_gravity_m_s2 == 9.8);
  CHECK(back.training.back().gravity_m_s2 == 1.62);
  CHECK(back.training.front().gravity_m_s2 == 9.8);
}

TEST_CASE("dem correction: read back from its file it gives the same answers", "[calibrate][correction]") {
  const auto points = scatter("p", 15, 9);
  const DemCorrection c = train(points, all_in("a", points.size()));
  const auto path = std::filesystem::temp_directory_path() / "vibcon-dem-correction-test.json";
  std::ofstream(path) << dem_correction_to_json(c).dump(2);
  const DemCorrection back = read_dem_correction(path.string(), find_model("layered"));
  const DataPoint q = point("q", 0.33, 47.0, 5.5);
  const CorrectedVelocity a = corrected_velocity(c, q.scenario, 2e-3), b = corrected_velocity(back, q.scenario, 2e-3);
  CHECK(b.v_c_m_s == Approx(a.v_c_m_s).epsilon(1e-12));
  CHECK(b.standard_deviation_m_s == Approx(a.standard_deviation_m_s).epsilon(1e-9));
  CHECK(back.model_parameters == c.model_parameters);
  CHECK_THROWS_WITH(read_dem_correction(path.string(), find_model("single-body")), Catch::Contains("not single-body"));
  auto broken = dem_correction_to_json(c);
  broken["hyperparameters"]["length_scales"].erase("tan_beta");
  std::ofstream(path) << broken.dump();
  CHECK_THROWS_WITH(read_dem_correction(path.string(), find_model("layered")), Catch::Contains("tan_beta: missing"));
  std::filesystem::remove(path);
}

TEST_CASE("dem correction: cross-validation predicts each dataset by a correction trained on the others alone",
          "[calibrate][correction]") {
  const auto a = scatter("a", 14, 11), b = scatter("b", 14, 12);
  std::vector<DataPoint> both = a;
  both.insert(both.end(), b.begin(), b.end());
  std::vector<std::string> names = all_in("A", a.size());
  for (size_t i = 0; i < b.size(); ++i) names.push_back("B");
  const DemCorrection c = train(both, names);
  const auto rows = cross_validate(c, GpFitSettings{});
  REQUIRE(rows.size() == both.size());
  const DemCorrection only_a = train(a, all_in("A", a.size()));
  int checked = 0;
  for (const auto& r : rows) {
    if (r.dataset != "B") continue;
    const DataPoint& p = b[static_cast<size_t>(std::stoi(r.id.substr(1)))];
    // Cross-validation also judges points outside the others' box; corrected_velocity refuses them.
    if (!outside_calibrated_range(only_a.range, p.scenario).empty()) continue;
    ++checked;
    INFO(r.id);
    CHECK(r.corrected_m_s == Approx(corrected_velocity(only_a, p.scenario, r.model_m_s).v_c_m_s).epsilon(1e-9));
    CHECK(r.model_m_s == fake_model_m_s(p.scenario));
  }
  CHECK(checked >= 5);
}

TEST_CASE("dem correction: verify judges it only on points it was not trained on", "[calibrate][correction]") {
  const auto points = scatter("p", 12, 13);
  const DemCorrection c = train(points, all_in("A", points.size()));
  // The first point again under the same dataset name is left out; under another it is judged.
  const std::vector<DataPoint> judged = {points[0], points[0], point("new", 0.3, 45.0, 4.0)};
  const VerifySummary s = verify_corrected(find_model("layered"), c, "test", judged, {"A", "B", "B"}, PredictOptions{});
  CHECK(s.rows.size() == 2);
  REQUIRE(s.left_out.size() == 1);
  CHECK(s.left_out[0] == "p0: trained the correction");
  CHECK(s.left_out_trained == 1);
  CHECK(s.model == "layered+dem-correction");
  int one = 0, two = 0;
  for (const auto& r : s.rows) {
    REQUIRE(r.model_sd_m_s > 0.0);
    CHECK(r.error_in_sd == Approx(std::abs(r.error_m_s) / std::hypot(r.model_sd_m_s, r.dem_standard_error_m_s)));
    one += r.error_in_sd <= 1.0;
    two += r.error_in_sd <= 2.0;
  }
  CHECK(s.within_1_sd_rate == one / 2.0);
  CHECK(s.within_2_sd_rate == two / 2.0);
  // A model without an uncertainty of its own has no such share.
  CHECK(std::isnan(verify_model(find_model("layered"), c.model_parameters, "plain", judged, PredictOptions{}).within_2_sd_rate));
}

TEST_CASE("dem correction: too few points, a smooth floor or a repeated point are refused", "[calibrate][correction]") {
  const auto points = scatter("p", 12, 17);
  std::vector<DataPoint> few(points.begin(), points.begin() + 9);
  CHECK_THROWS_WITH(train(few, all_in("A", few.size())), Catch::Contains("at least 10"));
  std::vector<DataPoint> smooth = points;
  smooth[3].scenario = apply_overrides(paper_scenario(), {{"smooth_floor", true}}, "p3");
  CHECK_THROWS_WITH(train(smooth, all_in("A", smooth.size())), Catch::Contains("smooth floor"));
  std::vector<DataPoint> twice = points;
  twice[5].id = "p4";
  CHECK_THROWS_WITH(train(twice, all_in("A", twice.size())), Catch::Contains("appears twice"));
  std::vector<std::string> names = all_in("A", twice.size());
  names[5] = "B";
  CHECK_NOTHROW(train(twice, names));  // the same id in two datasets is two points
}
