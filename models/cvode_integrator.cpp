// CVODE (Adams, fixed-point iteration: the phases are non-stiff) behind a checked interface.
#include "models/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.hpp>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <stdexcept>

namespace vibcon {

namespace {
void check(int flag, const char* call, const std::string& detail = "") {
  if (flag < 0)
    throw std::runtime_error(std::string("CVODE ") + call + " failed with flag " +
                             std::to_string(flag) + (detail.empty() ? "" : ": " + detail));
}
}  // namespace

struct CvodeIntegrator::Impl {
  sundials::Context context;
  int n;
  N_Vector y = nullptr;
  N_Vector atol = nullptr;
  SUNNonlinearSolver nls = nullptr;
  void* mem = nullptr;
  double rtol;
  double max_step;
  double current_max_step = -1.0;
  Rhs rhs;
  Roots roots;
  int n_roots = -1;
  bool initialised = false;
  long steps_before = 0;  // steps of the phases finished before the current one
  long max_total_steps = CvodeIntegrator::default_max_total_steps;
  long max_steps_per_call = 100000;
  std::string last_error;

  static int rhs_trampoline(double t, N_Vector y, N_Vector ydot, void* data) {
    auto* self = static_cast<Impl*>(data);
    self->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    return 0;
  }
  static int root_trampoline(double t, N_Vector y, double* g, void* data) {
    auto* self = static_cast<Impl*>(data);
    self->roots(t, N_VGetArrayPointer(y), g);
    return 0;
  }
  static void error_handler(int, const char*, const char* function, char* msg, void* data) {
    // Keep CVODE quiet on stderr; the message travels in the exception instead.
    static_cast<Impl*>(data)->last_error = std::string(function) + ": " + msg;
  }
};

CvodeIntegrator::CvodeIntegrator(int n, double relative_tolerance,
                                 std::vector<double> absolute_tolerance, double max_step)
    : impl_(std::make_unique<Impl>()) {
  if (static_cast<int>(absolute_tolerance.size()) != n)
    throw std::invalid_argument("CvodeIntegrator: one absolute tolerance per component");
  impl_->n = n;
  impl_->rtol = relative_tolerance;
  impl_->max_step = max_step;
  impl_->y = N_VNew_Serial(n, impl_->context);
  impl_->atol = N_VNew_Serial(n, impl_->context);
  if (!impl_->y || !impl_->atol) throw std::runtime_error("CVODE N_VNew_Serial failed");
  // Fused vector operations (one call for CVODE's Nordsieck sums instead of one per term): with
  // 4-16 components the per-call overhead is most of CVODE's time. The solver clones y, so
  // every work vector inherits them.
  check(N_VEnableFusedOps_Serial(impl_->y, SUNTRUE), "N_VEnableFusedOps_Serial");
  for (int i = 0; i < n; ++i) {
    NV_Ith_S(impl_->y, i) = 0.0;
    NV_Ith_S(impl_->atol, i) = absolute_tolerance[i];
  }
  impl_->mem = CVodeCreate(CV_ADAMS, impl_->context);
  if (!impl_->mem) throw std::runtime_error("CVODE CVodeCreate failed");
  check(CVodeSetErrHandlerFn(impl_->mem, &Impl::error_handler, impl_.get()), "CVodeSetErrHandlerFn");
}

CvodeIntegrator::~CvodeIntegrator() {
  if (impl_->mem) CVodeFree(&impl_->mem);
  if (impl_->nls) SUNNonlinSolFree(impl_->nls);
  if (impl_->y) N_VDestroy(impl_->y);
  if (impl_->atol) N_VDestroy(impl_->atol);
}

void CvodeIntegrator::start(double t0, const double* y0, Rhs rhs, int n_roots, Roots roots,
                            std::vector<int> root_direction, double max_step) {
  Impl& s = *impl_;
  s.rhs = std::move(rhs);
  s.roots = std::move(roots);
  for (int i = 0; i < s.n; ++i) NV_Ith_S(s.y, i) = y0[i];
  if (!s.initialised) {
    check(CVodeInit(s.mem, &Impl::rhs_trampoline, t0, s.y), "CVodeInit", s.last_error);
    check(CVodeSVtolerances(s.mem, s.rtol, s.atol), "CVodeSVtolerances", s.last_error);
    s.nls = SUNNonlinSol_FixedPoint(s.y, 0, s.context);
    if (!s.nls) throw std::runtime_error("CVODE SUNNonlinSol_FixedPoint failed");
    check(CVodeSetNonlinearSolver(s.mem, s.nls), "CVodeSetNonlinearSolver", s.last_error);
    check(CVodeSetUserData(s.mem, impl_.get()), "CVodeSetUserData");
    check(CVodeSetMaxNumSteps(s.mem, 100000), "CVodeSetMaxNumSteps");
    s.initialised = true;
  } else {
    long n = 0;
    CVodeGetNumSteps(s.mem, &n);
    s.steps_before += n;
    check(CVodeReInit(s.mem, t0, s.y), "CVodeReInit", s.last_error);
  }
  if (n_roots != s.n_roots) {
    check(CVodeRootInit(s.mem, n_roots, n_roots > 0 ? &Impl::root_trampoline : nullptr),
          "CVodeRootInit", s.last_error);
    s.n_roots = n_roots;
    if (n_roots > 0) check(CVodeSetNoInactiveRootWarn(s.mem), "CVodeSetNoInactiveRootWarn");
  }
  const double step_bound = max_step > 0.0 ? max_step : s.max_step;
  if (step_bound != s.current_max_step) {
    check(CVodeSetMaxStep(s.mem, step_bound), "CVodeSetMaxStep");
    s.current_max_step = step_bound;
  }
  if (n_roots > 0) {
    if (root_direction.empty()) root_direction.assign(n_roots, 0);
    if (static_cast<int>(root_direction.size()) != n_roots)
      throw std::invalid_argument("CvodeIntegrator: one root direction per root function");
    check(CVodeSetRootDirection(s.mem, root_direction.data()), "CVodeSetRootDirection");
  }
}

namespace {
[[noreturn]] void throw_work_limit(long limit, double t) {
  throw std::runtime_error("model work limit: more than " + std::to_string(limit) +
                             " integrator steps by t = " + std::to_string(t) +
                             " s; the model cannot answer this input in reasonable time");
}
}  // namespace

// Each call may take at most what is left of the run's work limit; CVODE's "too much work"
// at the limit becomes the work-limit message.
void CvodeIntegrator::check_step(int flag) {
  Impl& s = *impl_;
  if (flag == CV_TOO_MUCH_WORK && steps_taken() >= s.max_total_steps) {
    double t = 0.0;
    CVodeGetCurrentTime(s.mem, &t);
    throw_work_limit(s.max_total_steps, t);
  }
  check(flag, "CVode", s.last_error);
}

void CvodeIntegrator::budget_call() {
  Impl& s = *impl_;
  const long left = s.max_total_steps - steps_taken();
  if (left <= 0) {
    double t = 0.0;
    CVodeGetCurrentTime(s.mem, &t);
    throw_work_limit(s.max_total_steps, t);
  }
  const long per_call = std::min(left, 100000L);
  if (per_call != s.max_steps_per_call) {
    check(CVodeSetMaxNumSteps(s.mem, per_call), "CVodeSetMaxNumSteps");
    s.max_steps_per_call = per_call;
  }
}

CvodeIntegrator::Step CvodeIntegrator::call(double t_out, double t_stop, double* y, bool one_step) {
  Impl& s = *impl_;
  budget_call();
  check(CVodeSetStopTime(s.mem, t_stop), "CVodeSetStopTime", s.last_error);
  Step step;
  const int flag = CVode(s.mem, t_out, s.y, &step.t, one_step ? CV_ONE_STEP : CV_NORMAL);
  check_step(flag);
  for (int i = 0; i < s.n; ++i) y[i] = NV_Ith_S(s.y, i);
  if (flag == CV_ROOT_RETURN) {
    step.root = true;
    step.fired.assign(s.n_roots, 0);
    check(CVodeGetRootInfo(s.mem, step.fired.data()), "CVodeGetRootInfo");
  }
  return step;
}

CvodeIntegrator::Step CvodeIntegrator::advance(double t_target, double t_stop, double* y) {
  return call(t_target, t_stop, y, false);
}

CvodeIntegrator::Step CvodeIntegrator::advance_one_step(double t_stop, double* y) {
  return call(t_stop, t_stop, y, true);
}

void CvodeIntegrator::interpolate(double t, double* y) const {
  Impl& s = *impl_;
  N_Vector out = N_VClone(s.y);
  if (!out) throw std::runtime_error("CVODE N_VClone failed");
  const int flag = CVodeGetDky(s.mem, t, 0, out);
  for (int i = 0; i < s.n; ++i) y[i] = NV_Ith_S(out, i);
  N_VDestroy(out);
  check(flag, "CVodeGetDky", s.last_error);
}

void CvodeIntegrator::set_max_total_steps(long steps) { impl_->max_total_steps = steps; }

long CvodeIntegrator::steps_taken() const {
  long n = 0;
  CVodeGetNumSteps(impl_->mem, &n);
  return impl_->steps_before + n;
}

}  // namespace vibcon
