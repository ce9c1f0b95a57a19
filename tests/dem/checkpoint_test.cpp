// Checkpoint files (format 3): identical states give identical files (no padding or other
// uninitialised bytes), a truncated file, any flipped byte, another format version or byte
// order are refused with a clear message, and a format-1 file of earlier builds still loads.
// Resuming a run bit for bit is run_test.cpp's and contact_laws_test.cpp's.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/input_error.hpp"
#include "core/text_file.hpp"
#include "dem/binary_io.hpp"
#include "dem/checkpoint.hpp"
#include "dem/time_step.hpp"
#include "dem_test_support.hpp"

using namespace vibcon;
using namespace vibcon::dem;
using namespace vibcon::dem::testing;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

constexpr double r = 0.05e-3;

std::unique_ptr<DemSystem> small_system(int steps) {
  Scenario s = test_scenario(9.8);
  DemSettings d;
  d.rolling_law = "epsd";
  auto sys = make_system(s, 0.25 * rayleigh_time_step(s), d);
  add_particle(*sys, {0, 0, r - 2e-11}, {1e-3, 0, 0});
  add_particle(*sys, {0, 0, 3.0 * r - 4e-11}, {0, 0, 0});
  add_particle(*sys, {3 * r, 0, r}, {0, 0, -0.01});
  sys->particles().wy[0] = 20.0;
  sys->initialise();
  for (int k = 0; k < steps; ++k) sys->step();
  return sys;
}

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("vibcon_checkpoint_" + name + "_" + std::to_string(::getpid()) + ".bin"))
      .string();
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Leaves a recognisable pattern on the stack, where a struct's padding would come from.
[[gnu::noinline]] void dirty_stack(unsigned char value) {
  volatile unsigned char junk[1 << 14];
  for (auto& b : junk) b = value;
}

void load_into_fresh(const std::string& path) {
  auto fresh = small_system(0);
  load_checkpoint(path, *fresh, "vibrating", "h");
}

}  // namespace

TEST_CASE("identical states write byte-identical checkpoints", "[checkpoint]") {
  auto a = small_system(500), b = small_system(500);
  const std::string pa = temp_path("a"), pb = temp_path("b");
  dirty_stack(0xab);
  save_checkpoint(pa, *a, "vibrating", "h", "run state");
  dirty_stack(0x5c);
  save_checkpoint(pb, *b, "vibrating", "h", "run state");
  const std::string x = bytes_of(pa), y = bytes_of(pb);
  fs::remove(pa);
  fs::remove(pb);
  CHECK(x.size() > 1000);
  CHECK(x == y);
}

TEST_CASE("a loaded checkpoint resumes bit for bit and keeps its run state", "[checkpoint]") {
  auto a = small_system(300);
  const std::string path = temp_path("resume");
  save_checkpoint(path, *a, "vibrating", "h", std::string("state\0with nul", 14));
  auto b = small_system(0);
  const CheckpointInfo info = load_checkpoint(path, *b, "vibrating", "h");
  fs::remove(path);
  CHECK(info.run_state == std::string("state\0with nul", 14));
  CHECK(b->steps() == a->steps());
  CHECK(b->time() == a->time());
  for (int k = 0; k < 300; ++k) {
    a->step();
    b->step();
  }
  for (std::size_t i = 0; i < a->particles().size(); ++i) {
    CHECK(a->particles().x[i] == b->particles().x[i]);
    CHECK(a->particles().wy[i] == b->particles().wy[i]);
  }
}

TEST_CASE("a truncated checkpoint or one with any byte flipped is refused", "[checkpoint]") {
  auto a = small_system(200);
  const std::string path = temp_path("good"), bad = temp_path("bad");
  save_checkpoint(path, *a, "vibrating", "h", "");
  const std::string good = bytes_of(path);
  fs::remove(path);
  for (std::size_t keep : {std::size_t{0}, std::size_t{10}, good.size() / 2, good.size() - 8, good.size() - 1}) {
    INFO("truncated to " << keep << " of " << good.size() << " bytes");
    write_file_atomically(bad, good.substr(0, keep));
    CHECK_THROWS_AS(load_into_fresh(bad), InputError);
  }
  write_file_atomically(bad, good.substr(0, good.size() / 2));
  CHECK_THROWS_WITH(load_into_fresh(bad), Contains("truncated or corrupt"));
  // Every byte, one bit at a time (a different bit for each byte).
  int refused = 0;
  for (std::size_t k = 0; k < good.size(); ++k) {
    std::string flipped = good;
    flipped[k] = static_cast<char>(flipped[k] ^ (1 << (k % 8)));
    write_file_atomically(bad, flipped);
    try {
      load_into_fresh(bad);
      FAIL("byte " << k << " flipped was accepted");
    } catch (const InputError&) {
      ++refused;
    }
  }
  CHECK(refused == static_cast<int>(good.size()));
  fs::remove(bad);
}

TEST_CASE("another format version or byte order is refused by name", "[checkpoint]") {
  auto a = small_system(10);
  const std::string path = temp_path("version");
  save_checkpoint(path, *a, "vibrating", "h", "");
  std::string bytes = bytes_of(path);
  const std::size_t version_at = 8 + std::strlen("vibcon-dem-checkpoint");
  std::string v4 = bytes;
  const std::uint32_t four = 4;
  std::memcpy(v4.data() + version_at, &four, 4);
  write_file_atomically(path, v4);
  CHECK_THROWS_WITH(load_into_fresh(path), Contains("format 4") && Contains("reads 3"));
  std::string swapped = bytes;
  std::reverse(swapped.begin() + version_at + 4, swapped.begin() + version_at + 8);
  write_file_atomically(path, swapped);
  CHECK_THROWS_WITH(load_into_fresh(path), Contains("other byte order"));
  std::string swapped_all = bytes;
  std::reverse(swapped_all.begin(), swapped_all.begin() + 8);  // the magic's length, as a big-endian machine writes it
  write_file_atomically(path, swapped_all);
  CHECK_THROWS_WITH(load_into_fresh(path), Contains("other byte order"));
  write_file_atomically(path, "not a checkpoint at all");
  CHECK_THROWS_WITH(load_into_fresh(path), Contains("not a vibcon DEM checkpoint"));
  fs::remove(path);
}

TEST_CASE("a format-1 checkpoint of earlier builds still loads, with zero rolling histories", "[checkpoint]") {
  // The layout earlier builds wrote: raw counters, no rolling histories, no checksum.
  auto a = small_system(100);
  ByteWriter w;
  w.put_string("vibcon-dem-checkpoint-1");
  w.put_string("settled");
  w.put_string("h1");
  w.put(a->time_step());
  w.put(a->counters());
  Particles p = a->particles();
  for (auto* v : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz, &p.fx, &p.fy, &p.fz, &p.tx, &p.ty,
                  &p.tz, &p.radius, &p.mass, &p.inv_mass, &p.inv_inertia, &p.ref_x, &p.ref_y, &p.ref_z})
    w.put_vector(*v);
  w.put_vector(p.id);
  w.put_vector(p.image_x);
  w.put_vector(p.wall_key);
  w.put_vector(p.wall_xi);
  const PairList& pl = a->pairs();
  for (const auto* v : {&pl.offset, &pl.partner}) w.put_vector(*v);
  w.put_vector(pl.xi);
  for (const auto* v : {&pl.t_offset, &pl.t_pair, &pl.t_row}) w.put_vector(*v);
  w.put(pl.builds);
  w.put_string("old run state");
  const std::string path = temp_path("v1");
  write_file_atomically(path, w.bytes());
  auto b = small_system(0);
  const CheckpointInfo info = load_checkpoint(path, *b, "settled", "h1");
  fs::remove(path);
  CHECK(info.run_state == "old run state");
  CHECK(b->particles().x == a->particles().x);
  CHECK(b->pairs().xi.size() == a->pairs().xi.size());
  for (const V3& m : b->pairs().rolling) CHECK(norm(m) == 0.0);
  for (const V3& m : b->particles().wall_roll) CHECK(norm(m) == 0.0);
}
