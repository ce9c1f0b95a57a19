// The body on the fin contact path as a hybrid system, without an integrator: its modes (flight,
// slide, stick on a face, stuck in a valley corner), the right-hand side and root functions of
// each, and what every event does (impacts, slip start and stop, lift-off, segment ends). The
// single-body model drives it alone; the layered model drives it as its bottom layer, with the
// layers above pushing it along x through their chains (an external force q per unit mass) and
// riding on it normally (so its normal inertia and its weight are those of the whole bed, while
// its tangential inertia is its own: the normal mass ratio lambda = N layers). With q = 0 and
// lambda = 1 it is the classical single body, computed by the same expressions.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/scenario.hpp"
#include "models/contact_path.hpp"
#include "models/model.hpp"

namespace vibcon {

struct BodyContact;

enum class BodyMode { Flight = 0, Slide = 1, Stick = 2, CornerStick = 3 };

class FinBody {
 public:
  static constexpr int state_size = 4;
  // External force along x per unit mass at an event, as a function of the body's x velocity
  // (the chains above damp the relative motion); empty: none.
  using External = std::function<double(double x_velocity)>;

  FinBody(const Scenario& s, const BodyContact& c, const PredictOptions& o,
          double normal_mass_ratio = 1.0);

  // Starts at rest in the valley corner of fin period 0.
  void start_at_rest(const External& q = {});

  // The current phase, for the integrator. q: external force along x per unit mass.
  void rhs(double t, const double* y, double q, double* yd) const;
  int root_count() const;
  void roots(double t, const double* y, double q, double* g) const;
  std::vector<int> root_directions() const;
  double max_step() const;  // 0: the integrator's default bound

  // After a root: decides the next phase; the state and mode change, a new phase begins.
  void handle_roots(double t, const std::vector<int>& fired, const External& q = {});

  double* state() { return y_; }
  const double* state() const { return y_; }
  BodyMode mode() const { return mode_; }
  PathPiece piece() const { return seg_.piece; }
  double phase_start() const { return phase_start_; }
  long events() const { return events_; }
  bool at_rest() const { return mode_ == BodyMode::Stick || mode_ == BodyMode::CornerStick; }
  Eigen::Vector2d position() const;
  Eigen::Vector2d velocity() const;
  // Velocity along x from a state vector of the current phase (the chains' damping needs it
  // inside the right-hand side).
  double x_velocity(const double* y) const;
  const ContactPath& path() const { return path_; }

 private:
  Eigen::Vector2d force(double t) const {
    return {gx_ - drive_.x_acceleration(t), gz_ - drive_.z_acceleration(t)};
  }
  // The applied force per unit tangential mass with the normal inertia of the bed folded in:
  // G = (F_x + q, lambda F_z). At rest the floor must supply exactly -G.
  Eigen::Vector2d loaded(const Eigen::Vector2d& f, double q) const {
    return {f.x() + q, lambda_ * f.y()};
  }
  // Normal force and tangential acceleration while sliding (direction sigma) at speed u, for
  // the mass matrix diag(1, lambda); for lambda = 1 they reduce to N = -G.n - kappa u^2 and
  // u' = G.t - sigma mu N, computed by the same operations.
  double slide_normal(const PathSegment& seg, double s, double u, const Eigen::Vector2d& g,
                      double sigma) const;
  double slide_acceleration(const PathSegment& seg, double s, double u, const Eigen::Vector2d& g,
                            double sigma, double normal) const;
  double static_normal(const PathSegment& seg, double s, const Eigen::Vector2d& g) const {
    return -g.dot(seg.normal(s));
  }
  double q_at(double vx) const { return external_ ? external_(vx) : 0.0; }

  void enter_flight(const Eigen::Vector2d& p, const Eigen::Vector2d& v, double t);
  void enter_contact(const PathSegment& seg, double s, double u, double t);
  void enter_corner(long period, Eigen::Vector2d v, double t);
  void corner_at_rest(long period, double t);
  void start_slide(const PathSegment& seg, double s, double direction, double t);
  void rest_at(const PathSegment& seg, double s, double t);
  void begin_phase(double t);
  void impact_on_path(const PathSegment& seg, double s, Eigen::Vector2d v, double t);
  Eigen::Vector2d impact(Eigen::Vector2d v, const Eigen::Vector2d& n) const;
  void reach_segment_end(double t, bool forward);

  const Drive& drive_;
  ContactPath path_;
  double mu_, e_;
  double lambda_;
  long max_events_;
  double gx_, gz_;
  double v_scale_, v_eps_;
  // Friction demand within this of the limit counts as holding: at a located stick/slip root
  // the excess is round-off, and deciding on its sign would switch back and forth forever.
  double force_eps_;
  // The landing root fires this far below the contact path, so that a flight that starts on the
  // path (after a lift-off or a rebound, up to round-off below it) starts with a positive gap.
  double landing_gap_;
  double stick_max_step_;
  External external_;  // during an event only

  BodyMode mode_ = BodyMode::CornerStick;
  PathSegment seg_{};
  long corner_period_ = 0;
  double sign_ = 0.0;  // sliding direction
  double y_[4] = {0, 0, 0, 0};
  double phase_start_ = 0.0;
  long events_ = 0;
};

}  // namespace vibcon
