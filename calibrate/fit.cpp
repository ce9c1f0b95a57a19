// NLopt global-then-local least squares over the unit cube of the free parameters.
#include "calibrate/fit.hpp"

#include <nlopt.hpp>

#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <random>

#include "core/input_error.hpp"
#include "models/sweep.hpp"

namespace vibcon::calibrate {

void validate(const FitSettings& s) {
  if (s.starts < 1 || s.starts > 100) throw_bad_field("starts", s.starts, "must be in [1, 100]");
  if (s.global_evaluations < 0) throw_bad_field("global_evaluations", s.global_evaluations, "must be >= 0");
  if (s.local_evaluations < 0) throw_bad_field("local_evaluations", s.local_evaluations, "must be >= 0");
  if (s.global_evaluations + s.local_evaluations < 1)
    throw InputError("global_evaluations and local_evaluations are both 0: nothing would be fitted");
  if (s.global_algorithm != "crs2" && s.global_algorithm != "direct" && s.global_algorithm != "isres")
    throw InputError("global_algorithm = " + s.global_algorithm + ": must be crs2, direct or isres");
  if (s.local_algorithm != "bobyqa" && s.local_algorithm != "sbplx")
    throw InputError("local_algorithm = " + s.local_algorithm + ": must be bobyqa or sbplx");
  require_in_open("relative_x_tolerance", s.relative_x_tolerance, 0.0, 1.0);
  if (s.threads < 1 || s.threads > 256) throw_bad_field("threads", s.threads, "must be in [1, 256]");
}

std::vector<Prediction> predict_points(const Model& model, const ParameterValues& values,
                                       const std::vector<DataPoint>& points,
                                       const PredictOptions& options, int threads) {
  std::vector<SweepPoint> sweep;
  sweep.reserve(points.size());
  for (const DataPoint& p : points) sweep.push_back({{}, p.scenario});
  return run_sweep(model, values, sweep, options, threads);
}

namespace {

// A model run that fails at some parameter values must not end the fit: it costs as much as
// every point being this many sigma off.
constexpr double failed_residual = 1e3;

struct Evaluator {
  const FitProblem* problem;
  const FitSettings* settings;
  int done_before;  // evaluations of the earlier starts, for progress
  int evaluations = 0;
  int failed = 0;
  std::exception_ptr failure;  // input errors end the fit at the boundary below
  std::vector<double> best_u;
  double best_cost = std::numeric_limits<double>::infinity();

  double cost(const std::vector<double>& u) {
    ++evaluations;
    double c = 0.0;
    try {
      const auto preds = predict_points(*problem->model, problem->space.values(u), problem->points,
                                        problem->predict, settings->threads);
      for (double r : residuals(problem->points, preds, problem->objective)) c += r * r;
      if (!std::isfinite(c)) throw std::runtime_error("non-finite residual");
    } catch (const InputError&) {
      throw;
    } catch (const std::exception&) {
      ++failed;
      c = failed_residual * failed_residual * static_cast<double>(residual_layout(problem->points).size());
    }
    if (c < best_cost) {
      best_cost = c;
      best_u = u;
    }
    if (settings->on_evaluation)
      settings->on_evaluation(done_before + evaluations,
                              settings->starts * (1 + settings->global_evaluations + settings->local_evaluations),
                              best_cost);
    return c;
  }
};

double trampoline(const std::vector<double>& u, std::vector<double>& grad, void* data) {
  auto* e = static_cast<Evaluator*>(data);
  if (!grad.empty()) throw std::invalid_argument("derivative-free fit asked for a gradient");
  try {
    return e->cost(u);
  } catch (...) {
    e->failure = std::current_exception();
    throw nlopt::forced_stop();
  }
}

nlopt::algorithm global_algorithm(const std::string& name) {
  if (name == "direct") return nlopt::GN_DIRECT_L;
  if (name == "isres") return nlopt::GN_ISRES;
  return nlopt::GN_CRS2_LM;
}

void run_stage(nlopt::algorithm algorithm, Evaluator& e, std::vector<double> u, int evaluations,
               double xtol) {
  if (evaluations <= 0) return;
  const size_t n = u.size();
  nlopt::opt opt(algorithm, static_cast<unsigned>(n));
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_min_objective(trampoline, &e);
  opt.set_maxeval(evaluations);
  opt.set_xtol_rel(xtol);
  if (algorithm == nlopt::LN_BOBYQA || algorithm == nlopt::LN_SBPLX)
    opt.set_initial_step(std::vector<double>(n, 0.1));
  double f = 0.0;
  try {
    opt.optimize(u, f);
  } catch (const nlopt::forced_stop&) {
    if (e.failure) std::rethrow_exception(e.failure);
  } catch (const nlopt::roundoff_limited&) {
    // The best point so far is kept by the evaluator.
  }
  if (e.failure) std::rethrow_exception(e.failure);
}

}  // namespace

FitResult fit(const FitProblem& problem, const FitSettings& settings) {
  validate(settings);
  validate(problem.objective);
  if (problem.points.empty()) throw InputError("no data point takes part in the fit");
  const auto t0 = std::chrono::steady_clock::now();
  const size_t n = problem.space.free.size();
  std::vector<double> start0(n);
  for (size_t k = 0; k < n; ++k) start0[k] = problem.space.to_unit(k, problem.space.free[k].start);
  std::mt19937_64 rng(settings.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);

  FitResult result;
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < settings.starts; ++k) {
    // Start 0 from the model's defaults, the others from seeded random points of the box.
    std::vector<double> x0 = start0;
    if (k > 0)
      for (double& x : x0) x = uniform(rng);
    nlopt::srand(settings.seed + static_cast<std::uint64_t>(k));
    Evaluator e{&problem, &settings, result.evaluations, 0, 0, nullptr, {}, std::numeric_limits<double>::infinity()};
    e.cost(x0);
    run_stage(global_algorithm(settings.global_algorithm), e, x0, settings.global_evaluations,
              settings.relative_x_tolerance);
    const double global_cost = e.best_cost;
    run_stage(settings.local_algorithm == "sbplx" ? nlopt::LN_SBPLX : nlopt::LN_BOBYQA, e, e.best_u,
              settings.local_evaluations, settings.relative_x_tolerance);
    result.starts.push_back({global_cost, e.best_cost, e.evaluations});
    result.evaluations += e.evaluations;
    result.failed_evaluations += e.failed;
    if (e.best_cost < best) {
      best = e.best_cost;
      result.u = e.best_u;
      result.best_start = k;
    }
  }
  result.values = problem.space.values(result.u);
  result.predictions = predict_points(*problem.model, result.values, problem.points, problem.predict,
                                      settings.threads);
  result.residuals = residuals(problem.points, result.predictions, problem.objective);
  result.cost = 0.0;
  for (double r : result.residuals) result.cost += r * r;
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace vibcon::calibrate
