// Binary checkpoint files, format 3:
//
//   "vibcon-dem-checkpoint"     magic (u64 length + bytes)
//   u32 format version (3), u32 byte-order marker 0x01020304
//   u32 x5  sizeof double, int32, int64, uint64 and V3 as written
//   kind, set-up hash (strings), time step (double)
//   counters field by field: time origin (double), steps (u64), discharged count (u64),
//     discharged mass (double), drive active (u8), ceiling (double)
//   particle arrays, pair list with its tangential and rolling histories, builds (u64)
//   run state (opaque string of the run's own)
//   u64 FNV-1a of every byte before it
//
// Every value is written on its own (no struct with padding), so identical states give
// identical files. A file of another version, byte order or value size, or whose checksum does
// not match (truncated, a flipped bit), is refused before anything is loaded. Format 1 (the raw
// layout of earlier builds, without rolling histories or checksum) is still read, so settled
// states already in run caches stay usable; format 2 existed only in development builds.
#include "dem/checkpoint.hpp"

#include <cstring>

#include "core/input_error.hpp"
#include "core/text_file.hpp"
#include "dem/binary_io.hpp"
#include "dem/system.hpp"

namespace vibcon::dem {

namespace {

constexpr char magic[] = "vibcon-dem-checkpoint";
constexpr char magic_v1[] = "vibcon-dem-checkpoint-1";
constexpr std::uint32_t format_version = 3;
constexpr std::uint32_t byte_order_marker = 0x01020304u;
static_assert(sizeof(V3) == 3 * sizeof(double), "V3 is written as three doubles without padding");

constexpr std::uint32_t value_sizes[] = {sizeof(double), sizeof(std::int32_t), sizeof(std::int64_t),
                                         sizeof(std::uint64_t), sizeof(V3)};

std::uint64_t fnv1a64(const char* data, std::size_t n) {
  std::uint64_t h = 1469598103934665603ULL;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ULL;
  }
  return h;
}

std::uint32_t byte_swapped(std::uint32_t v) {
  return (v >> 24) | ((v >> 8) & 0xff00u) | ((v << 8) & 0xff0000u) | (v << 24);
}

// The bytes ByteWriter::put_string(s) makes, in this machine's byte order or the other one.
std::string encoded(const std::string& s, bool swapped = false) {
  std::uint64_t n = s.size();
  if (swapped) {
    std::uint64_t r = 0;
    for (int k = 0; k < 8; ++k) r = (r << 8) | ((n >> (8 * k)) & 0xffu);
    n = r;
  }
  std::string out(sizeof n, '\0');
  std::memcpy(out.data(), &n, sizeof n);
  return out + s;
}

bool starts_with(const std::string& bytes, const std::string& prefix) {
  return bytes.size() >= prefix.size() && bytes.compare(0, prefix.size(), prefix) == 0;
}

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

void put_counters(ByteWriter& w, const DemSystem::Counters& c) {
  w.put(c.time_origin);
  w.put(c.steps);
  w.put(c.discharged_count);
  w.put(c.discharged_mass);
  w.put(static_cast<std::uint8_t>(c.drive_active ? 1 : 0));
  w.put(c.ceiling);
}

DemSystem::Counters get_counters(ByteReader& r) {
  DemSystem::Counters c{};
  c.time_origin = r.get<double>();
  c.steps = r.get<std::uint64_t>();
  c.discharged_count = r.get<std::uint64_t>();
  c.discharged_mass = r.get<double>();
  const auto active = r.get<std::uint8_t>();
  if (active > 1) throw std::runtime_error("a flag is neither 0 nor 1");
  c.drive_active = active == 1;
  c.ceiling = r.get<double>();
  return c;
}

// What a file holds, read completely before anything is handed to the system.
struct Loaded {
  CheckpointInfo info;
  double time_step = 0.0;
  DemSystem::Counters counters{};
  Particles particles;
  PairList pairs;
};

// The payload after the header: the same in formats 1 and 3 but for the counters (raw in 1)
// and the rolling histories (absent in 1).
void read_state(ByteReader& r, Loaded& l, bool v1) {
  l.info.kind = r.get_string();
  l.info.hash = r.get_string();
  l.time_step = r.get<double>();
  l.counters = v1 ? r.get<DemSystem::Counters>() : get_counters(r);
  Particles& p = l.particles;
  for_each_particle_array(
      p, [&](auto& v) { v = r.template get_vector<typename std::decay_t<decltype(v)>::value_type>(); }, !v1);
  if (v1) p.wall_roll.assign(p.wall_xi.size(), V3{});
  PairList& pl = l.pairs;
  pl.offset = r.get_vector<std::int32_t>();
  pl.partner = r.get_vector<std::int32_t>();
  pl.xi = r.get_vector<V3>();
  pl.rolling = v1 ? std::vector<V3>(pl.xi.size()) : r.get_vector<V3>();
  pl.t_offset = r.get_vector<std::int32_t>();
  pl.t_pair = r.get_vector<std::int32_t>();
  pl.t_row = r.get_vector<std::int32_t>();
  pl.builds = r.get<std::uint64_t>();
  l.info.run_state = r.get_string();
}

Loaded read_file(const std::string& path, const std::string& bytes) {
  Loaded l;
  if (starts_with(bytes, encoded(magic_v1))) {
    ByteReader r(bytes);
    r.get_string();
    read_state(r, l, true);
    if (!r.at_end()) throw InputError(path + ": trailing bytes, the checkpoint is corrupt");
    return l;
  }
  if (starts_with(bytes, encoded(magic, true)) && !starts_with(bytes, encoded(magic)))
    throw InputError(path + ": written on a machine of the other byte order; rerun the preparation here");
  if (!starts_with(bytes, encoded(magic))) {
    if (bytes.find("vibcon-dem-checkpoint") != std::string::npos)
      throw InputError(path + ": a DEM checkpoint in a format this build does not read (it reads 3 and 1); "
                              "rerun the preparation");
    throw InputError(path + ": not a vibcon DEM checkpoint");
  }
  ByteReader h(bytes);
  h.get_string();
  const auto version = h.get<std::uint32_t>();
  if (version != format_version)
    throw InputError(path + ": DEM checkpoint format " + std::to_string(version) + ", this build reads " +
                     std::to_string(format_version) + " (and 1); rerun the preparation");
  const auto marker = h.get<std::uint32_t>();
  if (marker == byte_swapped(byte_order_marker))
    throw InputError(path + ": written on a machine of the other byte order; rerun the preparation here");
  if (marker != byte_order_marker) throw InputError(path + ": corrupt header (byte-order marker)");
  for (std::uint32_t expected : value_sizes)
    if (h.get<std::uint32_t>() != expected)
      throw InputError(path + ": written by a build with other value sizes (double, integers, vectors); "
                              "rerun the preparation here");
  // The checksum covers everything before it: a truncated file or one flipped bit fails here.
  const std::size_t header = encoded(magic).size() + (2 + std::size(value_sizes)) * sizeof(std::uint32_t);
  if (bytes.size() < header + sizeof(std::uint64_t))
    throw InputError(path + ": truncated checkpoint (no checksum)");
  const std::size_t body = bytes.size() - sizeof(std::uint64_t);
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + body, sizeof stored);
  if (stored != fnv1a64(bytes.data(), body))
    throw InputError(path + ": checksum mismatch, the checkpoint is truncated or corrupt");
  const std::string payload = bytes.substr(header, body - header);
  ByteReader r(payload);
  read_state(r, l, false);
  if (!r.at_end()) throw InputError(path + ": trailing bytes, the checkpoint is corrupt");
  return l;
}

}  // namespace

void save_checkpoint(const std::string& path, const DemSystem& sys, const std::string& kind,
                     const std::string& hash, const std::string& run_state) {
  ByteWriter w;
  w.put_string(magic);
  w.put(format_version);
  w.put(byte_order_marker);
  for (std::uint32_t s : value_sizes) w.put(s);
  w.put_string(kind);
  w.put_string(hash);
  w.put(sys.time_step());
  put_counters(w, sys.counters());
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
  const std::uint64_t sum = fnv1a64(w.bytes().data(), w.bytes().size());
  w.put(sum);
  write_file_atomically(path, w.bytes());
}

CheckpointInfo load_checkpoint(const std::string& path, DemSystem& sys,
                               const std::string& expected_kind, const std::string& expected_hash) {
  const std::string bytes = read_text_file(path);
  try {
    Loaded l = read_file(path, bytes);
    if (l.info.kind != expected_kind)
      throw InputError(path + ": holds a " + l.info.kind + " state, expected a " + expected_kind + " one");
    if (l.info.hash != expected_hash)
      throw InputError(path + ": was written for another scenario or DEM set-up (hash " +
                       l.info.hash + ", this run " + expected_hash + ")");
    if (l.time_step != sys.time_step())
      throw InputError(path + ": was written with time step " + std::to_string(l.time_step) +
                       " s, this run uses " + std::to_string(sys.time_step()) + " s");
    const Particles& p = l.particles;
    const PairList& pl = l.pairs;
    const std::size_t n = p.x.size();
    if (pl.offset.size() != n + 1 || p.id.size() != n || p.wall_key.size() != n * max_wall_contacts ||
        p.wall_roll.size() != p.wall_xi.size() || pl.rolling.size() != pl.xi.size())
      throw InputError(path + ": inconsistent array sizes, the checkpoint is corrupt");
    sys.particles() = std::move(l.particles);
    sys.restore(l.counters, std::move(l.pairs));
    return l.info;
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace vibcon::dem
