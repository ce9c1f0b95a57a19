// The search engine of `vibcon optimize`, independent of conveyors: maximise f(x) over a box
// with inequality constraints g_i(x) <= 0, by NLopt's ISRES (global, evolutionary, handles the
// constraints and the flat zero-rate regions) from several seeded starts run in parallel, each
// polished by COBYLA (local, derivative-free, constrained). Tests drive it with analytic
// problems through exactly this code path.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace vibcon {

struct SearchProblem {
  std::vector<double> lower, upper;  // box, one entry per free variable
  std::vector<double> start;         // a feasible-ish starting point inside the box
  // Objective to maximise. Must be thread-safe: starts run in parallel.
  std::function<double(const std::vector<double>&)> objective;
  // Constraints g_i(x) <= 0, by name; each thread-safe.
  std::vector<std::pair<std::string, std::function<double(const std::vector<double>&)>>>
      constraints;
};

struct SearchSettings {
  int starts = 2;                  // independent seeded runs (in parallel)
  int global_evaluations = 1000;   // per start, ISRES
  int local_evaluations = 200;     // per start, COBYLA polish
  double relative_x_tolerance = 1e-4;
  std::uint64_t seed = 1;
  int threads = 2;
};

struct Evaluation {
  int start;
  int index;                 // evaluation number within its start
  std::string phase;         // "global" or "local"
  std::vector<double> x;
  double objective;
  double worst_constraint;   // max g_i (<= 0 feasible)
};

struct SearchResult {
  std::vector<double> x;
  double objective = 0.0;
  bool feasible = false;
  int best_start = -1;
  std::vector<Evaluation> history;  // every evaluation, start by start
  std::vector<std::string> active_constraints;  // g_i within 1e-3 of its scale at the optimum
};

SearchResult run_search(const SearchProblem& problem, const SearchSettings& settings);

}  // namespace vibcon
