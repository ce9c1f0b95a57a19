// Hybrid (event-driven) simulation of one body on the finned floor with CVODE.
//
// Equations, per unit mass, in the trough frame with applied force F(t) =
// (-g sin theta - X''(t), -g cos theta - Z''(t)):
//   flight:           x'' = F_x, z'' = F_z
//   contact (path s): u' = F.t - sign(u) mu N,  N = -F.n - kappa u^2 >= 0
//   stick:            u = 0 while |F.t| <= mu N
// with t, n, kappa the tangent, normal and curvature of the offset path (models/contact_path).
// Oracle used by the tests: from rest in a valley the body starts up the gentle face when the
// pseudo-acceleration exceeds g sin(beta + theta + phi) / cos(beta + phi), phi = atan(mu).
#include "models/single_body.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

#include "core/input_error.hpp"
#include "models/contact_path.hpp"
#include "models/cvode_integrator.hpp"

namespace vibcon {

std::string SingleBodyModel::description() const {
  return "one sphere (point mass for d = 0) on the fin profile: stick, Coulomb slide, flight, "
         "impacts; events by CVODE root finding";
}

std::vector<FreeParameter> SingleBodyModel::parameters() const {
  // The body stands for the bed's bottom layer, not for one grain: a granular lump hitting a
  // face dissipates its normal velocity almost entirely, so the restitution defaults to 0 (the
  // scenario's grain-scale restitution is the DEM's). With e > ~0.2 a single body on these
  // fins bounces chaotically above Gamma ~ 2 and its v_c becomes a noisy long-run average.
  return {
      {"friction_factor", "1", "effective friction = factor * material.friction_pw", 0.05, 3.0, 1.0},
      {"restitution", "1", "normal restitution of impacts on the fin faces", 0.0, 1.0, 0.0},
  };
}

BodyContact single_body_contact(const Scenario& s, const ParameterValues& p) {
  return {p.at("friction_factor") * s.material.friction_pw, p.at("restitution")};
}

Prediction SingleBodyModel::predict(const Scenario& s, const ParameterValues& values,
                                    const PredictOptions& options) const {
  Prediction p = simulate_single_body(s, single_body_contact(s, resolve_parameters(*this, values)),
                                      options);
  p.model = name();
  return p;
}

namespace {

enum class Mode { Flight = 0, Slide = 1, Stick = 2, CornerStick = 3 };

class Simulation {
 public:
  Simulation(const Scenario& s, const BodyContact& c, const PredictOptions& o)
      : scenario_(s),
        drive_(s.drive),
        path_(s.trough.fins, 0.5 * s.bed.particle_diameter_m),
        mu_(c.friction),
        e_(c.restitution),
        options_(o),
        gx_(s.gravity_along()),
        gz_(s.gravity_normal()),
        v_scale_(s.drive.amplitude_m() * s.drive.omega()),
        v_eps_(1e-3 * v_scale_),
        force_eps_(1e-8 * s.gravity()),
        landing_gap_(1e-8 * s.drive.amplitude_m()),
        cvode_(4, o.relative_tolerance, tolerances(s, o), s.drive.period_s() / 16.0) {
    // Start at rest in the valley of period 0 (the corner of the offset path).
    enter_corner(0, Eigen::Vector2d::Zero(), 0.0);
  }

  Prediction run();

 private:
  static std::vector<double> tolerances(const Scenario& s, const PredictOptions& o) {
    const double xa = o.absolute_tolerance_scale * s.drive.amplitude_m();
    const double va = o.absolute_tolerance_scale * s.drive.amplitude_m() * s.drive.omega();
    return {xa, xa, va, va};
  }

  Eigen::Vector2d force(double t) const {
    return {gx_ - drive_.x_acceleration(t), gz_ - drive_.z_acceleration(t)};
  }

  // --- mode entry -------------------------------------------------------------------------
  void enter_flight(const Eigen::Vector2d& p, const Eigen::Vector2d& v, double t);
  void enter_contact(const PathSegment& seg, double s, double u, double t);
  void enter_corner(long period, Eigen::Vector2d v, double t);
  void corner_at_rest(long period, double t);
  // Slide from rest at arc length s in the given direction (+1 toward +x).
  void start_slide(const PathSegment& seg, double s, double direction, double t);
  // At rest at arc length s, without re-testing the friction limit.
  void rest_at(const PathSegment& seg, double s, double t);
  void start_phase(double t);
  void impact_on_path(const PathSegment& seg, double s, Eigen::Vector2d v, double t);
  Eigen::Vector2d impact(Eigen::Vector2d v, const Eigen::Vector2d& n) const;

  // --- events -----------------------------------------------------------------------------
  void handle_roots(const CvodeIntegrator::Step& step);
  void reach_segment_end(double t, bool forward);

  // At rest the state is constant and only the drive moves the root functions; a short slip
  // window (a fraction of a period just above onset) must not fit inside one step.
  double stick_max_step() const { return drive_.period_s() / 128.0; }
  Eigen::Vector2d position() const;
  Eigen::Vector2d velocity() const;
  double normal_force(const PathSegment& seg, double s, double u, double t) const {
    return normal_force(seg, s, u, force(t));
  }
  // With the applied force already evaluated (the right-hand sides and roots need it twice).
  static double normal_force(const PathSegment& seg, double s, double u, const Eigen::Vector2d& f) {
    return -f.dot(seg.normal(s)) - seg.curvature() * u * u;
  }

  const Scenario& scenario_;
  const Drive& drive_;
  ContactPath path_;
  double mu_, e_;
  PredictOptions options_;
  double gx_, gz_;
  double v_scale_, v_eps_;
  // Friction demand within this of the limit counts as holding: at a located stick/slip root
  // the excess is round-off, and deciding on its sign would switch back and forth forever.
  double force_eps_;
  // The landing root fires this far below the contact path, so that a flight that starts on the
  // path (after a lift-off or a rebound, up to round-off below it) starts with a positive gap.
  double landing_gap_;
  CvodeIntegrator cvode_;

  Mode mode_ = Mode::CornerStick;
  PathSegment seg_{};
  long corner_period_ = 0;
  double sign_ = 0.0;   // sliding direction
  double y_[4] = {0, 0, 0, 0};
  double t_ = 0.0;
  double phase_start_ = 0.0;
  long events_ = 0;
};

Eigen::Vector2d Simulation::position() const {
  switch (mode_) {
    case Mode::Flight: return {y_[0], y_[1]};
    case Mode::Slide:
    case Mode::Stick: return seg_.position(y_[0]);
    case Mode::CornerStick:
      return path_.segment(corner_period_, PathPiece::GentleLine).position(0.0);
  }
  return {0, 0};
}

Eigen::Vector2d Simulation::velocity() const {
  switch (mode_) {
    case Mode::Flight: return {y_[2], y_[3]};
    case Mode::Slide: return y_[1] * seg_.tangent(y_[0]);
    default: return {0, 0};
  }
}

Eigen::Vector2d Simulation::impact(Eigen::Vector2d v, const Eigen::Vector2d& n) const {
  const double vn = v.dot(n);
  if (vn >= 0.0) return v;
  const Eigen::Vector2d t(n.y(), -n.x());
  const double vt = v.dot(t);
  // Friction impulse limited by mu times the normal impulse (1 + e)|vn|; it never reverses vt.
  const double vt_after = std::copysign(std::max(std::abs(vt) - mu_ * (1.0 + e_) * -vn, 0.0), vt);
  double vn_after = -e_ * vn;
  if (vn_after < v_eps_) vn_after = 0.0;  // rebound too small to fly: the body stays in contact
  return vn_after * n + vt_after * t;
}

void Simulation::enter_flight(const Eigen::Vector2d& p, const Eigen::Vector2d& v, double t) {
  mode_ = Mode::Flight;
  // Never start a flight below the path: round-off there would hide the next landing.
  y_[0] = p.x(); y_[1] = std::max(p.y(), path_.height(p.x())); y_[2] = v.x(); y_[3] = v.y();
  start_phase(t);
}

void Simulation::enter_contact(const PathSegment& seg, double s, double u, double t) {
  const bool at_start = s <= 0.0, at_end = s >= seg.length;
  // At a valley corner with motion into it (or none), the corner decides.
  if (at_end && u >= 0.0 && path_.junction_after(seg) == Junction::ConcaveCorner)
    return enter_corner(seg.period, u * seg.tangent(s), t);
  if (at_start && u <= 0.0 && path_.junction_after(path_.previous(seg)) == Junction::ConcaveCorner)
    return enter_corner(seg.period, u * seg.tangent(s), t);
  if (normal_force(seg, s, u, t) < 0.0) return enter_flight(seg.position(s), u * seg.tangent(s), t);
  seg_ = seg;
  y_[0] = s; y_[1] = 0.0; y_[2] = 0.0; y_[3] = 0.0;
  if (std::abs(u) > v_eps_) {
    mode_ = Mode::Slide;
    sign_ = u > 0.0 ? 1.0 : -1.0;
    y_[1] = u;
  } else {
    const double ft = force(t).dot(seg.tangent(s));
    const double n = normal_force(seg, s, 0.0, t);
    if (std::abs(ft) <= mu_ * n + force_eps_) {
      mode_ = Mode::Stick;
    } else {
      return start_slide(seg, s, ft > 0.0 ? 1.0 : -1.0, t);
    }
  }
  start_phase(t);
}

void Simulation::enter_corner(long k, Eigen::Vector2d v, double t) {
  const PathSegment steep = path_.segment(k, PathPiece::SteepLine);
  const PathSegment gentle = path_.segment(k, PathPiece::GentleLine);
  const Eigen::Vector2d ns = steep.normal(0.0), ng = gentle.normal(0.0);
  // Alternate impacts on the two faces until the body no longer moves into either; with e < 1
  // this converges geometrically, and any residue is the inelastic limit (at rest).
  for (int i = 0; i < 64 && (v.dot(ns) < 0.0 || v.dot(ng) < 0.0); ++i) {
    v = impact(v, v.dot(ns) < v.dot(ng) ? ns : ng);
    if (i == 63) v.setZero();
  }
  const bool off_s = v.dot(ns) > v_eps_, off_g = v.dot(ng) > v_eps_;
  const Eigen::Vector2d corner = gentle.position(0.0);
  if (off_s && off_g) return enter_flight(corner, v, t);
  if (off_s && v.dot(gentle.tangent(0.0)) > v_eps_)
    return enter_contact(gentle, 0.0, v.dot(gentle.tangent(0.0)), t);
  if (off_g && v.dot(steep.tangent(0.0)) < -v_eps_)
    return enter_contact(steep, steep.length, v.dot(steep.tangent(0.0)), t);
  corner_at_rest(k, t);
}

void Simulation::corner_at_rest(long k, double t) {
  const PathSegment steep = path_.segment(k, PathPiece::SteepLine);
  const PathSegment gentle = path_.segment(k, PathPiece::GentleLine);
  const Eigen::Vector2d f = force(t);
  const double ng = -f.dot(gentle.normal(0.0)), ns = -f.dot(steep.normal(0.0));
  const Eigen::Vector2d corner = gentle.position(0.0);
  if (-ng > 0.0 && -ns > 0.0) return enter_flight(corner, Eigen::Vector2d::Zero(), t);
  if (ng > 0.0 && f.dot(gentle.tangent(0.0)) > mu_ * ng + force_eps_)
    return start_slide(gentle, 0.0, 1.0, t);
  if (ns > 0.0 && -f.dot(steep.tangent(0.0)) > mu_ * ns + force_eps_)
    return start_slide(steep, steep.length, -1.0, t);
  mode_ = Mode::CornerStick;
  corner_period_ = k;
  y_[0] = y_[1] = y_[2] = y_[3] = 0.0;
  start_phase(t);
}

void Simulation::start_slide(const PathSegment& seg, double s, double direction, double t) {
  seg_ = seg;
  // A start from rest needs a net push along `direction`; a marginal one (a tangency of the
  // friction limit, where the excess is round-off) stays at rest, so that the Coulomb term's
  // fixed sign can never point along the motion.
  const double push = direction * (force(t).dot(seg.tangent(s)) -
                                   direction * mu_ * normal_force(seg, s, 0.0, t));
  if (push <= 0.5 * force_eps_) return rest_at(seg, s, t);
  mode_ = Mode::Slide;
  sign_ = direction;
  y_[0] = s; y_[1] = y_[2] = y_[3] = 0.0;
  start_phase(t);
}

void Simulation::rest_at(const PathSegment& seg, double s, double t) {
  const bool at_corner =
      (s <= 1e-15 && path_.junction_after(path_.previous(seg)) == Junction::ConcaveCorner) ||
      (s >= seg.length - 1e-15 && path_.junction_after(seg) == Junction::ConcaveCorner);
  seg_ = seg;
  mode_ = at_corner ? Mode::CornerStick : Mode::Stick;
  corner_period_ = seg.period;
  y_[0] = at_corner ? 0.0 : s;
  y_[1] = y_[2] = y_[3] = 0.0;
  start_phase(t);
}

void Simulation::impact_on_path(const PathSegment& seg, double s, Eigen::Vector2d v, double t) {
  const Eigen::Vector2d n = seg.normal(s);
  v = impact(v, n);
  if (v.dot(n) > 0.0) return enter_flight(seg.position(s), v, t);
  enter_contact(seg, s, v.dot(seg.tangent(s)), t);
}

void Simulation::start_phase(double t) {
  t_ = t;
  phase_start_ = t;
  if (++events_ > 200000L + 2000L * options_.max_periods)
    throw std::runtime_error("single-body: too many events (chattering contact) at t = " +
                             std::to_string(t) + " s");
  switch (mode_) {
    case Mode::Flight:
      cvode_.start(
          t, y_,
          [this](double tt, const double* y, double* yd) {
            const Eigen::Vector2d f = force(tt);
            yd[0] = y[2]; yd[1] = y[3]; yd[2] = f.x(); yd[3] = f.y();
          },
          1,
          [this](double, const double* y, double* g) {
            g[0] = y[1] - path_.height(y[0]) + landing_gap_;
          },
          {-1});
      break;
    case Mode::Slide:
      cvode_.start(
          t, y_,
          [this](double tt, const double* y, double* yd) {
            const Eigen::Vector2d f = force(tt);
            const double n = std::max(normal_force(seg_, y[0], y[1], f), 0.0);
            yd[0] = y[1];
            yd[1] = f.dot(seg_.tangent(y[0])) - sign_ * mu_ * n;
            yd[2] = yd[3] = 0.0;
          },
          4,
          [this](double tt, const double* y, double* g) {
            g[0] = y[1];
            g[1] = normal_force(seg_, y[0], y[1], tt);
            g[2] = y[0];
            g[3] = y[0] - seg_.length;
          },
          {sign_ > 0.0 ? -1 : 1, -1, -1, 1});
      break;
    case Mode::Stick:
      cvode_.start(
          t, y_, [](double, const double*, double* yd) { yd[0] = yd[1] = yd[2] = yd[3] = 0.0; }, 3,
          [this](double tt, const double* y, double* g) {
            const Eigen::Vector2d f = force(tt);
            const double n = normal_force(seg_, y[0], 0.0, f);
            const double ft = f.dot(seg_.tangent(y[0]));
            g[0] = ft - mu_ * n - force_eps_;
            g[1] = -ft - mu_ * n - force_eps_;
            g[2] = n;
          },
          {1, 1, -1}, stick_max_step());
      break;
    case Mode::CornerStick:
      cvode_.start(
          t, y_, [](double, const double*, double* yd) { yd[0] = yd[1] = yd[2] = yd[3] = 0.0; }, 3,
          [this](double tt, const double*, double* g) {
            const PathSegment st = path_.segment(corner_period_, PathPiece::SteepLine);
            const PathSegment ge = path_.segment(corner_period_, PathPiece::GentleLine);
            const Eigen::Vector2d f = force(tt);
            const double ng = -f.dot(ge.normal(0.0)), ns = -f.dot(st.normal(0.0));
            g[0] = f.dot(ge.tangent(0.0)) - mu_ * ng - force_eps_;
            g[1] = -f.dot(st.tangent(0.0)) - mu_ * ns - force_eps_;
            g[2] = std::min(-ng, -ns);
          },
          {1, 1, 1}, stick_max_step());
      break;
  }
}

void Simulation::reach_segment_end(double t, bool forward) {
  const double u = y_[1];
  const PathSegment seg = seg_;
  if (forward) {
    const Junction j = path_.junction_after(seg);
    if (j == Junction::ConcaveCorner) return enter_corner(seg.period, u * seg.tangent(seg.length), t);
    const PathSegment nx = path_.next(seg);
    const Eigen::Vector2d v = u * seg.tangent(seg.length);
    if (j == Junction::ConvexKink && v.dot(nx.normal(0.0)) > 0.0)
      return enter_flight(seg.position(seg.length), v, t);
    return enter_contact(nx, 0.0, v.dot(nx.tangent(0.0)), t);
  }
  const PathSegment pv = path_.previous(seg);
  const Junction j = path_.junction_after(pv);
  if (j == Junction::ConcaveCorner) return enter_corner(seg.period, u * seg.tangent(0.0), t);
  const Eigen::Vector2d v = u * seg.tangent(0.0);
  if (j == Junction::ConvexKink && v.dot(pv.normal(pv.length)) > 0.0)
    return enter_flight(seg.position(0.0), v, t);
  enter_contact(pv, pv.length, v.dot(pv.tangent(pv.length)), t);
}

void Simulation::handle_roots(const CvodeIntegrator::Step& step) {
  const double t = step.t;
  const auto& r = step.fired;
  switch (mode_) {
    case Mode::Flight: {
      const Eigen::Vector2d p(y_[0], y_[1]), v(y_[2], y_[3]);
      const PathSegment seg = path_.segment_at(p.x());
      const double s = seg.project(p);
      // Only a descent onto the floor is a landing; a grazing exit is ignored.
      if (v.dot(seg.normal(s)) < 0.0) return impact_on_path(seg, s, v, t);
      return enter_flight(p, v, t);
    }
    case Mode::Slide: {
      if (r[3] != 0 && y_[1] > 0.0) return reach_segment_end(t, true);
      if (r[2] != 0 && y_[1] < 0.0) return reach_segment_end(t, false);
      if (r[1] != 0) return enter_flight(seg_.position(y_[0]), velocity(), t);
      if (r[0] != 0) {
        // A slide that stops the instant it starts was a marginal slip below the integrator's
        // resolution (a tangency of the friction limit): the body stays at rest.
        if (t - phase_start_ <= 1e-9 * drive_.period_s()) return rest_at(seg_, y_[0], t);
        return enter_contact(seg_, y_[0], 0.0, t);
      }
      return enter_contact(seg_, y_[0], y_[1], t);
    }
    case Mode::Stick:
      // The root that fired decides: re-testing the friction limit at the root would read
      // round-off and could keep the body stuck past its slip point.
      if (r[2] != 0) return enter_flight(seg_.position(y_[0]), Eigen::Vector2d::Zero(), t);
      if (r[0] > 0) return start_slide(seg_, y_[0], 1.0, t);
      if (r[1] > 0) return start_slide(seg_, y_[0], -1.0, t);
      return enter_contact(seg_, y_[0], 0.0, t);
    case Mode::CornerStick: {
      const PathSegment gentle = path_.segment(corner_period_, PathPiece::GentleLine);
      const PathSegment steep = path_.segment(corner_period_, PathPiece::SteepLine);
      if (r[2] > 0) return enter_flight(gentle.position(0.0), Eigen::Vector2d::Zero(), t);
      if (r[0] > 0) return start_slide(gentle, 0.0, 1.0, t);
      if (r[1] > 0) return start_slide(steep, steep.length, -1.0, t);
      return corner_at_rest(corner_period_, t);
    }
  }
}

struct PeriodMark {
  Mode mode;
  int piece;
  double phase_x;  // position within the fin period
  double vx, vz;
};

// Mean, spread and standard error of the per-period displacements in [begin, end).
struct WindowStats {
  double mean = 0.0, spread = 0.0, standard_error = 0.0;
};

WindowStats window_stats(const std::vector<double>& d, int begin, int end, int block) {
  WindowStats w;
  const int n = end - begin;
  for (int i = begin; i < end; ++i) w.mean += d[i];
  w.mean /= n;
  for (int i = begin; i < end; ++i) w.spread += (d[i] - w.mean) * (d[i] - w.mean);
  w.spread = n > 1 ? std::sqrt(w.spread / (n - 1)) : 0.0;
  const int blocks = n / block;
  if (blocks >= 2) {
    double var = 0.0;
    for (int b = 0; b < blocks; ++b) {
      double m = 0.0;
      for (int i = begin + b * block; i < begin + (b + 1) * block; ++i) m += d[i];
      m /= block;
      var += (m - w.mean) * (m - w.mean);
    }
    w.standard_error = std::sqrt(var / (blocks - 1) / blocks);
  }
  return w;
}

Prediction Simulation::run() {
  const double T = drive_.period_s();
  const FinProfile& fins = scenario_.trough.fins;
  const double pitch = fins.is_smooth() ? 0.0 : fins.pitch_m();
  std::vector<double> displacement;  // per period
  std::vector<double> stick_time;
  std::vector<long> valley;          // fin period index of the body at each period end
  std::vector<PeriodMark> marks;
  std::deque<std::vector<std::vector<double>>> samples;
  const double dt_sample = T / options_.samples_per_period;
  // Block averaging for motions with no periodic orbit (chaotic bouncing): blocks of 10
  // periods, the first fifth of the run discarded as transient, converged when the standard
  // error of the mean is below 2% of it or a fifth of the stationary threshold.
  constexpr int block = 10;
  constexpr int min_blocks = 6;
  const double v_tolerance = 0.2 * stationary_velocity_m_s;

  auto mark = [&]() {
    const Eigen::Vector2d p = position(), v = velocity();
    PeriodMark m{mode_, mode_ == Mode::Flight ? -1 : static_cast<int>(seg_.piece), 0.0, v.x(), v.y()};
    if (pitch > 0.0) m.phase_x = p.x() - pitch * std::floor(p.x() / pitch);
    return m;
  };
  auto same = [&](const PeriodMark& a, const PeriodMark& b) {
    // Ten times the integration tolerances: tighter would miss orbits that are periodic to
    // the solver's accuracy, looser would stop inside a decaying transient.
    const double xt = 10.0 * options_.absolute_tolerance_scale * drive_.amplitude_m();
    const double vt = 10.0 * options_.absolute_tolerance_scale * v_scale_;
    double dx = std::abs(a.phase_x - b.phase_x);
    if (pitch > 0.0) dx = std::min(dx, pitch - dx);
    return a.mode == b.mode && dx < xt && std::abs(a.vx - b.vx) < vt && std::abs(a.vz - b.vz) < vt;
  };
  auto valley_of = [&](double x) { return pitch > 0.0 ? fins.period_index(x) : 0L; };

  marks.push_back(mark());
  valley.push_back(valley_of(position().x()));
  int multiple = 0;
  bool converged = false;
  for (int n = 0; n < options_.max_periods; ++n) {
    const double t_end = (n + 1) * T;
    const double x0 = position().x();
    double stuck = 0.0;
    std::vector<std::vector<double>> period_samples;
    double next_sample = n * T;
    while (t_ < t_end) {
      const bool sampling = options_.record_trajectory;
      const double target = sampling ? std::min(next_sample, t_end) : t_end;
      const double t_before = t_;
      const Mode mode_before = mode_;
      CvodeIntegrator::Step step;
      if (target > t_) {
        step = cvode_.advance(target, t_end, y_);
      } else {
        step.t = t_;  // a sample exactly at the current time
      }
      if (mode_before == Mode::Stick || mode_before == Mode::CornerStick) stuck += step.t - t_before;
      t_ = step.t;
      if (step.root) {
        handle_roots(step);
        continue;
      }
      if (sampling && t_ >= next_sample) {
        const Eigen::Vector2d p = position(), v = velocity();
        period_samples.push_back({t_, drive_.x(t_) * 1e3, drive_.x_velocity(t_) * 1e3, p.x() * 1e3,
                                  p.y() * 1e3, v.x() * 1e3, v.y() * 1e3,
                                  static_cast<double>(mode_)});
        next_sample += dt_sample;
        if (next_sample > t_end - 0.5 * dt_sample) next_sample = t_end + dt_sample;
      }
    }
    displacement.push_back(position().x() - x0);
    stick_time.push_back(stuck);
    valley.push_back(valley_of(position().x()));
    if (options_.record_trajectory) {
      samples.push_back(std::move(period_samples));
      while (static_cast<int>(samples.size()) > options_.trajectory_periods) samples.pop_front();
    }
    marks.push_back(mark());
    const int done = n + 1;
    if (done < options_.min_periods) continue;
    for (int m = 1; m <= 4 && multiple == 0; ++m)
      if (done >= m + options_.min_periods - 1 && same(marks[done], marks[done - m])) multiple = m;
    if (multiple) break;
    if (done % block == 0 && done >= block * min_blocks) {
      const int begin = (done / 5 / block) * block;
      // A body that has not left its valley over the whole measured window is reported as
      // v_c = 0 with no error (below): that answer already meets the goal, so stop here rather
      // than average its rocking to the cap.
      const auto [lo, hi] = std::minmax_element(valley.begin() + begin, valley.end());
      const WindowStats w = window_stats(displacement, begin, done, block);
      if ((pitch > 0.0 && *lo == *hi) ||
          w.standard_error / T <= std::max(0.02 * std::abs(w.mean) / T, v_tolerance)) {
        converged = true;
        break;
      }
    }
  }
  const int periods = static_cast<int>(displacement.size());
  const int begin = multiple > 0 ? periods - multiple : (periods / 5 / block) * block;
  const WindowStats w = window_stats(displacement, begin, periods, block);
  Prediction pred;
  pred.periods_simulated = periods;
  pred.steady = multiple > 0 || converged;
  pred.steady_period_multiple = multiple;
  double stuck = 0.0;
  for (int i = begin; i < periods; ++i) stuck += stick_time[i];
  pred.stick_fraction = stuck / ((periods - begin) * T);
  // A body that never left its valley has no long-run velocity, however it rocks inside it.
  const auto [lo, hi] = std::minmax_element(valley.begin() + begin, valley.end());
  pred.confined = pitch > 0.0 && *lo == *hi;
  pred.conveying_velocity_m_s = pred.confined ? 0.0 : w.mean / T;
  pred.period_spread_m_s = w.spread / T;
  pred.standard_error_m_s = multiple > 0 || pred.confined ? 0.0 : w.standard_error / T;
  pred.tips_crossed_per_period =
      pitch > 0.0 ? static_cast<double>(valley.back() - valley[begin]) / (periods - begin) : 0.0;
  pred.vibration_strength = vibration_strength(scenario_);
  pred.state = classify_flow(pred.conveying_velocity_m_s);
  pred.conveying_rate_per_s = conveying_rate_per_s(pred.conveying_velocity_m_s, scenario_);
  if (options_.record_trajectory) {
    pred.trajectory.columns = {"time_s", "trough_x_mm", "trough_v_mm_s", "body_x_mm", "body_z_mm",
                               "body_vx_mm_s", "body_vz_mm_s", "mode"};
    for (auto& per : samples)
      for (auto& row : per) pred.trajectory.rows.push_back(std::move(row));
  }
  pred.extra["events"] = static_cast<double>(events_);
  pred.extra["cvode_steps"] = static_cast<double>(cvode_.steps_taken());
  return pred;
}

}  // namespace

Prediction simulate_single_body(const Scenario& s, const BodyContact& contact,
                                const PredictOptions& options) {
  require_non_negative("friction", contact.friction);
  require_in_closed("restitution", contact.restitution, 0.0, 1.0);
  if (options.max_periods < options.min_periods || options.min_periods < 1)
    throw InputError("max_periods must be >= min_periods >= 1");
  Simulation sim(s, contact, options);
  return sim.run();
}

}  // namespace vibcon
