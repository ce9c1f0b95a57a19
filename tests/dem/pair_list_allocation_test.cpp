// A warmed-up pair-list rebuild allocates nothing. A thrown bed rebuilds its list every few
// steps over a bounding box that grows and shrinks; buffers allocated afresh at each rebuild
// went back to the kernel and were faulted in again, which cost a third of such a run in system
// time. This executable counts every operator new of the process (its own, so that no other
// test sees the counting), and the rebuilds between a compact and a thrown bed must make none.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "dem/pair_list.hpp"
#include "dem/particles.hpp"

namespace {
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace vibcon::dem;

namespace {

constexpr double r = 5e-5;  // the paper's 0.1 mm spheres

// A 12 x 12 x 12 lattice of spheres overlapping their neighbours (every contact then has a
// history to carry), or the same spheres thrown 40 times as far apart vertically: a grid of
// cells 40 times as tall, and almost no pairs.
void place(Particles& p, double vertical_stretch) {
  std::size_t i = 0;
  for (int a = 0; a < 12; ++a)
    for (int b = 0; b < 12; ++b)
      for (int c = 0; c < 12; ++c, ++i) {
        p.x[i] = 1.98 * r * a;
        p.y[i] = 1.98 * r * b;
        p.z[i] = 1.98 * r * c * vertical_stretch;
      }
}

}  // namespace

TEST_CASE("a warmed-up pair-list rebuild allocates nothing, compact or thrown", "[dem][pairs]") {
  Particles p;
  for (int k = 0; k < 12 * 12 * 12; ++k) p.add(0.0, 0.0, 0.0, r, 2648.0, k);
  PairList list;
  const PeriodicBox box;
  auto cycle = [&] {
    place(p, 1.0);
    list.build(p, box, 0.2 * r);
    for (V3& h : list.xi) h = V3{1e-9, 0.0, 0.0};  // live contacts with a history
    for (V3& h : list.rolling) h = V3{0.0, 1e-12, 0.0};
    list.build(p, box, 0.2 * r);
    place(p, 40.0);
    list.build(p, box, 0.2 * r);
  };
  cycle();  // warm-up: the buffers grow to the largest grid and pair count
  const std::size_t compact_pairs = [&] {
    place(p, 1.0);
    list.build(p, box, 0.2 * r);
    return list.pair_count();
  }();
  REQUIRE(compact_pairs == 3 * 12 * 12 * 11);  // every face neighbour, no diagonal one

  const long before = allocations.load();
  for (int k = 0; k < 3; ++k) cycle();
  const long made = allocations.load() - before;
  CHECK(made == 0);
  CHECK(list.builds == 1 + 3 + 3 * 3);
}
