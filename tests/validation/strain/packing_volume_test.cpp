// The Delaunay strain of a real DEM packing against its bulk volume measured by the
// walls (docs/strain.md): a box of spheres and two-sphere clusters is consolidated by
// servo walls at low friction, then, with friction, compressed oedometrically by 5 %
// (walls fixed, the lid driven down). The volume-weighted mean dV/V of the tetrahedra
// (all of them, and the interior ones) must match the volume change of the box the
// centres fill: the walls inset by the mean radius less their mean overlap.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "dem_fem/strain/body_centres.h"
#include "dem_fem/strain/strain_report.h"
#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem::strain {
namespace {

using namespace test;

constexpr double kSide = 0.12;   // [m] initial box
constexpr double kDmax = 0.014;  // [m] largest sphere diameter
constexpr double kRmean = 0.006; // [m] mean sphere radius (diameters 0.01 - 0.014)
constexpr double kStress = 10e3; // [Pa] consolidation stress
constexpr double kRest = 1e-2;   // unbalanced force ratio of "at rest"
constexpr double kStrain = 0.05; // oedometric compression
constexpr double kLidSpeed = 0.05;  // [m/s]
constexpr double kRelTol = 0.1;  // of the volumetric strain, see below

SceneDef consolidation_box() {
  MaterialDef m = material(2e5, 1e5, 0.1);  // low friction while consolidating: even packing
  ParticleSourceDef s;
  s.kind = ParticleSourceDef::Kind::random_cloud;
  s.seed = 17;
  s.count = 200;
  s.box_min = {0.0, 0.0, 0.0};
  s.box_max = {kSide, kSide, kSide};
  s.diameter_min_m = 0.01;
  s.diameter_max_m = kDmax;
  ParticleSourceDef c = s;
  c.seed = 18;
  c.count = 100;
  c.clusters = true;
  WallDef b = box({0, 0, 0}, {kSide, kSide, kSide});
  for (auto& f : b.face_control) {
    f.mode = WallControlDef::Mode::stress;
    f.stress_Pa = kStress;
    f.gain = 0.5;
    f.max_speed_m_per_s = 0.5;
  }
  b.material = "wall";  // frictionless walls: no Janssen arching, an even compression
  SceneDef d = scene(m, {s, c}, {b});
  MaterialDef wall = material(2e5, 1e5, 0.0);
  wall.name = "wall";
  d.materials.push_back(wall);
  d.damping.local_alpha = 0.7;
  return d;
}

double box_volume(const Simulation& sim) {
  const auto w = walls(sim);  // xmin, xmax, ymin, ymax, zmin, zmax
  return (w[1].point[0] - w[0].point[0]) * (w[3].point[1] - w[2].point[1]) * (w[5].point[2] - w[4].point[2]);
}

TEST(PackingStrain, TheTetrahedraChangeVolumeAsTheBoxDoes) {
  const auto t0 = std::chrono::steady_clock::now();
  Simulation sim = build_simulation(consolidation_box());
  RunDef consolidate;
  consolidate.unbalanced_force_ratio = kRest;
  consolidate.max_steps = 30'000;
  run(sim, consolidate);
  set_friction(sim, "default", 0.5);
  consolidate.max_steps = step_count(sim) + 10'000;
  run(sim, consolidate);
  const BodyCentres ref = body_centres(sim);
  ASSERT_EQ(ref.size(), 300u);
  const double v0 = box_volume(sim);
  const auto w0 = walls(sim);

  // Oedometer: every wall stops, then the lid goes down by kStrain of the height.
  for (std::size_t i = 0; i < 6; ++i) set_wall_velocity(sim, i, {0, 0, 0});
  const double h0 = w0[5].point[2] - w0[4].point[2];
  set_wall_velocity(sim, 5, {0, 0, -kLidSpeed});
  RunDef compress;
  compress.time_s = kStrain * h0 / kLidSpeed;
  run(sim, compress);
  set_wall_velocity(sim, 5, {0, 0, 0});
  RunDef rest;
  rest.unbalanced_force_ratio = kRest;
  rest.max_steps = step_count(sim) + 10'000;
  run(sim, rest);
  const double v1 = box_volume(sim);
  const auto w1 = walls(sim);
  const MatchedCentres m = match(ref, body_centres(sim));
  ASSERT_EQ(m.reference.size(), 300u);

  const DelaunayMesh mesh = tessellate(m.reference);
  const StrainField f = volumetric_strain(mesh, m.current);
  Region interior;  // 1.5 largest diameters away from the walls at the reference state
  interior.kind = Region::Kind::box;
  for (int c = 0; c < 3; ++c) {
    interior.min_m[c] = w0[2 * c].point[c] + 1.5 * kDmax;
    interior.max_m[c] = w0[2 * c + 1].point[c] - 1.5 * kDmax;
  }
  const Expansion in = region_expansion(mesh, f, interior);
  const Expansion all = region_expansion(mesh, f, Region{});
  const double box_dv = v1 / v0 - 1;
  // The box of the centres next to the walls: each face inset by the mean radius less the
  // face's mean overlap, F.n / sum k_n (the walls press into the grains at 0.5 MPa).
  auto inset = [&](const std::vector<WallState>& w) {
    double v = 1;
    for (int c = 0; c < 3; ++c) {
      double l = w[2 * c + 1].point[c] - w[2 * c].point[c] - 2 * kRmean;
      for (int k : {2 * c, 2 * c + 1})
        if (w[k].stiffness_sum_N_per_m > 0) l += std::abs(w[k].force[c]) / w[k].stiffness_sum_N_per_m;
      v *= l;
    }
    return v;
  };
  const double inset_dv = inset(w1) / inset(w0) - 1;
  std::printf("box dV/V %.5f, centre box %.5f; tetrahedra: interior %.5f (%zu), all kept %.5f, all %.5f; "
              "%zu tets, %zu slivers, %zu oversized, %zu inverted; %.1f s\n",
              box_dv, inset_dv, in.mean_dv_over_v, in.tets, all.mean_dv_over_v, all.expansion_coefficient_all - 1,
              mesh.size(), mesh.count(kSliver), mesh.count(kOversized), f.inverted,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  EXPECT_NEAR(box_dv, -kStrain, 1e-3);  // the lid went where it was sent
  // Measured (seed 17/18): centre box -4.46 %, all tetrahedra -4.64 %, the kept ones
  // -4.43 %, the interior -4.24 %. The centre box is a model (mean radius, mean
  // overlap per face), the packing not quite even: 10 % of the strain.
  EXPECT_NEAR(all.expansion_coefficient_all - 1, inset_dv, kRelTol * std::abs(inset_dv));
  EXPECT_NEAR(all.mean_dv_over_v, inset_dv, kRelTol * std::abs(inset_dv));
  EXPECT_NEAR(in.mean_dv_over_v, inset_dv, kRelTol * std::abs(inset_dv));
  EXPECT_GT(in.tets, 150u);
  // Small strain and exact strain agree to second order: 5 % of the strain.
  EXPECT_NEAR(in.mean_eps_v, in.mean_dv_over_v, 0.05 * std::abs(in.mean_dv_over_v));

  // The report over the same frames: the interior as the zone gives its C_e.
  StrainReportOptions o;
  o.zone = interior;
  const StrainSummary sum = delaunay_strain_report(m.reference, m.current, o);
  EXPECT_DOUBLE_EQ(sum.in_zone.expansion_coefficient, 1 + in.mean_dv_over_v);
  EXPECT_EQ(sum.tets, mesh.size());
  EXPECT_EQ(sum.vtu_path, "");

  // Bodies are matched by id: those removed since the reference drop out of both frames,
  // and a region filter at the reference keeps only the bodies in it.
  BodyCentres now = body_centres(sim);
  now.key.erase(now.key.begin() + 5);
  now.position.erase(now.position.begin() + 5);
  now.material.erase(now.material.begin() + 5);
  const MatchedCentres fewer = match(ref, now);
  EXPECT_EQ(fewer.reference.size(), 299u);
  EXPECT_EQ(fewer.only_in_reference, 1u);
  EXPECT_EQ(fewer.only_in_current, 0u);
  EXPECT_EQ(fewer.reference[5], m.reference[6]);
  const BodyCentres core = inside(ref, interior);
  EXPECT_GT(core.size(), 10u);
  EXPECT_LT(core.size(), 200u);
  std::size_t clusters = 0;
  for (const auto& k : ref.key) clusters += k.cluster;
  EXPECT_EQ(clusters, 100u);
}

}  // namespace
}  // namespace voidspan::dem::strain
