// Offset-curve geometry of a sphere on the sawtooth floor.
#include "models/contact_path.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "core/input_error.hpp"

namespace vibcon {

namespace {
constexpr double smooth_piece_m = 1e-3;  // the smooth floor is cut into 1 mm pieces
}

Eigen::Vector2d PathSegment::position(double s) const {
  if (!is_arc) return origin + s * direction;
  const double a = start_angle - s / radius;
  return origin + radius * Eigen::Vector2d(std::cos(a), std::sin(a));
}

Eigen::Vector2d PathSegment::tangent(double s) const {
  if (!is_arc) return direction;
  const double a = start_angle - s / radius;
  return {std::sin(a), -std::cos(a)};
}

Eigen::Vector2d PathSegment::normal(double s) const {
  if (!is_arc) return {-direction.y(), direction.x()};
  const double a = start_angle - s / radius;
  return {std::cos(a), std::sin(a)};
}

double PathSegment::project(const Eigen::Vector2d& p) const {
  double s;
  if (!is_arc) {
    s = (p - origin).dot(direction);
  } else {
    const Eigen::Vector2d d = p - origin;
    s = (start_angle - std::atan2(d.y(), d.x())) * radius;
  }
  return std::clamp(s, 0.0, length);
}

ContactPath::ContactPath(const FinProfile& profile, double radius_m)
    : profile_(profile), radius_(radius_m) {
  require_non_negative("bed.particle_diameter_mm", 2e3 * radius_m);
  if (profile_.is_smooth()) return;
  const double a = alpha_ = std::atan(profile_.tan_alpha());
  const double b = beta_ = std::atan(profile_.tan_beta());
  const Eigen::Vector2d n_steep = n_steep_ = {std::sin(a), std::cos(a)};
  const Eigen::Vector2d n_gentle = n_gentle_ = {-std::sin(b), std::cos(b)};
  // Valley corner: n_steep . (p - tip) = r and n_gentle . (p - valley) = r, tip at the origin.
  const Eigen::Vector2d valley(profile_.steep_run_m(), -profile_.height_m());
  Eigen::Matrix2d m;
  m << n_steep.transpose(), n_gentle.transpose();
  corner_offset_ = m.inverse() * Eigen::Vector2d(radius_, radius_ + n_gentle.dot(valley));
  arc_half_after_ = radius_ * std::sin(a);
  arc_half_before_ = radius_ * std::sin(b);
  const bool fits = corner_offset_.x() > arc_half_after_ &&
                    corner_offset_.x() < profile_.pitch_m() - arc_half_before_;
  if (!fits)
    throw_bad_field("bed.particle_diameter_mm", 2e3 * radius_,
                    "is too large to sit in a fin valley of these fins");
}

double ContactPath::period_length() const {
  return profile_.is_smooth() ? smooth_piece_m : profile_.pitch_m();
}

double ContactPath::period_start(long k) const {
  return static_cast<double>(k) * period_length() - arc_half_before_;
}

PathSegment ContactPath::segment(long k, PathPiece piece) const {
  PathSegment s{};
  s.period = k;
  s.piece = piece;
  if (profile_.is_smooth()) {
    s.piece = PathPiece::GentleLine;
    s.is_arc = false;
    s.origin = {static_cast<double>(k) * smooth_piece_m, radius_};
    s.direction = {1.0, 0.0};
    s.length = smooth_piece_m;
    s.x_begin = s.origin.x();
    s.x_end = s.x_begin + smooth_piece_m;
    return s;
  }
  const double a = alpha_, b = beta_;
  const Eigen::Vector2d tip(profile_.tip_x_m(k), profile_.height_m());
  const Eigen::Vector2d next_tip(profile_.tip_x_m(k + 1), profile_.height_m());
  const Eigen::Vector2d& n_steep = n_steep_;
  const Eigen::Vector2d& n_gentle = n_gentle_;
  const Eigen::Vector2d corner = tip + corner_offset_;
  auto line = [&](const Eigen::Vector2d& p0, const Eigen::Vector2d& p1) {
    s.is_arc = false;
    s.origin = p0;
    s.direction = (p1 - p0).normalized();
    s.length = (p1 - p0).norm();
    s.x_begin = p0.x();
    s.x_end = p1.x();
  };
  switch (piece) {
    case PathPiece::TipArc:
      s.is_arc = true;
      s.origin = tip;
      s.radius = radius_;
      s.start_angle = 0.5 * M_PI + b;
      s.length = radius_ * (a + b);
      s.x_begin = tip.x() - arc_half_before_;
      s.x_end = tip.x() + arc_half_after_;
      break;
    case PathPiece::SteepLine: line(tip + radius_ * n_steep, corner); break;
    case PathPiece::GentleLine: line(corner, next_tip + radius_ * n_gentle); break;
  }
  return s;
}

PathSegment ContactPath::segment_at(double x) const {
  const long k = static_cast<long>(std::floor((x + arc_half_before_) / period_length()));
  if (profile_.is_smooth()) return segment(k, PathPiece::GentleLine);
  for (PathPiece p : {PathPiece::TipArc, PathPiece::SteepLine, PathPiece::GentleLine}) {
    if (p == PathPiece::TipArc && !has_arcs()) continue;
    const PathSegment s = segment(k, p);
    if (x < s.x_end) return s;
  }
  return segment(k, PathPiece::GentleLine);
}

PathSegment ContactPath::next(const PathSegment& s) const {
  if (profile_.is_smooth()) return segment(s.period + 1, PathPiece::GentleLine);
  switch (s.piece) {
    case PathPiece::TipArc: return segment(s.period, PathPiece::SteepLine);
    case PathPiece::SteepLine: return segment(s.period, PathPiece::GentleLine);
    case PathPiece::GentleLine:
      return has_arcs() ? segment(s.period + 1, PathPiece::TipArc)
                        : segment(s.period + 1, PathPiece::SteepLine);
  }
  return s;
}

PathSegment ContactPath::previous(const PathSegment& s) const {
  if (profile_.is_smooth()) return segment(s.period - 1, PathPiece::GentleLine);
  switch (s.piece) {
    case PathPiece::TipArc: return segment(s.period - 1, PathPiece::GentleLine);
    case PathPiece::SteepLine:
      return has_arcs() ? segment(s.period, PathPiece::TipArc)
                        : segment(s.period - 1, PathPiece::GentleLine);
    case PathPiece::GentleLine: return segment(s.period, PathPiece::SteepLine);
  }
  return s;
}

Junction ContactPath::junction_after(const PathSegment& s) const {
  if (profile_.is_smooth()) return Junction::Smooth;
  switch (s.piece) {
    case PathPiece::TipArc: return Junction::Smooth;
    case PathPiece::SteepLine: return Junction::ConcaveCorner;
    case PathPiece::GentleLine: return has_arcs() ? Junction::Smooth : Junction::ConvexKink;
  }
  return Junction::Smooth;
}

double ContactPath::height(double x) const {
  const PathSegment s = segment_at(x);
  if (!s.is_arc) return s.origin.y() + (x - s.origin.x()) * s.direction.y() / s.direction.x();
  const double dx = x - s.origin.x();
  return s.origin.y() + std::sqrt(std::max(0.0, s.radius * s.radius - dx * dx));
}

}  // namespace vibcon
