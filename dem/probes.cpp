// Time-series samples and per-period conveying velocity.
#include "dem/probes.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numeric>

#include "core/text_file.hpp"
#include "dem/binary_io.hpp"
#include "dem/system.hpp"

namespace vibcon::dem {

const std::array<const char*, Sample::columns>& sample_column_names() {
  static const std::array<const char*, Sample::columns> names = {
      "t_s",            "trough_x_m",        "trough_v_m_s",       "v_p_m_s",
      "v_c_period_m_s", "v_c_running_m_s",   "f_px_n",             "kinetic_energy_j",
      "discharged_mass_kg", "v_p_bottom_m_s", "v_p_middle_m_s",    "v_p_top_m_s",
      "particles",      "contacts"};
  return names;
}

void write_timeseries_csv(const std::filesystem::path& path, const std::vector<Sample>& rows) {
  AtomicFile f(path);
  auto& out = f.stream();
  const auto& names = sample_column_names();
  for (int c = 0; c < Sample::columns; ++c) out << (c ? "," : "") << names[c];
  out << '\n' << std::setprecision(17);
  for (const Sample& s : rows) {
    for (int c = 0; c < Sample::columns; ++c) out << (c ? "," : "") << s.v[c];
    out << '\n';
  }
  f.commit();
}

Probes::Probes(std::size_t initial_count, double period_s, int transient_periods)
    : period_s_(period_s), transient_(transient_periods), start_x_(initial_count, 0.0) {}

double Probes::time_of(const DemSystem& sys) { return sys.time(); }

void Probes::mark(const DemSystem& sys) {
  const Particles& p = sys.particles();
  const double lx = sys.box().length_x;
  for (std::size_t i = 0; i < p.size(); ++i) start_x_[p.id[i]] = p.x[i] + p.image_x[i] * lx;
  start_time_ = sys.time();
  start_trough_x_ = sys.trough_x(start_time_);
}

void Probes::start(const DemSystem& sys) {
  period_index_ = 0;
  period_vc_.clear();
  mark(sys);
  next_boundary_ = sys.time() + period_s_;
}

void Probes::close_period(const DemSystem& sys) {
  const Particles& p = sys.particles();
  const double lx = sys.box().length_x;
  const double t = sys.time();
  double sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) sum += p.x[i] + p.image_x[i] * lx - start_x_[p.id[i]];
  const double mean_dx = p.size() ? sum / static_cast<double>(p.size()) : 0.0;
  const double trough_dx = sys.trough_x(t) - start_trough_x_;
  period_vc_.push_back((mean_dx - trough_dx) / (t - start_time_));
  ++period_index_;
  mark(sys);
  next_boundary_ = static_cast<double>(period_index_ + 1) * period_s_;
}

PeriodStats Probes::measured() const { return period_stats(period_vc_, transient_); }

Sample Probes::sample(const DemSystem& sys) const {
  const Particles& p = sys.particles();
  const double t = sys.time();
  const double vt = sys.trough_vx(t);
  const std::size_t n = p.size();
  double sum_v = 0.0, sum_f = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sum_v += p.vx[i];
    sum_f += p.fx[i];
  }
  const double inv_n = n ? 1.0 / static_cast<double>(n) : 0.0;
  // Layers: thirds of the particles by height above the trough (bottom, middle, top).
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return p.z[a] != p.z[b] ? p.z[a] < p.z[b] : p.id[a] < p.id[b];
  });
  std::array<double, 3> layer{};
  for (int l = 0; l < 3; ++l) {
    const std::size_t lo = n * l / 3, hi = n * (l + 1) / 3;
    double s = 0.0;
    for (std::size_t k = lo; k < hi; ++k) s += p.vx[order[k]];
    layer[l] = hi > lo ? s / static_cast<double>(hi - lo) - vt : 0.0;
  }
  std::size_t contacts = 0;
  sys.for_each_touching_pair([&](std::size_t, std::int32_t, double) { ++contacts; });
  Sample s;
  s.v = {t,
         sys.trough_x(t),
         vt,
         sum_v * inv_n - vt,
         last_period_vc(),
         running_vc(),
         sum_f * inv_n,
         sys.kinetic_energy(),
         sys.discharged_mass(),
         layer[0],
         layer[1],
         layer[2],
         static_cast<double>(n),
         static_cast<double>(contacts)};
  return s;
}

void Probes::save(ByteWriter& w) const {
  w.put(next_boundary_);
  w.put(period_index_);
  w.put(start_time_);
  w.put(start_trough_x_);
  w.put_vector(start_x_);
  w.put_vector(period_vc_);
}

void Probes::load(ByteReader& r) {
  next_boundary_ = r.get<double>();
  period_index_ = r.get<std::int64_t>();
  start_time_ = r.get<double>();
  start_trough_x_ = r.get<double>();
  start_x_ = r.get_vector<double>();
  period_vc_ = r.get_vector<double>();
}

}  // namespace vibcon::dem
