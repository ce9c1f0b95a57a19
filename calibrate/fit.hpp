// The least-squares fit of a model's free parameters to a dataset by NLopt: from several seeded
// starts, a global search (CRS2 with local mutation, or DIRECT-L, or ISRES) over the unit cube
// of the parameter space, then a local polish (BOBYQA or Sbplx) of its best point; the best of
// all starts wins. Predictions of one evaluation run over the points in parallel (deterministic
// whatever the thread count); starts run one after the other because NLopt's random stream is
// global.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "calibrate/dataset.hpp"
#include "calibrate/objective.hpp"
#include "calibrate/parameter_space.hpp"
#include "models/model.hpp"

namespace vibcon::calibrate {

struct FitSettings {
  int starts = 2;
  int global_evaluations = 300;  // per start
  int local_evaluations = 150;   // per start
  std::string global_algorithm = "crs2";  // crs2, direct, isres
  std::string local_algorithm = "bobyqa";  // bobyqa, sbplx
  double relative_x_tolerance = 1e-4;
  std::uint64_t seed = 1;
  int threads = 2;
  // Called after every evaluation with (evaluations so far, of at most this many, best cost).
  std::function<void(int, int, double)> on_evaluation;
};

void validate(const FitSettings& s);

struct FitProblem {
  const Model* model = nullptr;
  ParameterSpace space;
  std::vector<DataPoint> points;  // those that take part (role fit, weight > 0)
  ObjectiveSettings objective;
  PredictOptions predict;
};

struct StartOutcome {
  double global_cost, final_cost;
  int evaluations;
};

struct FitResult {
  std::vector<double> u;       // unit-cube coordinates of the optimum
  ParameterValues values;      // every parameter at the optimum
  double cost = 0.0;           // sum of squared residuals
  std::vector<double> residuals;
  std::vector<Prediction> predictions;  // one per point at the optimum
  std::vector<StartOutcome> starts;
  int best_start = -1;
  int evaluations = 0;
  int failed_evaluations = 0;  // model runs that threw; counted as a large cost
  double wall_time_s = 0.0;
};

// Predictions of the model at `values` for every point, in point order.
std::vector<Prediction> predict_points(const Model& model, const ParameterValues& values,
                                       const std::vector<DataPoint>& points,
                                       const PredictOptions& options, int threads);

FitResult fit(const FitProblem& problem, const FitSettings& settings);

}  // namespace vibcon::calibrate
