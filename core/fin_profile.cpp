// Geometry of the sawtooth floor: faces, heights, nearest points.
#include "core/fin_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/input_error.hpp"

namespace vibcon {

const char* face_kind_name(FaceKind kind) {
  switch (kind) {
    case FaceKind::Steep: return "steep";
    case FaceKind::Gentle: return "gentle";
    case FaceKind::Flat: return "flat";
  }
  return "unknown";
}

FinProfile FinProfile::smooth() { return FinProfile(); }

FinProfile FinProfile::sawtooth(double tan_alpha, double tan_beta, double height_m) {
  // Faces from 0.6 to 89.4 deg and fins up to 50 mm: flatter or steeper faces are a smooth
  // floor or a wall, and no model resolves a face a millionth of its height long.
  require_in_closed("fins.tan_alpha", tan_alpha, 0.01, 100.0);
  require_in_closed("fins.tan_beta", tan_beta, 0.01, 100.0);
  require_positive("fins.height_mm", height_m * 1e3);
  require_in_closed("fins.height_mm", height_m * 1e3, 0.0, 50.0);
  FinProfile p;
  p.smooth_ = false;
  p.tan_alpha_ = tan_alpha;
  p.tan_beta_ = tan_beta;
  p.height_m_ = height_m;
  p.pitch_m_ = height_m * (1.0 / tan_alpha + 1.0 / tan_beta);
  return p;
}

long FinProfile::period_index(double x_m) const {
  if (smooth_) return 0;
  return static_cast<long>(std::floor(x_m / pitch_m_));
}

double FinProfile::floor_height_m(double x_m) const {
  if (smooth_) return 0.0;
  const double local = x_m - tip_x_m(period_index(x_m));
  const double steep = steep_run_m();
  if (local < steep) return height_m_ - local * tan_alpha_;
  return (local - steep) * tan_beta_;
}

namespace {
Face make_face(FaceKind kind, Eigen::Vector2d a, Eigen::Vector2d b) {
  Face f{kind, a, b, (b - a).normalized(), Eigen::Vector2d::Zero()};
  f.normal = Eigen::Vector2d(-f.tangent.y(), f.tangent.x());
  return f;
}
}  // namespace

std::vector<Face> FinProfile::faces_of_period(long k) const {
  if (smooth_) {
    const double big = 1e3;  // a kilometre: longer than any trough
    return {make_face(FaceKind::Flat, {-big, 0.0}, {big, 0.0})};
  }
  const Eigen::Vector2d tip(tip_x_m(k), height_m_);
  const Eigen::Vector2d valley(valley_x_m(k), 0.0);
  const Eigen::Vector2d next_tip(tip_x_m(k + 1), height_m_);
  return {make_face(FaceKind::Steep, tip, valley), make_face(FaceKind::Gentle, valley, next_tip)};
}

Face FinProfile::face_at(double x_m) const {
  const auto faces = faces_of_period(period_index(x_m));
  if (smooth_ || x_m < faces[0].end.x()) return faces[0];
  return faces[1];
}

FloorPoint FinProfile::nearest_point(const Eigen::Vector2d& query) const {
  FloorPoint best{query, Eigen::Vector2d::UnitY(), std::numeric_limits<double>::infinity(), false};
  if (smooth_) {
    best.point = Eigen::Vector2d(query.x(), 0.0);
    best.distance = query.y();
    return best;
  }
  const long k0 = period_index(query.x());
  double best_sq = std::numeric_limits<double>::infinity();
  for (long k = k0 - 1; k <= k0 + 1; ++k) {
    for (const Face& f : faces_of_period(k)) {
      const double len = (f.end - f.begin).norm();
      const double s = std::clamp((query - f.begin).dot(f.tangent), 0.0, len);
      const Eigen::Vector2d p = f.begin + s * f.tangent;
      const double d_sq = (query - p).squaredNorm();
      if (d_sq < best_sq) {
        best_sq = d_sq;
        best.point = p;
        best.on_edge = (s <= 0.0 || s >= len);
        // Interior points use the face normal; edge points the direction to the query.
        best.normal = best.on_edge && d_sq > 0.0 ? Eigen::Vector2d((query - p).normalized())
                                                 : f.normal;
      }
    }
  }
  const bool below = query.y() < floor_height_m(query.x());
  best.distance = below ? -std::sqrt(best_sq) : std::sqrt(best_sq);
  if (below && best.on_edge) best.normal = -best.normal;
  return best;
}

std::vector<Eigen::Vector2d> FinProfile::polyline(double x_begin_m, double x_end_m) const {
  std::vector<Eigen::Vector2d> pts;
  pts.emplace_back(x_begin_m, floor_height_m(x_begin_m));
  if (!smooth_) {
    for (long k = period_index(x_begin_m); tip_x_m(k) < x_end_m; ++k) {
      for (double x : {tip_x_m(k), valley_x_m(k)}) {
        if (x > x_begin_m && x < x_end_m) pts.emplace_back(x, floor_height_m(x));
      }
    }
  }
  pts.emplace_back(x_end_m, floor_height_m(x_end_m));
  return pts;
}

}  // namespace vibcon
