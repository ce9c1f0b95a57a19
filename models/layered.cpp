// Hybrid simulation of the layered bed with CVODE.
//
// Per unit floor area, layers k = 0 (bottom) .. N-1 of mass m = rho_b h / N, positions x_k and
// velocities u_k relative to the trough, with a(t) = -g sin theta - X''(t) and the normal
// acceleration g_n(t) = g cos theta + Z''(t):
//   m u_k' = m a + T_{k+1} - T_k   (T_0 = floor friction R, T_N = 0)
//   T_k = K e_k + C (u_k - u_{k-1})                 chain force of interface k (between k-1, k)
//   chains intact: e_k' = u_k - u_{k-1}, while |K e_k| <= r_s mu_b N_k, N_k = (N - k) m g_n
//     (r_s >= 1: a packing at rest holds more than it slides with)
//   chains slipping (sign s): K e_k = s mu_b N_k, until the slider stops
//   floor: u_0 = 0 while -mu_back W <= m a + T_1 <= mu_fwd W, W = N m g_n; else
//          R = -s mu_s W (s the sliding direction)
// K = G / (h / N) (a shear modulus over the layer thickness), C = 2 zeta sqrt(K m).
// When g_n < 0 the bed is thrown: every normal load, so every friction limit, is zero; the
// bed's own normal motion is not followed (it lands, plastically, when g_n turns positive).
//
// With fin_body = 1 the bottom layer is instead the single body's FinBody on the bare fin path
// (flight, slide, stick, corner, impacts): the chain force T_1 pushes it along x and the layers
// above ride on it normally (normal mass ratio N), so with one layer it is the single-body
// model. The chains' Coulomb limits keep the loads N_k above; impacts act on the bottom layer
// alone (elastic and viscous chains carry no impulse).
//
// Cohesive grains (models/cohesion_load) add a stress sigma_c to every normal load, N_k + sigma_c,
// so the bed leaves the floor only when the tension beats sigma_c, and the steady corrections
// see the lift Gamma / (1 + sigma_c / W). They also cement the valleys' grains to the bed above,
// which then slides over the fin tips with the wall friction mu_w both ways: each of the
// ratchet's coefficients goes from its own value to mu_w as Bo / (Bo + Bo_r). A contact at rest
// holds with sigma_c; one that slips has broken its bonds and slides on its weight alone, so
// cohesion raises the yield without braking the bed once it flows.
#include "models/layered.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/cohesion.hpp"
#include "core/input_error.hpp"
#include "core/units.hpp"
#include "models/cohesion_load.hpp"
#include "models/cvode_integrator.hpp"
#include "models/film_flow.hpp"
#include "models/fin_body.hpp"
#include "models/fin_grip.hpp"
#include "models/gentle_throw.hpp"
#include "models/physical_bounds.hpp"
#include "models/single_body.hpp"
#include "models/steady_state.hpp"

namespace vibcon {

namespace {

// 200 Pa in rho_p g d for the paper's sand (2648 kg/m3, 0.1 mm) under 9.8 m/s2.
constexpr double paper_chain_shear_modulus = 200.0 / (2648.0 * 9.8 * 0.1e-3);

}  // namespace

// The two scaled parameters had units of their own before; an old value is converted, never
// misread.
std::string LayeredModel::retired_parameter(const std::string& name) const {
  if (name == "shear_modulus_pa")
    return "was replaced by chain_shear_modulus = G / (rho_p g d), the modulus in the bed's own "
           "scale (200 Pa for the paper's sand on Earth is " +
           format_number(paper_chain_shear_modulus) + ")";
  if (name == "floor_drag_hz")
    return "was replaced by floor_drag = c / sqrt(g / d), the drag in the bed's own scale (divide "
           "the old value in 1/s by sqrt(g / d) of the gravity it was fitted under)";
  return {};
}

std::string LayeredModel::description() const {
  return "the bed as N stacked layers: bottom layer ratcheted by the fins, upper layers on "
         "Coulomb-limited elastic/viscous force chains; stick/slip events by CVODE roots";
}

std::vector<FreeParameter> LayeredModel::parameters() const {
  // bulk_friction 0.65: tan(33 deg), the friction angle of a sand with mu_s = 0.6 and rolling
  // resistance 0.075 (particle friction alone gives ~0.5, rolling resistance adds interlocking).
  // chain_shear_modulus: 200 Pa for the paper's sand on Earth. The chains of a loose bed under
  // ~10 Pa of overburden are soft; with it a 0.23 mm layer has a shear frequency of ~250 Hz, a
  // few times the drive, so the upper layers follow with a visible lag, as in Fig. 18.
  // The two parameters that carry a unit are given in the problem's own scales (the chain
  // modulus in rho_p g d, the floor drag in sqrt(g / d)), so a calibration fitted under one
  // gravity holds under another as the similarity law dictates (docs/models.md). tip_shear_friction 2.0: shearing the
  // bottom layer backward over grains locked in the valleys needs dilation, so it exceeds the
  // forward resistance tan(beta + phi_w) = 1.58 of the paper's fins; below that the fins give
  // no ratchet.
  return {
      {"layers", "1", "number of layers (whole number)", 1.0, 20.0, 3.0, ParameterKind::WholeNumber},
      {"bulk_friction", "1", "Coulomb friction between layers (effective bulk friction)", 0.01, 50.0, 0.65},
      {"bulk_static_ratio", "1",
       "static over sliding friction between layers: intact chains break at ratio * bulk_friction",
       1.0, 100.0, 1.0},
      {"chain_shear_modulus", "rho_p g d",
       "elastic shear stiffness of the force chains, G / (rho_p g d) (K = G / layer thickness)",
       0.1, 1e9, paper_chain_shear_modulus},
      {"chain_damping_ratio", "1", "viscous shear of the chains as a damping ratio of one layer",
       1e-3, 5.0, 0.3},
      {"tip_shear_friction", "1", "resistance to shearing the bottom layer back over the fin tips",
       0.01, 100.0, 2.0},
      {"wall_friction_factor", "1", "floor friction = factor * material.friction_pw", 0.05, 3.0, 1.0},
      {"fin_body", "1",
       "bottom layer: off, the ratchet of a bed over sand-filled valleys; on, the single body on "
       "the bare fin path (a switch)",
       0.0, 1.0, 0.0, ParameterKind::Switch},
      // The floor drag and the fluidised film (models/film_flow) are off by default, so the
      // chains alone are the layered model; a calibration against DEM turns them on.
      {"floor_drag", "sqrt(g/d)",
       "rate-dependent drag of the sliding bottom layer per unit mass, in sqrt(g / d) (0: Coulomb only)",
       0.0, 1000.0, 0.0},
      {"film_fluidity", "1", "fluidised film: viscosity nu = d v_agit / fluidity (0: no film)",
       0.0, 1000.0, 0.0},
      {"film_onset_lift", "1",
       "fin lift Gamma (tan beta + 1 / tan alpha) / 2 at which the fluidised film starts", 0.0,
       50.0, 1.0},
      {"film_span_lift", "1", "fin lift above the onset at which the whole bed is fluidised",
       0.01, 50.0, 1.0},
      // The fins' grip by their height in grains (models/fin_grip), neutral by default.
      {"fin_grip_exponent", "1",
       "the chains' conveying scales as (h_F / 4 d)^exponent: taller fins, in grains, carry the bed better",
       0.0, 5.0, 0.0},
      // The gentle faces' throw (models/gentle_throw), off by default like the film.
      {"gentle_throw", "1", "gentle faces throw the bed above a lift Gamma tan(beta) (a switch)",
       0.0, 1.0, 0.0, ParameterKind::Switch},
      {"throw_onset_lift", "1", "gentle-face lift Gamma tan(beta) at which the throw starts", 0.0,
       50.0, 1.0},
      {"throw_span_lift", "1", "gentle-face lift above the onset at which the whole bed is thrown",
       0.01, 50.0, 1.0},
      {"throw_drift", "1",
       "backward drift of the thrown bed per unit of A omega and of the lift Gamma tan(beta) above "
       "the onset",
       0.0, 10.0, 0.0},
      {"throw_gravity_share", "1",
       "share of the ballistic downhill fall of the thrown bed during its flights (models/inelastic_flight)",
       0.0, 10.0, 1.0},
      // Cohesion (models/cohesion_load): nothing changes for dry grains (Bond number 0).
      // cohesion_strength 0.6 is Rumpf's tensile strength of a random packing; cohesion_ratchet_bond
      // 1: the valleys' grains cement to the bed once cohesion matches their weight.
      {"cohesion_strength", "Bo rho_p g d",
       "cohesive stress added to every normal load, sigma_c / (Bo rho_p g d), Bo the Bond number", 0.0,
       100.0, 0.6},
      {"cohesion_ratchet_bond", "1",
       "Bond number at which cohesion takes the fins' ratchet halfway to the floor's wall friction",
       1e-3, 1e6, 1.0},
  };
}

RatchetLaw ratchet_law(const FinProfile& fins, double mu_w, double tip_shear) {
  if (fins.is_smooth()) return {mu_w, mu_w};
  const double phi = std::atan(mu_w);
  const double beta = std::atan(fins.tan_beta()), alpha = std::atan(fins.tan_alpha());
  const double forward = beta + phi < 0.5 * units::pi ? std::tan(beta + phi) : tip_shear;
  const double steep = alpha + phi < 0.5 * units::pi ? std::tan(alpha + phi) : tip_shear;
  return {std::min(forward, tip_shear), std::min(steep, tip_shear)};
}

namespace {

enum class Slip { Stick = 0, Forward = 1, Backward = -1 };
double sign_of(Slip s) { return static_cast<double>(static_cast<int>(s)); }

struct Setup {
  int n;
  double m, K, C, mu_b;
  double mu_bs;  // static friction between layers, r_s mu_b: the intact chains' limit
  double floor_drag = 0.0;  // rate-dependent resistance of the sliding bottom layer [1/s]
  double cohesion = 0.0;    // sigma_c, added to every normal load [Pa]
  double depth = 0.0;       // bed depth [m], for the film
  double grip = 1.0;        // the fins' grip on the chains' means (models/fin_grip)
  FilmFlowLaw film;         // the fluidised film over the chains (off at fluidity 0)
  GentleThrowLaw gentle;    // the gentle faces' throw over film and chains (off by default)
  RatchetLaw floor;
  bool fin_body = false;  // bottom layer: the fin body on the fin path instead of the ratchet
  BodyContact body{0.0, 0.0};
};

class LayeredSimulation {
 public:
  LayeredSimulation(const Scenario& s, const Setup& setup, const PredictOptions& o)
      : s_(s),
        d_(s.drive),
        k_(setup),
        o_(o),
        n_(setup.n),
        fins_(setup.fin_body),
        y_(size(), 0.0),
        modes_(setup.n, Slip::Stick),
        cvode_(size(), o.relative_tolerance, tolerances(), default_max_step()) {
    // The layers above ride on the fin body normally: its normal inertia and weight are the bed's.
    if (fins_) body_.emplace(s, setup.body, o, static_cast<double>(setup.n));
  }

  Prediction run();

 private:
  // State: the ratchet floor holds x_0, u_0 in the slots of layer 0; the fin body holds its own
  // four (models/fin_body) ahead of the upper layers' x_k, u_k, e_k (k >= 1).
  int size() const { return fins_ ? 3 * n_ + 1 : 3 * n_ - 1; }
  double default_max_step() const {
    // The chains' roots need T/64; a fin body alone keeps the single body's bound.
    return d_.period_s() / (fins_ && n_ == 1 ? 16.0 : 64.0);
  }
  std::vector<double> tolerances() const {
    const double xa = o_.absolute_tolerance_scale * d_.amplitude_m();
    const double va = xa * d_.omega();
    std::vector<double> tol(size(), xa);
    for (int k = fins_ ? 1 : 0; k < n_; ++k) tol[iu(k)] = va;
    if (fins_) tol[2] = tol[3] = va;
    return tol;
  }
  // Index helpers into y: x_k, u_k (k >= 1, or k = 0 on the ratchet), e_k (k >= 1).
  int ix(int k) const { return fins_ ? k + 3 : k; }
  int iu(int k) const { return fins_ ? n_ + 2 + k : n_ + k; }
  int ie(int k) const { return fins_ ? 2 * n_ + 1 + k : 2 * n_ + k - 1; }
  // Velocity of layer k relative to the trough, and the bottom layer's position.
  double u_of(int k, const double* y) const {
    return k == 0 && fins_ ? body_->x_velocity(y) : y[iu(k)];
  }
  double floor_x() const { return fins_ ? body_->position().x() : y_[ix(0)]; }
  bool floor_at_rest() const { return fins_ ? body_->at_rest() : modes_[0] == Slip::Stick; }
  int floor_root_count() const { return fins_ ? body_->root_count() : 2; }
  int chain_root(int k) const { return 1 + floor_root_count() + 2 * (k - 1); }
  // The chains' push on the fin body per unit of its mass, at its x velocity vx.
  double body_push(const double* y, double vx) const {
    return n_ > 1 ? (k_.K * y[ie(1)] + k_.C * (y[iu(1)] - vx)) / k_.m : 0.0;
  }

  double along(double t) const { return s_.gravity_along() - d_.x_acceleration(t); }
  double normal_acc(double t) const { return -s_.gravity_normal() + d_.z_acceleration(t); }
  double normal_jerk(double t) const {
    const double w = d_.omega();
    return -w * w * d_.z_velocity(t);
  }
  // Normal load carried by interface k (k = 0: the floor) and its rate of change. A contact at
  // rest holds with cohesion's stress added (the bed is thrown only when its tension beats it);
  // once it slips, the bonds are broken and it slides on its weight alone.
  double load(int k, double t) const { return std::max((n_ - k) * k_.m * normal_acc(t) + k_.cohesion, 0.0); }
  double sliding_load(int k, double t) const { return (n_ - k) * k_.m * std::max(normal_acc(t), 0.0); }
  double sliding_load_rate(int k, double t) const {
    return normal_acc(t) > 0.0 ? (n_ - k) * k_.m * normal_jerk(t) : 0.0;
  }
  double chain_force(int k, const double* y) const {
    return k_.K * y[ie(k)] + k_.C * (y[iu(k)] - u_of(k - 1, y));
  }
  // Force on the bottom layer from everything but the floor.
  double floor_demand(double t, const double* y) const {
    return k_.m * along(t) + (n_ > 1 ? chain_force(1, y) : 0.0);
  }

  void rhs(double t, const double* y, double* yd) const;
  void roots(double t, const double* y, double* g) const;
  void decide_floor(double t);
  void decide_chain(int k, double t);
  void start_phase(double t);
  void handle(const CvodeIntegrator::Step& step);

  // State at a period end: velocities, strains (and the fin body's place within its fin
  // period), modes; two equal ends make a periodic orbit.
  struct PeriodEnd {
    std::vector<double> v, e;
    std::vector<int> modes;
    double phase = 0.0;
  };
  // What the run gathers period by period for the answer.
  struct History {
    std::vector<std::vector<double>> disp;          // per layer, per period
    std::vector<double> floor_stick;                // per period
    std::vector<std::complex<double>> fundamental;  // of u_k over the last period
    std::vector<double> mean_abs;                   // of the lab-frame v_p over the last period
    std::vector<std::vector<double>> rows;          // the trajectory's last periods
    std::vector<PeriodEnd> ends;
  };
  double fin_pitch() const {
    const FinProfile& fins = s_.trough.fins;
    return fins.is_smooth() ? 0.0 : fins.pitch_m();
  }
  double layer_x(int k) const { return k == 0 ? floor_x() : y_[ix(k)]; }
  PeriodEnd snapshot() const;
  bool same_end(const PeriodEnd& a, const PeriodEnd& b) const;
  void start_at_rest();
  void run_period(int p, History& h);
  void add_sample(double ts, History& h) const;
  std::vector<double> trajectory_row(double ts) const;
  void integrate_to(double target, double t_end, double& stuck);
  Prediction summarize(const SteadyStateDetector& detector, History& h) const;
  std::vector<double> apply_grip_film_and_throw(Prediction& pred, std::vector<double>& vc) const;
  void report_layers(Prediction& pred, const std::vector<double>& vc, const History& h) const;
  void fill_trajectory(Prediction& pred, std::vector<std::vector<double>> rows,
                       const std::vector<double>& mean_shift) const;

  const Scenario& s_;
  const Drive& d_;
  Setup k_;
  PredictOptions o_;
  int n_;
  bool fins_;
  std::optional<FinBody> body_;
  std::vector<double> y_;
  std::vector<Slip> modes_;  // [0]: floor, [k >= 1]: interface k
  CvodeIntegrator cvode_;
  double t_ = 0.0;
  long events_ = 0;
};

void LayeredSimulation::rhs(double t, const double* y, double* yd) const {
  const double a = along(t);
  if (fins_) body_->rhs(t, y, body_push(y, body_->x_velocity(y)), yd);
  for (int k = fins_ ? 1 : 0; k < n_; ++k) {
    const double below = k == 0 ? 0.0 : chain_force(k, y);
    const double above = k + 1 < n_ ? chain_force(k + 1, y) : 0.0;
    if (k == 0) {
      if (modes_[0] == Slip::Stick) {
        yd[ix(0)] = yd[iu(0)] = 0.0;
        continue;
      }
      const double s = sign_of(modes_[0]);
      const double mu = s > 0.0 ? k_.floor.forward : k_.floor.backward;
      yd[ix(0)] = y[iu(0)];
      yd[iu(0)] = a + (above - s * mu * sliding_load(0, t)) / k_.m - k_.floor_drag * y[iu(0)];
      continue;
    }
    yd[ix(k)] = y[iu(k)];
    yd[iu(k)] = a + (above - below) / k_.m;
    yd[ie(k)] = modes_[k] == Slip::Stick
                    ? y[iu(k)] - u_of(k - 1, y)
                    : sign_of(modes_[k]) * k_.mu_b * sliding_load_rate(k, t) / k_.K;
  }
}

// g[0]: the normal acceleration (throw and landing); then the floor's roots (the ratchet's two,
// or the fin body's of its mode); then two per interface k. A stuck contact watches both
// friction limits (rising crossings); a slipping one watches the end of its slip (a crossing
// against the sliding direction) and parks the other.
void LayeredSimulation::roots(double t, const double* y, double* g) const {
  g[0] = normal_acc(t) + k_.cohesion / (n_ * k_.m);
  if (fins_) {
    body_->roots(t, y, body_push(y, body_->x_velocity(y)), g + 1);
  } else if (modes_[0] == Slip::Stick) {
    const double f = floor_demand(t, y), w = load(0, t);
    g[1] = f - k_.floor.forward * w;
    g[2] = -f - k_.floor.backward * w;
  } else {
    g[1] = y[iu(0)];
    g[2] = 1.0;
  }
  for (int k = 1; k < n_; ++k) {
    const double limit = k_.mu_bs * load(k, t);
    const int r = chain_root(k);
    if (modes_[k] == Slip::Stick) {
      g[r] = k_.K * y[ie(k)] - limit;
      g[r + 1] = -k_.K * y[ie(k)] - limit;
    } else {
      const double s = sign_of(modes_[k]);
      g[r] = (y[iu(k)] - u_of(k - 1, y)) - s * k_.mu_b * sliding_load_rate(k, t) / k_.K;
      g[r + 1] = 1.0;
    }
  }
}

void LayeredSimulation::decide_floor(double t) {
  const double f = floor_demand(t, y_.data()), w = load(0, t);
  if (f > k_.floor.forward * w) modes_[0] = Slip::Forward;
  else if (-f > k_.floor.backward * w) modes_[0] = Slip::Backward;
  else modes_[0] = Slip::Stick;
  if (modes_[0] == Slip::Stick) y_[iu(0)] = 0.0;
}

// The chains hold while their elastic force is inside the friction cone; at the limit they
// slip in the direction of the relative motion they resist.
void LayeredSimulation::decide_chain(int k, double t) {
  const double limit = (modes_[k] == Slip::Stick ? k_.mu_bs : k_.mu_b) * load(k, t);
  const double force = k_.K * y_[ie(k)];
  if (std::abs(force) < limit || (limit == 0.0 && force == 0.0)) {
    modes_[k] = Slip::Stick;
    return;
  }
  modes_[k] = force > 0.0 ? Slip::Forward : Slip::Backward;
  y_[ie(k)] = sign_of(modes_[k]) * k_.mu_b * sliding_load(k, t) / k_.K;
}

void LayeredSimulation::start_phase(double t) {
  t_ = t;
  if (++events_ > 200000L + 2000L * o_.max_periods)
    throw std::runtime_error("layered: too many stick/slip events at t = " + std::to_string(t) + " s");
  const int n_roots = 1 + floor_root_count() + 2 * (n_ - 1);
  std::vector<int> dir(n_roots, 0);
  if (fins_) {
    const std::vector<int> body_dir = body_->root_directions();
    std::copy(body_dir.begin(), body_dir.end(), dir.begin() + 1);
  } else {
    dir[1] = modes_[0] == Slip::Stick ? 1 : -static_cast<int>(modes_[0]);
    dir[2] = 1;
  }
  for (int k = 1; k < n_; ++k) {
    dir[chain_root(k)] = modes_[k] == Slip::Stick ? 1 : -static_cast<int>(modes_[k]);
    dir[chain_root(k) + 1] = 1;
  }
  cvode_.start(
      t, y_.data(), [this](double tt, const double* y, double* yd) { rhs(tt, y, yd); }, n_roots,
      [this](double tt, const double* y, double* g) { roots(tt, y, g); }, dir,
      fins_ ? body_->max_step() : 0.0);
}

void LayeredSimulation::handle(const CvodeIntegrator::Step& step) {
  const double t = step.t;
  const auto& r = step.fired;
  // Chains first: the floor's decision depends on the chain force above it.
  for (int k = 1; k < n_; ++k) {
    const int c = chain_root(k);
    if (r[c] == 0 && r[c + 1] == 0 && r[0] == 0) continue;
    if (modes_[k] == Slip::Stick) {
      if (r[c] != 0) {
        modes_[k] = Slip::Forward;
        y_[ie(k)] = k_.mu_b * sliding_load(k, t) / k_.K;
      } else if (r[c + 1] != 0) {
        modes_[k] = Slip::Backward;
        y_[ie(k)] = -k_.mu_b * sliding_load(k, t) / k_.K;
      } else {
        decide_chain(k, t);
      }
    } else if (r[c] != 0) {
      modes_[k] = Slip::Stick;  // the slider stopped; the chains reform at their current strain
    } else {
      decide_chain(k, t);
    }
  }
  if (fins_) {
    const std::vector<int> fired(r.begin() + 1, r.begin() + 1 + floor_root_count());
    if (std::any_of(fired.begin(), fired.end(), [](int f) { return f != 0; })) {
      body_->handle_roots(t, fired, [this](double vx) { return body_push(y_.data(), vx); });
      std::copy(body_->state(), body_->state() + FinBody::state_size, y_.begin());
    }
  } else if (r[1] != 0 || r[2] != 0 || r[0] != 0) {
    if (modes_[0] == Slip::Stick && r[1] != 0) modes_[0] = Slip::Forward;
    else if (modes_[0] == Slip::Stick && r[2] != 0) modes_[0] = Slip::Backward;
    else if (modes_[0] != Slip::Stick && r[1] != 0) {
      y_[iu(0)] = 0.0;
      decide_floor(t);
    } else if (r[0] != 0 && modes_[0] == Slip::Stick) {
      decide_floor(t);
    }
  }
  start_phase(t);
}

LayeredSimulation::PeriodEnd LayeredSimulation::snapshot() const {
  PeriodEnd end;
  for (int k = fins_ ? 1 : 0; k < n_; ++k) end.v.push_back(y_[iu(k)]);
  for (int k = 1; k < n_; ++k) end.e.push_back(y_[ie(k)]);
  for (int k = fins_ ? 1 : 0; k < n_; ++k) end.modes.push_back(static_cast<int>(modes_[k]));
  if (fins_) {
    const double pitch = fin_pitch();
    const Eigen::Vector2d p = body_->position(), v = body_->velocity();
    end.v.push_back(v.x());
    end.v.push_back(v.y());
    end.modes.push_back(static_cast<int>(body_->mode()));
    end.modes.push_back(body_->mode() == BodyMode::Flight ? -1 : static_cast<int>(body_->piece()));
    end.phase = pitch > 0.0 ? p.x() - pitch * std::floor(p.x() / pitch) : 0.0;
  }
  return end;
}

bool LayeredSimulation::same_end(const PeriodEnd& a, const PeriodEnd& b) const {
  const double pitch = fin_pitch();
  const double vt = 1e-6 * d_.amplitude_m() * d_.omega(), et = 1e-6 * d_.amplitude_m();
  for (size_t i = 0; i < a.v.size(); ++i) if (std::abs(a.v[i] - b.v[i]) > vt) return false;
  for (size_t i = 0; i < a.e.size(); ++i) if (std::abs(a.e[i] - b.e[i]) > et) return false;
  double dx = std::abs(a.phase - b.phase);
  if (pitch > 0.0) dx = std::min(dx, pitch - dx);
  return dx <= et && a.modes == b.modes;
}

void LayeredSimulation::start_at_rest() {
  if (fins_) {
    body_->start_at_rest([this](double vx) { return body_push(y_.data(), vx); });
    std::copy(body_->state(), body_->state() + FinBody::state_size, y_.begin());
  } else {
    decide_floor(0.0);
  }
  start_phase(0.0);
}

// Fig. 18's v_p is the lab-frame velocity (the integral of the force on the grains): amplitude
// and lag are taken there; its period mean is v_c all the same.
void LayeredSimulation::add_sample(double ts, History& h) const {
  const double w = d_.omega();
  for (int k = 0; k < n_; ++k) {
    const double v = u_of(k, y_.data()) + d_.x_velocity(ts);
    h.fundamental[k] += v * std::exp(std::complex<double>(0.0, -w * ts));
    h.mean_abs[k] += std::abs(v);
  }
}

std::vector<double> LayeredSimulation::trajectory_row(double ts) const {
  std::vector<double> row{ts, d_.x(ts) * 1e3, d_.x_velocity(ts) * 1e3};
  for (int k = 0; k < n_; ++k) row.push_back(u_of(k, y_.data()) * 1e3);
  for (int k = 0; k < n_; ++k) row.push_back((u_of(k, y_.data()) + d_.x_velocity(ts)) * 1e3);
  return row;
}

// Integrates to target through every event on the way, adding the time the floor spent at rest
// to stuck step by step.
void LayeredSimulation::integrate_to(double target, double t_end, double& stuck) {
  while (t_ < target) {
    const bool was_stuck = floor_at_rest();
    const double before = t_;
    const auto step = cvode_.advance(target, t_end, y_.data());
    if (fins_) std::copy(y_.begin(), y_.begin() + FinBody::state_size, body_->state());
    if (was_stuck) stuck += step.t - before;
    t_ = step.t;
    if (step.root) handle(step);
  }
}

// Period p: sampled M times, each sample reached from the previous one, then integrated to the
// next; the period's displacements, floor stick, trajectory rows and end state go to h.
void LayeredSimulation::run_period(int p, History& h) {
  const double T = d_.period_s();
  // Samples per period for the fundamental of v_p (lags, amplitudes): 32 resolve it to well
  // under a degree. The integration stops at them, so a recorded trajectory is taken on the
  // same grid: a finer one for the trajectory alone would move the answer.
  constexpr int M = layered_samples_per_period;
  const double dt = T / M;
  const double t_end = (p + 1) * T;
  std::vector<double> x0(n_);
  for (int k = 0; k < n_; ++k) x0[k] = layer_x(k);
  std::fill(h.fundamental.begin(), h.fundamental.end(), std::complex<double>(0.0));
  std::fill(h.mean_abs.begin(), h.mean_abs.end(), 0.0);
  double stuck = 0.0;
  const bool keep = o_.record_trajectory;
  std::vector<std::vector<double>> period_rows;
  for (int j = 0; j < M; ++j) {
    const double ts = p * T + j * dt;
    add_sample(ts, h);
    if (keep) period_rows.push_back(trajectory_row(ts));
    const double target = j + 1 == M ? t_end : ts + dt;
    integrate_to(target, t_end, stuck);
  }
  for (int k = 0; k < n_; ++k) h.disp[k].push_back(layer_x(k) - x0[k]);
  h.floor_stick.push_back(stuck / T);
  if (keep) {
    h.rows.insert(h.rows.end(), period_rows.begin(), period_rows.end());
    const size_t cap = static_cast<size_t>(o_.trajectory_periods) * M;
    if (h.rows.size() > cap) h.rows.erase(h.rows.begin(), h.rows.end() - cap);
  }
  h.ends.push_back(snapshot());
}

Prediction LayeredSimulation::run() {
  const double T = d_.period_s();
  History h;
  h.disp.resize(n_);
  h.fundamental.resize(n_);
  h.mean_abs.resize(n_);
  start_at_rest();
  h.ends.push_back(snapshot());
  SteadyStateDetector detector(o_, T);
  for (int p = 0;; ++p) {
    run_period(p, h);
    const int done = p + 1;
    double moved = 0.0;  // of the bed's mass centre (equal masses)
    for (int k = 0; k < n_; ++k) moved += h.disp[k][p] / n_;
    if (detector.add_period(moved, [&](int m) { return same_end(h.ends[done], h.ends[done - m]); })) break;
  }
  return summarize(detector, h);
}

Prediction LayeredSimulation::summarize(const SteadyStateDetector& detector, History& h) const {
  const double T = d_.period_s();
  const int periods = detector.periods();
  const SteadyWindow win = detector.window();
  const int multiple = detector.multiple();
  const int window = win.end - win.begin;
  Prediction pred;
  pred.periods_simulated = periods;
  pred.steady = detector.steady();
  pred.steady_period_multiple = multiple;
  double weighted = 0.0, stick = 0.0;
  std::vector<double> vc(n_);
  for (int k = 0; k < n_; ++k) {
    for (int i = win.begin; i < win.end; ++i) vc[k] += h.disp[k][i];
    vc[k] /= window * T;
    weighted += vc[k] / n_;  // equal masses
  }
  for (int i = win.begin; i < win.end; ++i) stick += h.floor_stick[i];
  // The per-period fractions add up to the window only to rounding.
  pred.stick_fraction = std::min(1.0, stick / window);
  pred.conveying_velocity_m_s = weighted;
  pred.period_spread_m_s = win.spread_m / T;
  pred.standard_error_m_s = win.standard_error_m / T;
  const std::vector<double> mean_shift = apply_grip_film_and_throw(pred, vc);
  const FinProfile& fins = s_.trough.fins;
  pred.tips_crossed_per_period = fins.is_smooth() ? 0.0 : vc[0] * T / fins.pitch_m();
  pred.vibration_strength = vibration_strength(s_);
  pred.state = classify_flow(pred.conveying_velocity_m_s);
  pred.conveying_rate_per_s = conveying_rate_per_s(pred.conveying_velocity_m_s, s_);
  report_layers(pred, vc, h);
  pred.extra["layers"] = n_;
  pred.extra["events"] = static_cast<double>(events_);
  pred.extra["cvode_steps"] = static_cast<double>(cvode_.steps_taken());
  if (o_.record_trajectory) fill_trajectory(pred, std::move(h.rows), mean_shift);
  return pred;
}

// The fins' grip (models/fin_grip) scales the chains' period means; the fluidised film's steady
// flow on them (models/film_flow) adds a constant per layer; the gentle faces' throw
// (models/gentle_throw) then keeps the unthrown part (1 - phi) of each mean and adds the thrown
// part's drift. So the period spread is the chains' own, times grip (1 - phi). vc becomes the
// layers' final means; the shift of each from the chains' own is returned for the trajectory.
std::vector<double> LayeredSimulation::apply_grip_film_and_throw(Prediction& pred, std::vector<double>& vc) const {
  const std::vector<double> chains = vc;
  for (double& v : vc) v *= k_.grip;
  const FilmFlow film = film_flow(s_, k_.depth, vc, k_.film);
  const GentleThrow thrown = gentle_throw(s_, film.layer_mean_m_s, k_.gentle);
  pred.period_spread_m_s *= k_.grip * (1.0 - thrown.thrown_fraction);
  pred.standard_error_m_s *= k_.grip * (1.0 - thrown.thrown_fraction);
  std::vector<double> mean_shift(n_);
  for (int k = 0; k < n_; ++k) mean_shift[k] = thrown.layer_mean_m_s[k] - chains[k];
  vc = thrown.layer_mean_m_s;
  pred.conveying_velocity_m_s = thrown.bed_mean_m_s;
  pred.extra["fin_grip"] = k_.grip;
  pred.extra["throw_lift"] = thrown.lift;
  pred.extra["thrown_fraction"] = thrown.thrown_fraction;
  pred.extra["throw_drift_mm_s"] = thrown.drift_m_s * 1e3;
  pred.extra["throw_gravity_drift_mm_s"] = thrown.gravity_drift_m_s * 1e3;
  pred.extra["film_lift"] = film.lift;
  pred.extra["film_fraction"] = film.fluid_fraction;
  pred.extra["film_viscosity_m2_s"] = film.viscosity_m2_s;
  pred.extra["film_base_velocity_mm_s"] = film.base_velocity_m_s * 1e3;
  return mean_shift;
}

// Per layer (1 = bottom, as in Fig. 18): v_c, the amplitude of the lab-frame v_p's fundamental,
// its mean magnitude, and its phase lag behind the bottom layer (deg and ms).
void LayeredSimulation::report_layers(Prediction& pred, const std::vector<double>& vc, const History& h) const {
  constexpr int M = layered_samples_per_period;
  const double w = d_.omega();
  const double phase0 = std::arg(h.fundamental[0]);
  for (int k = 0; k < n_; ++k) {
    const std::string key = "layer" + std::to_string(k + 1) + "_";
    pred.extra[key + "vc_mm_s"] = vc[k] * 1e3;
    pred.extra[key + "vp_amplitude_mm_s"] = 2.0 * std::abs(h.fundamental[k]) / M * 1e3;
    pred.extra[key + "vp_mean_abs_mm_s"] = h.mean_abs[k] / M * 1e3;
    double lag = phase0 - std::arg(h.fundamental[k]);
    lag = std::remainder(lag, 2.0 * units::pi);
    pred.extra[key + "lag_deg"] = units::rad_to_deg(lag);
    pred.extra[key + "lag_ms"] = lag / w * 1e3;
  }
}

// The rows were recorded on the chains' own velocities; each layer's is shifted by the change
// of its mean (grip, film, throw) so that the trajectory agrees with the reported v_c.
void LayeredSimulation::fill_trajectory(Prediction& pred, std::vector<std::vector<double>> rows,
                                        const std::vector<double>& mean_shift) const {
  pred.trajectory.columns = {"time_s", "trough_x_mm", "trough_v_mm_s"};
  for (int k = 0; k < n_; ++k)
    pred.trajectory.columns.push_back("layer" + std::to_string(k + 1) + "_vp_mm_s");
  for (int k = 0; k < n_; ++k)
    pred.trajectory.columns.push_back("layer" + std::to_string(k + 1) + "_v_lab_mm_s");
  for (auto& row : rows)
    for (int k = 0; k < n_; ++k) {
      row[3 + k] += mean_shift[k] * 1e3;
      row[3 + n_ + k] += mean_shift[k] * 1e3;
    }
  pred.trajectory.rows = std::move(rows);
}

}  // namespace

Prediction LayeredModel::predict(const Scenario& s, const ParameterValues& values,
                                 const PredictOptions& options) const {
  const ParameterValues p = resolve_parameters(*this, values);
  const double layers = p.at("layers");  // whole, as resolve_parameters checks
  validate(options);  // before the model is set up
  Setup setup;
  setup.n = static_cast<int>(layers);
  const double depth = s.bed.effective_depth_m(s.trough);
  const double thickness = depth / setup.n;
  setup.m = s.bed.bulk_density_kg_m3(s.material.particle_density_kg_m3) * thickness;
  // The bed's own scales turn the two scaled parameters into SI (see parameters()).
  const double d = s.bed.particle_diameter_m, g = s.gravity();
  if (d <= 0.0)
    throw_bad_field("bed.particle_diameter_mm", 0.0,
                    "must be > 0 for the layered model (its chain modulus and floor drag are in "
                    "grain scales)");
  const double shear_modulus_pa = p.at("chain_shear_modulus") * s.material.particle_density_kg_m3 * g * d;
  setup.K = shear_modulus_pa / thickness;
  setup.C = 2.0 * p.at("chain_damping_ratio") * std::sqrt(setup.K * setup.m);
  setup.mu_b = p.at("bulk_friction");
  setup.mu_bs = p.at("bulk_static_ratio") * setup.mu_b;
  setup.floor_drag = p.at("floor_drag") * std::sqrt(g / d);
  setup.floor = ratchet_law(s.trough.fins, p.at("wall_friction_factor") * s.material.friction_pw,
                            p.at("tip_shear_friction"));
  setup.fin_body = p.at("fin_body") == 1.0;
  const double bond = bond_number(s);
  if (bond > 0.0 && setup.fin_body)
    throw InputError("material.cohesion_energy_density_j_m3 = " + format_number(s.material.cohesion_energy_density_j_m3) +
                     ": the layered model's fin body (fin_body = 1) has no cohesion term; use fin_body = 0");
  setup.cohesion = cohesive_stress_pa(s, p.at("cohesion_strength"));
  // The cemented share of the floor slides over the tips with the wall friction both ways.
  const double cemented = 1.0 - 1.0 / (1.0 + bond / p.at("cohesion_ratchet_bond"));
  const double block = p.at("wall_friction_factor") * s.material.friction_pw;
  setup.floor.forward += cemented * (block - setup.floor.forward);
  setup.floor.backward += cemented * (block - setup.floor.backward);
  // Cohesion holds the bed down as weight would: the corrections' lifts are Gamma's share of both.
  const double weight_pa = setup.n * setup.m * s.gravity() * std::cos(s.trough.incline_rad);
  const double lift_scale = 1.0 / (1.0 + setup.cohesion / weight_pa);
  // Restitution 0, the single body's default: a granular lump hitting a face keeps no normal
  // velocity.
  setup.body = {p.at("wall_friction_factor") * s.material.friction_pw, 0.0};
  setup.depth = depth;
  setup.film = {p.at("film_fluidity"), p.at("film_onset_lift"), p.at("film_span_lift"), lift_scale};
  // The grip stands for the valleys' fill under the ratchet; the fin body already rides the
  // fins' own profile, height and all.
  if (setup.fin_body && p.at("fin_grip_exponent") != 0.0)
    throw_bad_field("layered.fin_grip_exponent", p.at("fin_grip_exponent"),
                    "must be 0 with fin_body = 1 (the fin body follows the fins' height itself)");
  setup.grip = fin_grip(s, p.at("fin_grip_exponent"));
  setup.gentle = {p.at("gentle_throw") == 1.0, p.at("throw_onset_lift"), p.at("throw_span_lift"),
                  p.at("throw_drift"), lift_scale, p.at("throw_gravity_share")};
  LayeredSimulation sim(s, setup, options);
  Prediction pred = sim.run();
  pred.model = name();
  pred.extra["chain_frequency_hz"] = std::sqrt(setup.K / setup.m) / (2.0 * units::pi);
  pred.extra["bond_number"] = bond;
  pred.extra["cohesive_stress_pa"] = setup.cohesion;
  if (!setup.fin_body) {
    pred.extra["floor_forward_friction"] = setup.floor.forward;
    pred.extra["floor_backward_friction"] = setup.floor.backward;
  }
  check_physical_bounds(pred, s, name());
  return pred;
}

}  // namespace vibcon
