// Bitwise reproducibility (fem-dem §3.10): 1 and 2 OpenMP threads give the same bits, and
// a restart from a copy of the slot store (what a checkpoint holds) continues bitwise.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <random>

#include "dem_fem/sheet/sheet_contact_energy.h"
#include "unit/sheet_contact/sheet_contact_scene.h"

namespace voidspan::dem {
namespace {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

/// Everything a step produces, flattened for bitwise comparison.
struct Record {
  std::vector<std::uint32_t> ids;
  std::vector<double> values;
};

void append(Record& rec, const SheetContactResult& r, const SheetContactStore& st) {
  rec.ids.insert(rec.ids.end(), r.sphere.begin(), r.sphere.end());
  rec.ids.insert(rec.ids.end(), r.node.begin(), r.node.end());
  for (const auto* a : {&r.fx, &r.fy, &r.fz, &r.tx, &r.ty, &r.tz, &r.nfx, &r.nfy, &r.nfz})
    rec.values.insert(rec.values.end(), a->begin(), a->end());
  rec.values.push_back(r.energy.friction);
  rec.values.push_back(r.energy.centring_tangential);
  rec.values.push_back(r.energy.centring_normal);
  rec.ids.push_back(r.counts.contacts);
  rec.ids.push_back(r.counts.lost);
  st.for_each_array([&](const auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    if constexpr (std::is_same_v<T, double>)
      rec.values.insert(rec.values.end(), v.begin(), v.end());
    else
      for (auto x : v) rec.ids.push_back(static_cast<std::uint32_t>(x));
  });
}

struct MovingScene {
  test::Harness H;
  test::TestSpheres sp;
  double t = 0.0;

  MovingScene() : H(make_sheet()) {
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> ux(0.0, 0.6), uy(0.0, 0.4), uz(-0.03, 0.03), ur(0.006, 0.012), uv(-0.5, 0.5);
    for (int k = 0; k < 4500; ++k) {  // > 4096: the broad phase runs its parallel loops too
      const std::size_t q = sp.add(ux(rng), uy(rng), uz(rng), ur(rng));
      sp.vx[q] = uv(rng);
      sp.vy[q] = uv(rng);
      sp.vz[q] = uv(rng);
      sp.wx[q] = 50 * uv(rng);
      sp.wy[q] = 50 * uv(rng);
      sp.wz[q] = 50 * uv(rng);
    }
    H.skin = 0.002;
  }
  static test::TestSheet make_sheet() {
    test::TestSheet s;
    s.props = {{.thickness = 0.004, .delta_upper = 0.5, .delta_lower = 0.4, .e_ni = 1e8, .e_ti = 5e7}};
    test::add_grid_sheet(s, 30, 20, 0.02, 0, 0, test::Diagonals::kSame,
                         [](double x, double y) { return 0.01 * std::sin(10 * x) * std::cos(7 * y); });
    return s;
  }
  /// One step: contact, then a prescribed motion of spheres and nodes (x += dt v).
  const SheetContactResult& step(double dt) {
    const SheetContactResult& r = H.step(sp, dt);
    for (std::size_t q = 0; q < sp.size(); ++q) {
      sp.x[q] += dt * sp.vx[q];
      sp.y[q] += dt * sp.vy[q];
      sp.z[q] += dt * sp.vz[q];
    }
    t += dt;
    for (std::size_t i = 0; i < H.sheet.x.size(); ++i) {
      H.sheet.vz[i] = 0.3 * std::cos(40 * t) * std::sin(15 * H.sheet.x[i]);
      H.sheet.z[i] += dt * H.sheet.vz[i];
    }
    return r;
  }
};

Record run(int threads, int steps) {
  omp_set_num_threads(threads);
  MovingScene s;
  Record rec;
  for (int k = 0; k < steps; ++k) append(rec, s.step(1e-4), s.H.slots);
  return rec;
}

TEST(SheetContactDeterminism, OneAndTwoThreadsBitwiseEqual) {
  const int old = omp_get_max_threads();
  const Record a = run(1, 30), b = run(2, 30);
  omp_set_num_threads(old);
  EXPECT_TRUE(same_bits(a.ids, b.ids));
  EXPECT_TRUE(same_bits(a.values, b.values));
  EXPECT_GT(a.values.size(), 100000u);
}

TEST(SheetContactDeterminism, RestartFromSlotCopyContinuesBitwise) {
  MovingScene full, part;
  Record ref, got;
  std::uint32_t lost = 0, built = 0;
  for (int k = 0; k < 20; ++k) {
    full.step(1e-4);
    part.step(1e-4);
  }
  // "Checkpoint": only the slot arrays (and the scene state) survive.
  SheetContactStore saved;
  SheetContactStore::for_each_array_pair(saved, part.H.slots, [](auto& d, const auto& s) { d = s; });
  part.H.slots = SheetContactStore{};
  part.H.bp = SheetBroadPhase{};
  part.H.work = SheetContactWork{};
  SheetContactStore::for_each_array_pair(part.H.slots, saved, [](auto& d, const auto& s) { d = s; });
  for (int k = 0; k < 20; ++k) {
    const SheetContactResult& r = full.step(1e-4);
    lost += r.counts.lost;
    append(ref, r, full.H.slots);
    append(got, part.step(1e-4), part.H.slots);
    built = static_cast<std::uint32_t>(full.H.bp.builds);
  }
  EXPECT_GT(lost, 10u);   // contacts come and go
  EXPECT_GT(built, 1u);   // and the uninterrupted run rebuilt its list on its own schedule
  EXPECT_TRUE(same_bits(ref.ids, got.ids));
  EXPECT_TRUE(same_bits(ref.values, got.values));
}

TEST(SheetContactDeterminism, RemapFollowsSphereRenumbering) {
  const SheetProps p = test::sphere_props(0.002, 1e5, 5e4, 0.01);
  test::Harness a(test::flat_sheet(10, 10, 0.01, 0, 0, test::Diagonals::kSame, p));
  test::Harness b(a.sheet);
  test::TestSpheres sp;
  for (int k = 0; k < 5; ++k) {
    sp.add(0.02 + 0.015 * k, 0.05, 0.0109, 0.01);
    sp.vx[k] = 0.01 * (k + 1);
  }
  auto advance = [&](test::TestSpheres& s) {
    for (std::size_t q = 0; q < s.size(); ++q) s.x[q] += 1e-4 * s.vx[q];
  };
  for (int k = 0; k < 30; ++k) {
    a.step(sp, 1e-4);
    advance(sp);
  }
  b.slots = a.slots;
  // New sphere k is old order[k]; old sphere 1 is removed.
  const std::vector<std::uint32_t> order = {4, 2, 0, 3};
  const double released = remap_sheet_contact_spheres(b.slots, order, sp.size());
  EXPECT_DOUBLE_EQ(released, sheet_slot_tangential_energy(a.slots, 1));
  EXPECT_GT(released, 0.0);
  test::TestSpheres sq;
  for (std::uint32_t o : order) {
    const std::size_t q = sq.add(sp.x[o], sp.y[o], sp.z[o], sp.r[o]);
    sq.vx[q] = sp.vx[o];
  }
  ASSERT_EQ(b.slots.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(b.slots.sphere[k], k);
  const SheetContactResult& ra = a.step(sp, 1e-4);
  const SheetContactResult& rb = b.step(sq, 1e-4);
  ASSERT_EQ(rb.sphere.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(rb.fx[k], ra.fx[order[k]]);
    EXPECT_EQ(rb.ty[k], ra.ty[order[k]]);
  }
}

}  // namespace
}  // namespace voidspan::dem
