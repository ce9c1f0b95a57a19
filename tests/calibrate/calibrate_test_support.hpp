// Helpers shared by the calibration tests: synthetic data points made by a model.
#pragma once
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "calibrate/dataset.hpp"
#include "calibrate/fit.hpp"
#include "calibrate/point_overrides.hpp"
#include "core/scenario.hpp"
#include "models/registry.hpp"

namespace vibcon::test {

// An empty folder of its own under the temporary directory.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / ("vibcon-calibrate-test-" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// dir/campaign.toml holding `body`.
inline std::filesystem::path write_campaign(const std::filesystem::path& dir, const std::string& body) {
  const std::filesystem::path p = dir / "campaign.toml";
  std::ofstream(p) << body;
  return p;
}

inline calibrate::DataPoint dem_point(const std::string& id, double amplitude_mm, double frequency_hz) {
  calibrate::DataPoint p;
  p.id = id;
  p.overrides = {{"amplitude_mm", amplitude_mm}, {"frequency_hz", frequency_hz}};
  p.scenario = calibrate::apply_overrides(paper_scenario(), p.overrides, id);
  return p;
}

// Points whose v_c is the model's at `truth` plus seeded Gaussian noise of sigma, reported as
// that sigma (periods = 0: the spread is the uncertainty of the mean).
inline std::vector<calibrate::DataPoint> synthetic_points(const Model& model, const ParameterValues& truth,
                                                          const std::vector<std::pair<double, double>>& af,
                                                          double sigma_m_s, unsigned seed) {
  std::vector<calibrate::DataPoint> points;
  for (size_t i = 0; i < af.size(); ++i)
    points.push_back(dem_point("p" + std::to_string(i), af[i].first, af[i].second));
  const auto preds = calibrate::predict_points(model, truth, points, PredictOptions{}, 2);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_m_s);
  for (size_t i = 0; i < points.size(); ++i) {
    points[i].velocity_m_s = preds[i].conveying_velocity_m_s + noise(rng);
    points[i].velocity_spread_m_s = sigma_m_s;
    points[i].velocity_sigma_m_s = sigma_m_s;
  }
  return points;
}

}  // namespace vibcon::test
