// ISRES + COBYLA multi-start search over NLopt's C++ interface.
#include "optimize/search.hpp"

#include <nlopt.hpp>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>

namespace vibcon {

namespace {

struct StartState {
  const SearchProblem* problem;
  int start;
  std::string phase;
  std::vector<Evaluation> history;
  std::vector<double> best_x;
  double best_objective = -std::numeric_limits<double>::infinity();
  double best_violation = std::numeric_limits<double>::infinity();
  std::exception_ptr failure;
};

double worst_constraint(const SearchProblem& p, const std::vector<double>& x) {
  double worst = -std::numeric_limits<double>::infinity();
  for (const auto& [name, g] : p.constraints) worst = std::max(worst, g(x));
  return p.constraints.empty() ? 0.0 : worst;
}

// Records every evaluation and keeps the best feasible point (or the least infeasible).
double objective_trampoline(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  auto* st = static_cast<StartState*>(data);
  if (!grad.empty()) throw std::invalid_argument("derivative-free search asked for a gradient");
  try {
    const double f = st->problem->objective(x);
    const double v = worst_constraint(*st->problem, x);
    st->history.push_back({st->start, static_cast<int>(st->history.size()), st->phase, x, f, v});
    const bool feasible = v <= 0.0;
    const bool best_feasible = st->best_violation <= 0.0;
    if ((feasible && (!best_feasible || f > st->best_objective)) ||
        (!feasible && !best_feasible && v < st->best_violation)) {
      st->best_x = x;
      st->best_objective = f;
      st->best_violation = v;
    }
    if (!std::isfinite(f)) throw std::runtime_error("objective is not finite");
    return f;
  } catch (...) {
    st->failure = std::current_exception();
    throw nlopt::forced_stop();
  }
}

struct ConstraintData {
  StartState* state;
  size_t index;
};

double constraint_trampoline(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  auto* c = static_cast<ConstraintData*>(data);
  if (!grad.empty()) throw std::invalid_argument("derivative-free search asked for a gradient");
  try {
    return c->state->problem->constraints[c->index].second(x);
  } catch (...) {
    c->state->failure = std::current_exception();
    throw nlopt::forced_stop();
  }
}

void run_one(nlopt::algorithm algorithm, StartState& st, std::vector<double>& x, int evaluations,
             double xtol) {
  const SearchProblem& p = *st.problem;
  nlopt::opt opt(algorithm, static_cast<unsigned>(p.lower.size()));
  opt.set_lower_bounds(p.lower);
  opt.set_upper_bounds(p.upper);
  opt.set_max_objective(objective_trampoline, &st);
  std::vector<ConstraintData> cdata;
  cdata.reserve(p.constraints.size());
  for (size_t i = 0; i < p.constraints.size(); ++i) cdata.push_back({&st, i});
  for (auto& c : cdata) opt.add_inequality_constraint(constraint_trampoline, &c, 0.0);
  opt.set_maxeval(evaluations);
  opt.set_xtol_rel(xtol);
  if (algorithm == nlopt::LN_COBYLA) {
    std::vector<double> step(p.lower.size());
    for (size_t i = 0; i < step.size(); ++i) step[i] = 0.05 * (p.upper[i] - p.lower[i]);
    opt.set_initial_step(step);
  }
  double f = 0.0;
  try {
    opt.optimize(x, f);
  } catch (const nlopt::forced_stop&) {
    if (st.failure) std::rethrow_exception(st.failure);
    throw;
  } catch (const nlopt::roundoff_limited&) {
    // The best point so far stands; COBYLA reports this near a kink of the constraints.
  }
  if (st.failure) std::rethrow_exception(st.failure);
}

}  // namespace

SearchResult run_search(const SearchProblem& p, const SearchSettings& s) {
  const size_t n = p.lower.size();
  if (n == 0 || p.upper.size() != n || p.start.size() != n)
    throw std::invalid_argument("search: bounds and start must have one entry per variable");
  std::vector<StartState> states(s.starts);
  std::exception_ptr failure;
  std::mutex lock;
#pragma omp parallel for schedule(dynamic, 1) num_threads(std::max(1, s.threads))
  for (int k = 0; k < s.starts; ++k) {
    StartState& st = states[k];
    st.problem = &p;
    st.start = k;
    try {
      // NLopt's random generator is global; ISRES draws from it, so a start's seed decides
      // its population. Starts run in parallel, each seeding before its own run.
      std::vector<double> x = p.start;
      {
        std::lock_guard<std::mutex> g(lock);
        nlopt::srand(s.seed + static_cast<unsigned long>(k) * 7919UL);
      }
      st.phase = "global";
      run_one(nlopt::GN_ISRES, st, x, s.global_evaluations, s.relative_x_tolerance);
      std::vector<double> polish = st.best_x.empty() ? p.start : st.best_x;
      st.phase = "local";
      run_one(nlopt::LN_COBYLA, st, polish, s.local_evaluations, s.relative_x_tolerance);
    } catch (...) {
      std::lock_guard<std::mutex> g(lock);
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);

  SearchResult r;
  for (const StartState& st : states) {
    const bool feasible = st.best_violation <= 0.0;
    const bool better = r.best_start < 0 || (feasible && !r.feasible) ||
                        (feasible == r.feasible && st.best_objective > r.objective);
    if (!st.best_x.empty() && better) {
      r.x = st.best_x;
      r.objective = st.best_objective;
      r.feasible = feasible;
      r.best_start = st.start;
    }
    r.history.insert(r.history.end(), st.history.begin(), st.history.end());
  }
  if (r.best_start < 0) throw std::runtime_error("search evaluated no point");
  for (const auto& [name, g] : p.constraints)
    if (g(r.x) > -1e-3) r.active_constraints.push_back(name);
  return r;
}

}  // namespace vibcon
