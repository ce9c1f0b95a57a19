// The finned (sawtooth) trough floor: the one description of the floor geometry that the
// reduced models, the DEM walls and every exported mesh use.
//
// Trough frame: x along the floor (+x uphill, toward the discharge end), z normal to it.
// Walking +x from a fin tip (x = k * pitch, z = h_F) the floor drops down the steep face
// (slope -tan alpha) into a valley (z = 0) and rises along the gentle face (slope tan beta) to
// the next tip. So a particle in a valley has the steep face behind it (-x side): when the
// trough moves +x that face pushes it, when the trough moves -x it may slide up the gentle face
// and over the next tip. A smooth floor is the same type with no fins (z = 0 everywhere).
#pragma once
#include <Eigen/Core>
#include <vector>

namespace vibcon {

enum class FaceKind { Steep, Gentle, Flat };

const char* face_kind_name(FaceKind kind);

// One straight piece of the floor in the trough frame.
struct Face {
  FaceKind kind;
  Eigen::Vector2d begin;    // end point with the smaller x
  Eigen::Vector2d end;      // end point with the larger x
  Eigen::Vector2d tangent;  // unit vector from begin to end (x component > 0)
  Eigen::Vector2d normal;   // unit normal pointing out of the floor (z component > 0)
};

// Nearest point of the floor surface to a point above or near it, for contact detection.
struct FloorPoint {
  Eigen::Vector2d point;   // closest point on the floor surface
  Eigen::Vector2d normal;  // unit vector from the floor point toward the query point
  double distance;         // signed: > 0 above the floor, < 0 below
  bool on_edge;            // the closest point is a fin tip or valley corner, not a face interior
};

class FinProfile {
 public:
  // A floor with no fins.
  static FinProfile smooth();
  // tan_alpha: steep face slope, tan_beta: gentle face slope, height_m: fin height h_F.
  static FinProfile sawtooth(double tan_alpha, double tan_beta, double height_m);

  bool is_smooth() const { return smooth_; }
  double tan_alpha() const { return tan_alpha_; }
  double tan_beta() const { return tan_beta_; }
  double height_m() const { return height_m_; }
  // Fin pitch h_F (1/tan alpha + 1/tan beta); 0 for a smooth floor.
  double pitch_m() const { return pitch_m_; }
  double steep_run_m() const { return smooth_ ? 0.0 : height_m_ / tan_alpha_; }
  double gentle_run_m() const { return smooth_ ? 0.0 : height_m_ / tan_beta_; }

  // Index k of the period [k p, (k+1) p) that holds x; 0 for a smooth floor.
  long period_index(double x_m) const;
  double tip_x_m(long k) const { return static_cast<double>(k) * pitch_m_; }
  double valley_x_m(long k) const { return tip_x_m(k) + steep_run_m(); }

  // Floor height z(x).
  double floor_height_m(double x_m) const;
  // The face that holds x (the steep face of period k on [k p, valley), then the gentle one).
  Face face_at(double x_m) const;
  // Both faces of period k, steep first; a single flat face for a smooth floor.
  std::vector<Face> faces_of_period(long k) const;

  // Exact nearest point of the floor (faces, fin-tip and valley edges) to a point; searches
  // the neighbouring periods so a query near a tip sees both sides of it.
  FloorPoint nearest_point(const Eigen::Vector2d& query) const;

  // Vertices of the floor polyline covering [x_begin, x_end] (tips and valleys inside, plus
  // both ends), for meshes and plots.
  std::vector<Eigen::Vector2d> polyline(double x_begin_m, double x_end_m) const;

 private:
  FinProfile() = default;
  bool smooth_ = true;
  double tan_alpha_ = 0.0;
  double tan_beta_ = 0.0;
  double height_m_ = 0.0;
  double pitch_m_ = 0.0;
};

}  // namespace vibcon
