// Jacobian, covariance, goodness of fit and leave-one-out error of a fit.
#include "calibrate/uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vibcon::calibrate {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::vector<double> residuals_at(const FitProblem& p, const std::vector<double>& u, int threads) {
  const auto preds = predict_points(*p.model, p.space.values(u), p.points, p.predict, threads);
  return residuals(p.points, preds, p.objective);
}

// d r / d value (physical units), central differences in unit coordinates inside the box.
Eigen::MatrixXd jacobian(const FitProblem& p, const FitResult& r, int threads) {
  const size_t m = r.residuals.size(), n = r.u.size();
  Eigen::MatrixXd J(m, n);
  const double h = 1e-3;
  for (size_t k = 0; k < n; ++k) {
    std::vector<double> up = r.u, down = r.u;
    up[k] = std::min(1.0, r.u[k] + h);
    down[k] = std::max(0.0, r.u[k] - h);
    const auto rp = residuals_at(p, up, threads), rm = residuals_at(p, down, threads);
    const double dvalue = p.space.to_value(k, up[k]) - p.space.to_value(k, down[k]);
    for (size_t i = 0; i < m; ++i) J(i, k) = (rp[i] - rm[i]) / dvalue;
  }
  return J;
}

// The parameters the data identify: J's kept columns and (J^T J)^-1 over them.
struct Identified {
  std::vector<Eigen::Index> kept;
  Eigen::MatrixXd Jk, inv;
};

// The identifiable subset: drop, one at a time, the parameter that dominates the flattest
// direction of the column-normalised J^T J until the rest is well conditioned, so one
// parameter the data do not see (a locked chain's friction, a bound) leaves the others'
// standard errors intact.
Identified identifiable_subset(const Eigen::MatrixXd& J, size_t n) {
  Identified id;
  std::vector<Eigen::Index>& kept = id.kept;
  for (size_t a = 0; a < n; ++a)
    if (J.col(a).norm() > 0.0) kept.push_back(static_cast<Eigen::Index>(a));
  while (!kept.empty()) {
    id.Jk.resize(J.rows(), static_cast<Eigen::Index>(kept.size()));
    for (size_t c = 0; c < kept.size(); ++c) id.Jk.col(c) = J.col(kept[c]);
    const Eigen::VectorXd scale = id.Jk.colwise().norm().transpose();
    const Eigen::MatrixXd Jn = id.Jk * scale.cwiseInverse().asDiagonal();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Jn.transpose() * Jn);
    if (eig.eigenvalues().minCoeff() > 1e-10 * eig.eigenvalues().maxCoeff()) {
      id.inv = (id.Jk.transpose() * id.Jk).inverse();
      break;
    }
    Eigen::Index worst = 0;
    eig.eigenvectors().col(0).cwiseAbs().maxCoeff(&worst);
    kept.erase(kept.begin() + worst);
  }
  return id;
}

// Estimates with standard errors, and correlations, of the identified parameters; the others
// are named unidentifiable and get NaN.
void report_estimates(const FitProblem& p, const FitResult& r, const Identified& id, FitReport& rep) {
  const size_t n = r.u.size();
  const std::vector<Eigen::Index>& kept = id.kept;
  Eigen::MatrixXd cov = Eigen::MatrixXd::Constant(n, n, nan);
  for (size_t a = 0; a < kept.size(); ++a)
    for (size_t b = 0; b < kept.size(); ++b)
      cov(kept[a], kept[b]) = rep.residual_variance * id.inv(a, b);
  rep.correlation = Eigen::MatrixXd::Constant(n, n, nan);
  for (size_t a = 0; a < n; ++a) {
    const FreeSpec& f = p.space.free[a];
    const bool identified = std::find(kept.begin(), kept.end(), a) != kept.end();
    if (!identified) rep.unidentifiable.push_back(f.name);
    const double se = identified ? std::sqrt(cov(a, a)) : nan;
    rep.estimates.push_back({f.name, f.unit, r.values.at(f.name), se, f.lower, f.upper,
                             r.u[a] < 1e-3 || r.u[a] > 1.0 - 1e-3});
    for (size_t b = 0; b < n; ++b)
      if (identified && std::isfinite(cov(b, b)))
        rep.correlation(a, b) = cov(a, b) / std::sqrt(cov(a, a) * cov(b, b));
  }
}

// Hat-matrix diagonal for the PRESS leave-one-out errors.
Eigen::VectorXd hat_diagonal(const Eigen::MatrixXd& J, const Identified& id) {
  Eigen::VectorXd hat = Eigen::VectorXd::Constant(J.rows(), nan);
  if (!id.kept.empty())
    for (Eigen::Index i = 0; i < J.rows(); ++i) hat(i) = id.Jk.row(i) * id.inv * id.Jk.row(i).transpose();
  return hat;
}

// The weighted mean of the observed velocities, the reference of R^2.
double weighted_mean_velocity(const FitProblem& p) {
  double wsum = 0.0, wmean = 0.0;
  for (size_t i = 0; i < p.points.size(); ++i) {
    const DataPoint& d = p.points[i];
    if (!d.velocity_m_s) continue;
    const double w = point_weight(d, p.objective) / std::pow(velocity_sigma(d, p.objective), 2);
    wsum += w;
    wmean += w * *d.velocity_m_s;
  }
  if (wsum > 0.0) wmean /= wsum;
  return wmean;
}

// One row per point (observed and model v_c, leave-one-out error, state agreement) and the
// goodness of fit over them: R^2, RMS and leave-one-out RMS errors.
void report_points(const FitProblem& p, const FitResult& r, const Eigen::VectorXd& hat, FitReport& rep) {
  const double wmean = weighted_mean_velocity(p);
  double ss_res = 0.0, ss_tot = 0.0, sq = 0.0, loo_sq = 0.0;
  int loo_count = 0;
  for (size_t i = 0, slot = 0; i < p.points.size(); ++i) {
    const DataPoint& d = p.points[i];
    PointRow row{d.id, d.source, d.velocity_m_s.has_value(), nan, nan,
                 r.predictions[i].conveying_velocity_m_s, nan, !d.allowed_states.empty(),
                 d.allowed_states, classify_flow(r.predictions[i].conveying_velocity_m_s), true};
    if (d.velocity_m_s) {
      row.observed_m_s = *d.velocity_m_s;
      row.sigma_m_s = velocity_sigma(d, p.objective);
      const double e = row.model_m_s - row.observed_m_s;
      const double w = point_weight(d, p.objective) / std::pow(row.sigma_m_s, 2);
      ss_res += w * e * e;
      ss_tot += w * std::pow(row.observed_m_s - wmean, 2);
      sq += e * e;
      const double h = hat(static_cast<Eigen::Index>(slot));
      if (std::isfinite(h) && h < 1.0 - 1e-9 && point_weight(d, p.objective) > 0.0) {
        row.loo_error_m_s = e / (1.0 - h);
        loo_sq += row.loo_error_m_s * row.loo_error_m_s;
        ++loo_count;
      }
      ++slot;
    }
    if (row.has_state) {
      row.state_ok = state_agrees(d, row.model_m_s);
      rep.states_agreeing += row.state_ok ? 1 : 0;
      ++slot;
    }
    rep.rows.push_back(row);
  }
  rep.r_squared = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : nan;
  rep.rms_error_m_s = rep.velocity_residuals ? std::sqrt(sq / rep.velocity_residuals) : nan;
  rep.loo_rms_error_m_s = loo_count ? std::sqrt(loo_sq / loo_count) : nan;
}

}  // namespace

FitReport analyse_fit(const FitProblem& p, const FitResult& r, const FitSettings& settings) {
  FitReport rep;
  const auto slots = residual_layout(p.points);
  for (const auto& s : slots) (s.kind == ResidualKind::Velocity ? rep.velocity_residuals : rep.state_residuals)++;
  const size_t n = r.u.size();
  const Eigen::MatrixXd J = jacobian(p, r, settings.threads);

  // Degrees of freedom from the velocity residuals: a satisfied state residual carries no
  // information about the parameters' scatter.
  const int dof = rep.velocity_residuals - static_cast<int>(n);
  rep.residual_variance = dof > 0 ? r.cost / dof : nan;

  const Identified id = identifiable_subset(J, n);
  report_estimates(p, r, id, rep);
  report_points(p, r, hat_diagonal(J, id), rep);
  return rep;
}

}  // namespace vibcon::calibrate
