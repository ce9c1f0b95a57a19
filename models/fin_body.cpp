// The body on the fin path: modes, phases and events (see fin_body.hpp).
//
// Per unit tangential mass, with F(t) = (-g sin theta - X''(t), -g cos theta - Z''(t)), the
// external force q along x and the mass matrix M = diag(1, lambda):
//   flight:           x'' = F_x + q, z'' = F_z
//   contact (path s): M (u' t - kappa u^2 n) = M F + q e_x + N (n - sigma mu t),  N >= 0
//   stick:            u = 0 while |G.t| <= mu N, N = -G.n, G = M F + q e_x
// with t, n, kappa the tangent, normal and curvature of the offset path (models/contact_path).
// Impacts: the normal velocity becomes -e v_n; the friction impulse, at most mu times the
// normal one, slows the tangential velocity and never reverses it.
#include "models/fin_body.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "models/single_body.hpp"

namespace vibcon {

FinBody::FinBody(const Scenario& s, const BodyContact& c, const PredictOptions& o,
                 double normal_mass_ratio)
    : drive_(s.drive),
      path_(s.trough.fins, 0.5 * s.bed.particle_diameter_m),
      mu_(c.friction),
      e_(c.restitution),
      lambda_(normal_mass_ratio),
      max_events_(200000L + 2000L * o.max_periods),
      gx_(s.gravity_along()),
      gz_(s.gravity_normal()),
      v_scale_(s.drive.amplitude_m() * s.drive.omega()),
      v_eps_(1e-3 * v_scale_),
      force_eps_(1e-8 * s.gravity()),
      landing_gap_(1e-8 * s.drive.amplitude_m()),
      // At rest the state is constant and only the drive moves the root functions; a short slip
      // window (a fraction of a period just above onset) must not fit inside one step.
      stick_max_step_(s.drive.period_s() / 128.0) {
  if (!(normal_mass_ratio >= 1.0)) throw std::invalid_argument("FinBody: normal mass ratio below 1");
}

void FinBody::start_at_rest(const External& q) {
  external_ = q;
  enter_corner(0, Eigen::Vector2d::Zero(), 0.0);
  external_ = nullptr;
}

double FinBody::slide_normal(const PathSegment& seg, double s, double u, const Eigen::Vector2d& g,
                             double sigma) const {
  const Eigen::Vector2d t = seg.tangent(s), n = seg.normal(s);
  const double d = lambda_ - 1.0;
  const double m_tt = 1.0 + d * t.y() * t.y(), m_nn = 1.0 + d * t.x() * t.x();
  const double m_tn = d * t.x() * t.y();
  const double k = seg.curvature() * u * u;
  return (m_tn * (g.dot(t) + k * m_tn) / m_tt - k * m_nn - g.dot(n)) /
         (1.0 + sigma * mu_ * m_tn / m_tt);
}

double FinBody::slide_acceleration(const PathSegment& seg, double s, double u,
                                   const Eigen::Vector2d& g, double sigma, double normal) const {
  const Eigen::Vector2d t = seg.tangent(s);
  const double d = lambda_ - 1.0;
  const double m_tt = 1.0 + d * t.y() * t.y(), m_tn = d * t.x() * t.y();
  const double k = seg.curvature() * u * u;
  return (g.dot(t) - sigma * mu_ * normal + k * m_tn) / m_tt;
}

Eigen::Vector2d FinBody::position() const {
  switch (mode_) {
    case BodyMode::Flight: return {y_[0], y_[1]};
    case BodyMode::Slide:
    case BodyMode::Stick: return seg_.position(y_[0]);
    case BodyMode::CornerStick:
      return path_.segment(corner_period_, PathPiece::GentleLine).position(0.0);
  }
  return {0, 0};
}

Eigen::Vector2d FinBody::velocity() const {
  switch (mode_) {
    case BodyMode::Flight: return {y_[2], y_[3]};
    case BodyMode::Slide: return y_[1] * seg_.tangent(y_[0]);
    default: return {0, 0};
  }
}

double FinBody::x_velocity(const double* y) const {
  switch (mode_) {
    case BodyMode::Flight: return y[2];
    case BodyMode::Slide: return y[1] * seg_.tangent(y[0]).x();
    default: return 0.0;
  }
}

Eigen::Vector2d FinBody::impact(Eigen::Vector2d v, const Eigen::Vector2d& n) const {
  const double vn = v.dot(n);
  if (vn >= 0.0) return v;
  const Eigen::Vector2d t(n.y(), -n.x());
  const double vt = v.dot(t);
  // Sliding through the impact: normal impulse J (1 + e)|vn| / (n.W (n - sigma mu t)) with
  // W = M^-1, friction impulse -sigma mu J. With lambda = 1 the tangential velocity falls by
  // mu (1 + e)|vn|. The friction impulse stops the sliding but never reverses it.
  const double sigma = vt > 0.0 ? 1.0 : (vt < 0.0 ? -1.0 : 0.0);
  const double dw = 1.0 / lambda_ - 1.0;
  const double nwn = 1.0 + dw * t.x() * t.x(), nwt = dw * t.x() * t.y();
  const double twt = 1.0 + dw * t.y() * t.y();
  const double den = nwn - sigma * mu_ * nwt;
  const double b = mu_ * (1.0 + e_) * -vn;
  const double vt_slide = vt + (1.0 + e_) * -vn / den * nwt - sigma * b * (twt / den);
  const double vt_after = sigma * vt_slide > 0.0 ? vt_slide : 0.0;
  double vn_after = -e_ * vn;
  if (vn_after < v_eps_) vn_after = 0.0;  // rebound too small to fly: the body stays in contact
  return vn_after * n + vt_after * t;
}

void FinBody::enter_flight(const Eigen::Vector2d& p, const Eigen::Vector2d& v, double t) {
  mode_ = BodyMode::Flight;
  // Never start a flight below the path: round-off there would hide the next landing.
  y_[0] = p.x(); y_[1] = std::max(p.y(), path_.height(p.x())); y_[2] = v.x(); y_[3] = v.y();
  begin_phase(t);
}

void FinBody::enter_contact(const PathSegment& seg, double s, double u, double t) {
  const bool at_start = s <= 0.0, at_end = s >= seg.length;
  // At a valley corner with motion into it (or none), the corner decides.
  if (at_end && u >= 0.0 && path_.junction_after(seg) == Junction::ConcaveCorner)
    return enter_corner(seg.period, u * seg.tangent(s), t);
  if (at_start && u <= 0.0 && path_.junction_after(path_.previous(seg)) == Junction::ConcaveCorner)
    return enter_corner(seg.period, u * seg.tangent(s), t);
  const Eigen::Vector2d f = force(t);
  const double sigma = u > 0.0 ? 1.0 : (u < 0.0 ? -1.0 : 0.0);
  if (slide_normal(seg, s, u, loaded(f, q_at(u * seg.tangent(s).x())), sigma) < 0.0)
    return enter_flight(seg.position(s), u * seg.tangent(s), t);
  seg_ = seg;
  y_[0] = s; y_[1] = 0.0; y_[2] = 0.0; y_[3] = 0.0;
  if (std::abs(u) > v_eps_) {
    mode_ = BodyMode::Slide;
    sign_ = u > 0.0 ? 1.0 : -1.0;
    y_[1] = u;
  } else {
    const Eigen::Vector2d g = loaded(f, q_at(0.0));
    const double ft = g.dot(seg.tangent(s));
    const double n = static_normal(seg, s, g);
    if (std::abs(ft) <= mu_ * n + force_eps_) {
      mode_ = BodyMode::Stick;
    } else {
      return start_slide(seg, s, ft > 0.0 ? 1.0 : -1.0, t);
    }
  }
  begin_phase(t);
}

void FinBody::enter_corner(long k, Eigen::Vector2d v, double t) {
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

void FinBody::corner_at_rest(long k, double t) {
  const PathSegment steep = path_.segment(k, PathPiece::SteepLine);
  const PathSegment gentle = path_.segment(k, PathPiece::GentleLine);
  const Eigen::Vector2d f = loaded(force(t), q_at(0.0));
  const double ng = -f.dot(gentle.normal(0.0)), ns = -f.dot(steep.normal(0.0));
  const Eigen::Vector2d corner = gentle.position(0.0);
  if (-ng > 0.0 && -ns > 0.0) return enter_flight(corner, Eigen::Vector2d::Zero(), t);
  if (ng > 0.0 && f.dot(gentle.tangent(0.0)) > mu_ * ng + force_eps_)
    return start_slide(gentle, 0.0, 1.0, t);
  if (ns > 0.0 && -f.dot(steep.tangent(0.0)) > mu_ * ns + force_eps_)
    return start_slide(steep, steep.length, -1.0, t);
  mode_ = BodyMode::CornerStick;
  corner_period_ = k;
  y_[0] = y_[1] = y_[2] = y_[3] = 0.0;
  begin_phase(t);
}

void FinBody::start_slide(const PathSegment& seg, double s, double direction, double t) {
  seg_ = seg;
  // A start from rest needs a net push along `direction`; a marginal one (a tangency of the
  // friction limit, where the excess is round-off) stays at rest, so that the Coulomb term's
  // fixed sign can never point along the motion.
  const Eigen::Vector2d g = loaded(force(t), q_at(0.0));
  const double push = direction * (g.dot(seg.tangent(s)) -
                                   direction * mu_ * slide_normal(seg, s, 0.0, g, direction));
  if (push <= 0.5 * force_eps_) return rest_at(seg, s, t);
  mode_ = BodyMode::Slide;
  sign_ = direction;
  y_[0] = s; y_[1] = y_[2] = y_[3] = 0.0;
  begin_phase(t);
}

void FinBody::rest_at(const PathSegment& seg, double s, double t) {
  const bool at_corner =
      (s <= 1e-15 && path_.junction_after(path_.previous(seg)) == Junction::ConcaveCorner) ||
      (s >= seg.length - 1e-15 && path_.junction_after(seg) == Junction::ConcaveCorner);
  seg_ = seg;
  mode_ = at_corner ? BodyMode::CornerStick : BodyMode::Stick;
  corner_period_ = seg.period;
  y_[0] = at_corner ? 0.0 : s;
  y_[1] = y_[2] = y_[3] = 0.0;
  begin_phase(t);
}

void FinBody::impact_on_path(const PathSegment& seg, double s, Eigen::Vector2d v, double t) {
  const Eigen::Vector2d n = seg.normal(s);
  v = impact(v, n);
  if (v.dot(n) > 0.0) return enter_flight(seg.position(s), v, t);
  enter_contact(seg, s, v.dot(seg.tangent(s)), t);
}

void FinBody::begin_phase(double t) {
  phase_start_ = t;
  if (++events_ > max_events_)
    throw std::runtime_error("fin body: too many events (chattering contact) at t = " +
                             std::to_string(t) + " s");
}

void FinBody::rhs(double t, const double* y, double q, double* yd) const {
  switch (mode_) {
    case BodyMode::Flight: {
      const Eigen::Vector2d f = force(t);
      yd[0] = y[2]; yd[1] = y[3]; yd[2] = f.x() + q; yd[3] = f.y();
      return;
    }
    case BodyMode::Slide: {
      const Eigen::Vector2d g = loaded(force(t), q);
      const double n = std::max(slide_normal(seg_, y[0], y[1], g, sign_), 0.0);
      yd[0] = y[1];
      yd[1] = slide_acceleration(seg_, y[0], y[1], g, sign_, n);
      yd[2] = yd[3] = 0.0;
      return;
    }
    default: yd[0] = yd[1] = yd[2] = yd[3] = 0.0;
  }
}

int FinBody::root_count() const {
  switch (mode_) {
    case BodyMode::Flight: return 1;
    case BodyMode::Slide: return 4;
    default: return 3;
  }
}

std::vector<int> FinBody::root_directions() const {
  switch (mode_) {
    case BodyMode::Flight: return {-1};
    case BodyMode::Slide: return {sign_ > 0.0 ? -1 : 1, -1, -1, 1};
    case BodyMode::Stick: return {1, 1, -1};
    case BodyMode::CornerStick: return {1, 1, 1};
  }
  return {};
}

double FinBody::max_step() const { return at_rest() ? stick_max_step_ : 0.0; }

void FinBody::roots(double t, const double* y, double q, double* g) const {
  switch (mode_) {
    case BodyMode::Flight: g[0] = y[1] - path_.height(y[0]) + landing_gap_; return;
    case BodyMode::Slide:
      g[0] = y[1];
      g[1] = slide_normal(seg_, y[0], y[1], loaded(force(t), q), sign_);
      g[2] = y[0];
      g[3] = y[0] - seg_.length;
      return;
    case BodyMode::Stick: {
      const Eigen::Vector2d f = loaded(force(t), q);
      const double n = static_normal(seg_, y[0], f);
      const double ft = f.dot(seg_.tangent(y[0]));
      g[0] = ft - mu_ * n - force_eps_;
      g[1] = -ft - mu_ * n - force_eps_;
      g[2] = n;
      return;
    }
    case BodyMode::CornerStick: {
      const PathSegment st = path_.segment(corner_period_, PathPiece::SteepLine);
      const PathSegment ge = path_.segment(corner_period_, PathPiece::GentleLine);
      const Eigen::Vector2d f = loaded(force(t), q);
      const double ng = -f.dot(ge.normal(0.0)), ns = -f.dot(st.normal(0.0));
      g[0] = f.dot(ge.tangent(0.0)) - mu_ * ng - force_eps_;
      g[1] = -f.dot(st.tangent(0.0)) - mu_ * ns - force_eps_;
      g[2] = std::min(-ng, -ns);
      return;
    }
  }
}

void FinBody::reach_segment_end(double t, bool forward) {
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

void FinBody::handle_roots(double t, const std::vector<int>& r, const External& q) {
  external_ = q;
  switch (mode_) {
    case BodyMode::Flight: {
      const Eigen::Vector2d p(y_[0], y_[1]), v(y_[2], y_[3]);
      const PathSegment seg = path_.segment_at(p.x());
      const double s = seg.project(p);
      // Only a descent onto the floor is a landing; a grazing exit is ignored.
      if (v.dot(seg.normal(s)) < 0.0) impact_on_path(seg, s, v, t);
      else enter_flight(p, v, t);
      break;
    }
    case BodyMode::Slide: {
      if (r[3] != 0 && y_[1] > 0.0) reach_segment_end(t, true);
      else if (r[2] != 0 && y_[1] < 0.0) reach_segment_end(t, false);
      else if (r[1] != 0) enter_flight(seg_.position(y_[0]), velocity(), t);
      else if (r[0] != 0) {
        // A slide that stops the instant it starts was a marginal slip below the integrator's
        // resolution (a tangency of the friction limit): the body stays at rest.
        if (t - phase_start_ <= 1e-9 * drive_.period_s()) rest_at(seg_, y_[0], t);
        else enter_contact(seg_, y_[0], 0.0, t);
      } else {
        enter_contact(seg_, y_[0], y_[1], t);
      }
      break;
    }
    case BodyMode::Stick:
      // The root that fired decides: re-testing the friction limit at the root would read
      // round-off and could keep the body stuck past its slip point.
      if (r[2] != 0) enter_flight(seg_.position(y_[0]), Eigen::Vector2d::Zero(), t);
      else if (r[0] > 0) start_slide(seg_, y_[0], 1.0, t);
      else if (r[1] > 0) start_slide(seg_, y_[0], -1.0, t);
      else enter_contact(seg_, y_[0], 0.0, t);
      break;
    case BodyMode::CornerStick: {
      const PathSegment gentle = path_.segment(corner_period_, PathPiece::GentleLine);
      const PathSegment steep = path_.segment(corner_period_, PathPiece::SteepLine);
      if (r[2] > 0) enter_flight(gentle.position(0.0), Eigen::Vector2d::Zero(), t);
      else if (r[0] > 0) start_slide(gentle, 0.0, 1.0, t);
      else if (r[1] > 0) start_slide(steep, steep.length, -1.0, t);
      else corner_at_rest(corner_period_, t);
      break;
    }
  }
  external_ = nullptr;
}

}  // namespace vibcon
