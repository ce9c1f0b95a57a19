// Thin RAII wrapper over SUNDIALS CVODE for the piecewise-smooth phases of the hybrid models:
// it owns the context, vectors, solver and nonlinear solver, checks every return flag, and
// turns failures into exceptions that name the call. Each smooth phase is started with its own
// right-hand side and root functions; the integrator stops at the first root or at t_stop.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace vibcon {

class CvodeIntegrator {
 public:
  using Rhs = std::function<void(double t, const double* y, double* ydot)>;
  using Roots = std::function<void(double t, const double* y, double* g)>;

  // n: state size; tolerances: relative, and absolute per component.
  // max_step bounds the step so that a root function that rises and falls again within one
  // step (a short slip window while the state itself is constant) is not stepped over.
  CvodeIntegrator(int n, double relative_tolerance, std::vector<double> absolute_tolerance,
                  double max_step);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Begins a smooth phase at (t0, y0) with n_roots root functions; root_direction, when given,
  // holds per root +1 (report rising crossings only), -1 (falling only) or 0 (both).
  // max_step, when > 0, replaces the constructor's bound for this phase.
  void start(double t0, const double* y0, Rhs rhs, int n_roots, Roots roots,
             std::vector<int> root_direction = {}, double max_step = 0.0);

  struct Step {
    bool root = false;        // stopped at a root rather than at the target time
    double t = 0.0;
    std::vector<int> fired;   // per root function: 0 none, +1 rising, -1 falling
  };
  // Integrates toward t_target (never past t_stop); y receives the state reached.
  Step advance(double t_target, double t_stop, double* y);
  // One internal step (never past t_stop); y receives the state reached. Output taken between
  // steps with interpolate() leaves the steps, and so the answer, exactly as they are: asking
  // for a trajectory must not change what is computed.
  Step advance_one_step(double t_stop, double* y);
  // The state at t within the last step (CVODE's interpolating polynomial).
  void interpolate(double t, double* y) const;

  // Steps over all phases since construction.
  long steps_taken() const;

  // The work limit of one model run: advancing past this many steps in all throws
  // std::runtime_error naming the limit and the time reached, so that no input can keep a
  // model integrating for minutes. A few thousand steps a period is the usual cost.
  static constexpr long default_max_total_steps = 5'000'000;
  void set_max_total_steps(long steps);

 private:
  struct Impl;
  void budget_call();
  Step call(double t_out, double t_stop, double* y, bool one_step);
  void check_step(int flag);
  std::unique_ptr<Impl> impl_;
};

}  // namespace vibcon
