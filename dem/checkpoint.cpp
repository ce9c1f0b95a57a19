// Binary checkpoint files.
#include "dem/checkpoint.hpp"

#include "core/input_error.hpp"
#include "core/text_file.hpp"
#include "dem/binary_io.hpp"
#include "dem/system.hpp"

namespace vibcon::dem {

namespace {
// Version 2 added the rolling histories; a version-1 file (no rolling history: every state
// written before the rolling spring existed) still loads, with zero rolling histories.
constexpr char magic[] = "vibcon-dem-checkpoint-2";
constexpr char magic_v1[] = "vibcon-dem-checkpoint-1";

template <class F>
void for_each_particle_array(Particles& p, F&& f, bool with_rolling = true) {
  for (auto* a : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz, &p.fx, &p.fy,
                  &p.fz, &p.tx, &p.ty, &p.tz, &p.radius, &p.mass, &p.inv_mass, &p.inv_inertia,
                  &p.ref_x, &p.ref_y, &p.ref_z})
    f(*a);
  f(p.id);
  f(p.image_x);
  f(p.wall_key);
  f(p.wall_xi);
  if (with_rolling) f(p.wall_roll);
}
}  // namespace

void save_checkpoint(const std::string& path, const DemSystem& sys, const std::string& kind,
                     const std::string& hash, const std::string& run_state) {
  ByteWriter w;
  w.put_string(magic);
  w.put_string(kind);
  w.put_string(hash);
  w.put(sys.time_step());
  w.put(sys.counters());
  Particles copy = sys.particles();
  for_each_particle_array(copy, [&](auto& v) { w.put_vector(v); });
  const PairList& pl = sys.pairs();
  w.put_vector(pl.offset);
  w.put_vector(pl.partner);
  w.put_vector(pl.xi);
  w.put_vector(pl.rolling);
  w.put_vector(pl.t_offset);
  w.put_vector(pl.t_pair);
  w.put_vector(pl.t_row);
  w.put(pl.builds);
  w.put_string(run_state);
  write_file_atomically(path, w.bytes());
}

CheckpointInfo load_checkpoint(const std::string& path, DemSystem& sys,
                               const std::string& expected_kind, const std::string& expected_hash) {
  const std::string bytes = read_text_file(path);
  try {
    ByteReader r(bytes);
    const std::string m = r.get_string();
    if (m != magic && m != magic_v1) throw InputError(path + ": not a vibcon DEM checkpoint");
    const bool v1 = m == magic_v1;
    CheckpointInfo info;
    info.kind = r.get_string();
    info.hash = r.get_string();
    if (info.kind != expected_kind)
      throw InputError(path + ": holds a " + info.kind + " state, expected a " + expected_kind + " one");
    if (info.hash != expected_hash)
      throw InputError(path + ": was written for another scenario or DEM set-up (hash " +
                       info.hash + ", this run " + expected_hash + ")");
    const double dt = r.get<double>();
    if (dt != sys.time_step())
      throw InputError(path + ": was written with time step " + std::to_string(dt) +
                       " s, this run uses " + std::to_string(sys.time_step()) + " s");
    const auto counters = r.get<DemSystem::Counters>();
    Particles& p = sys.particles();
    for_each_particle_array(p, [&](auto& v) { v = r.template get_vector<typename std::decay_t<decltype(v)>::value_type>(); }, !v1);
    if (v1) p.wall_roll.assign(p.wall_xi.size(), V3{});
    PairList pl;
    pl.offset = r.get_vector<std::int32_t>();
    pl.partner = r.get_vector<std::int32_t>();
    pl.xi = r.get_vector<V3>();
    pl.rolling = v1 ? std::vector<V3>(pl.xi.size()) : r.get_vector<V3>();
    pl.t_offset = r.get_vector<std::int32_t>();
    pl.t_pair = r.get_vector<std::int32_t>();
    pl.t_row = r.get_vector<std::int32_t>();
    pl.builds = r.get<std::uint64_t>();
    info.run_state = r.get_string();
    if (!r.at_end()) throw InputError(path + ": trailing bytes, the checkpoint is corrupt");
    const std::size_t n = p.x.size();
    if (pl.offset.size() != n + 1 || p.id.size() != n || p.wall_key.size() != n * max_wall_contacts ||
        p.wall_roll.size() != p.wall_xi.size() || pl.rolling.size() != pl.xi.size())
      throw InputError(path + ": inconsistent array sizes, the checkpoint is corrupt");
    sys.restore(counters, std::move(pl));
    return info;
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace vibcon::dem
