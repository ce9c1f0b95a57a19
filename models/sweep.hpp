// Sweeps: a scenario times a grid of design variables, each point predicted by one model, in
// parallel. Every point's scenario is built and validated before any is run, so a bad grid
// fails before doing work.
#pragma once
#include <string>
#include <functional>
#include <vector>

#include "models/model.hpp"

namespace vibcon {

struct SweepAxis {
  std::string variable;  // a design variable name (core/design_variables.hpp)
  std::vector<double> values;
};

struct SweepPoint {
  std::vector<double> values;  // one per axis
  Scenario scenario;
};

// Cartesian product, the last axis varying fastest.
std::vector<SweepPoint> expand_grid(const Scenario& base, const std::vector<SweepAxis>& axes);

// Predictions in grid order; deterministic whatever the thread count. `progress`, when set,
// is called after each point with the number done (from one thread at a time).
std::vector<Prediction> run_sweep(const Model& model, const ParameterValues& params,
                                  const std::vector<SweepPoint>& points,
                                  const PredictOptions& options, int threads,
                                  const std::function<void(size_t)>& progress = {});

}  // namespace vibcon
