// Grid expansion and the parallel loop over sweep points.
#include "models/sweep.hpp"

#include <omp.h>

#include <atomic>
#include <exception>
#include <functional>
#include <mutex>

#include "core/design_variables.hpp"
#include "core/input_error.hpp"

namespace vibcon {

std::vector<SweepPoint> expand_grid(const Scenario& base, const std::vector<SweepAxis>& axes) {
  size_t total = 1;
  for (const auto& a : axes) {
    if (a.values.empty()) throw InputError("sweep axis " + a.variable + " has no values");
    if (!is_design_variable(a.variable))
      throw_bad_field("sweep axis", "\"" + a.variable + "\"", "is not a design variable");
    total *= a.values.size();
    if (total > 1000000) throw InputError("sweep grid has more than 1e6 points");
  }
  std::vector<SweepPoint> points;
  points.reserve(total);
  std::vector<size_t> index(axes.size(), 0);
  for (size_t n = 0; n < total; ++n) {
    SweepPoint p{{}, base};
    for (size_t i = 0; i < axes.size(); ++i) {
      const double v = axes[i].values[index[i]];
      p.values.push_back(v);
      set_design_variable(p.scenario, axes[i].variable, v);
    }
    points.push_back(std::move(p));
    for (size_t i = axes.size(); i-- > 0;) {
      if (++index[i] < axes[i].values.size()) break;
      index[i] = 0;
    }
  }
  return points;
}

std::vector<Prediction> run_sweep(const Model& model, const ParameterValues& params,
                                  const std::vector<SweepPoint>& points,
                                  const PredictOptions& options, int threads,
                                  const std::function<void(size_t)>& progress) {
  std::vector<Prediction> out(points.size());
  std::exception_ptr failure;
  std::mutex lock;
  std::atomic<size_t> done{0};
  const long n = static_cast<long>(points.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (long i = 0; i < n; ++i) {
    try {
      out[i] = model.predict(points[i].scenario, params, options);
    } catch (...) {
      std::lock_guard<std::mutex> g(lock);
      if (!failure) failure = std::current_exception();
    }
    const size_t d = ++done;
    if (progress) {
      std::lock_guard<std::mutex> g(lock);
      progress(d);
    }
  }
  if (failure) std::rethrow_exception(failure);
  return out;
}

}  // namespace vibcon
