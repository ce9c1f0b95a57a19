// The path of a sphere's centre resting on the fin profile: the floor offset by the radius r.
// Per fin period, walking +x: an arc of radius r around the fin tip, the offset steep face down
// to the valley corner (where both offset faces meet), the offset gentle face up to the next
// tip's arc. For a point mass (r = 0) the arcs vanish and the tips are convex kinks. A smooth
// floor is a line at z = r, cut into unit pieces so that every floor has the same structure.
// Derived from core's FinProfile, so the single body and the DEM share one geometry.
#pragma once
#include <Eigen/Core>

#include "core/fin_profile.hpp"

namespace vibcon {

enum class PathPiece { TipArc = 0, SteepLine = 1, GentleLine = 2 };

struct PathSegment {
  long period;
  PathPiece piece;
  bool is_arc;
  double length;          // arc length of the segment
  // Line: start point and unit tangent (+x). Arc: centre, radius, start angle (decreasing +x).
  Eigen::Vector2d origin;
  Eigen::Vector2d direction;
  double radius = 0.0;
  double start_angle = 0.0;
  double x_begin, x_end;  // x range covered by the segment

  Eigen::Vector2d position(double s) const;
  Eigen::Vector2d tangent(double s) const;  // unit, pointing toward +x along the path
  Eigen::Vector2d normal(double s) const;   // unit, pointing out of the floor
  double curvature() const { return is_arc ? 1.0 / radius : 0.0; }
  // Arc-length coordinate of the point of this segment closest to p.
  double project(const Eigen::Vector2d& p) const;
};

// What lies where two consecutive segments meet (walking +x).
enum class Junction { Smooth, ConcaveCorner, ConvexKink };

class ContactPath {
 public:
  // Throws InputError when the sphere is too large for the fins.
  ContactPath(const FinProfile& profile, double radius_m);

  const FinProfile& profile() const { return profile_; }
  double radius() const { return radius_; }

  PathSegment segment(long period, PathPiece piece) const;
  PathSegment segment_at(double x) const;
  PathSegment next(const PathSegment& s) const;
  PathSegment previous(const PathSegment& s) const;
  // The junction at the +x end of `s`.
  Junction junction_after(const PathSegment& s) const;
  // Height of the centre of a sphere resting on the floor at abscissa x.
  double height(double x) const;

 private:
  bool has_arcs() const { return radius_ > 0.0 && !profile_.is_smooth(); }
  double period_length() const;
  double period_start(long k) const;
  FinProfile profile_;
  double radius_;
  // Face angles and outward normals, computed once: segment() runs inside every root function.
  double alpha_ = 0.0, beta_ = 0.0;
  Eigen::Vector2d n_steep_ = Eigen::Vector2d::Zero(), n_gentle_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d corner_offset_;  // valley corner of the offset path, relative to the tip
  double arc_half_before_ = 0.0;   // x extent of the tip arc before / after the tip
  double arc_half_after_ = 0.0;
};

}  // namespace vibcon
