// A file source with a cluster id column ("x y z r cluster_id", the form other DEM
// codes export clumps in): members land where the file puts them, each cluster's mass
// is that of its union, a one-member id is a free sphere, gaps and overlaps are named.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "dem_fem/def/errors.h"
#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;

constexpr double kRho = 2650.0;

std::string write_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / (name + std::to_string(::getpid()) + ".txt");
  std::ofstream(path) << text;
  return path.string();
}

SceneDef file_scene(const std::string& path) {
  ParticleSourceDef s;
  s.kind = ParticleSourceDef::Kind::file;
  s.path = path;
  s.cluster_id_column = true;
  SceneDef d = scene(material(1e6, 5e5, 0.5, kRho), {s});
  d.gravity_m_per_s2 = {0, 0, 0};
  return d;
}

TEST(ClusterFile, MembersKeepTheirPositionsAndClustersTheirUnionMass) {
  // Cluster 0: two equal spheres R apart along an oblique axis (the exact two-sphere
  // shape); cluster 1: three unequal spheres (a shape of its own); id 2: a free sphere.
  const double R = 0.01;
  const std::string text =
      "# x y z r id\n"
      "0.1 0.1 0.1 0.01 0\n"
      "0.10577350269189626 0.10577350269189626 0.10577350269189626 0.01 0\n"
      "0.2 0.1 0.1 0.012 1\n"
      "0.21 0.1 0.1 0.008 1\n"
      "0.2 0.112 0.1 0.009 1\n"
      "0.3 0.3 0.3 0.01 2\n";
  const std::string path = write_file("cluster_file_ok", text);
  const Simulation sim = build_simulation(file_scene(path));
  std::filesystem::remove(path);
  const ParticleView p = particles(sim);
  const ClusterView c = clusters(sim);
  ASSERT_EQ(p.size(), 6u);
  ASSERT_EQ(c.size(), 2u);
  // Every file sphere is in the store at its place (1e-12 m: the shapes' round-off).
  const double expect[6][4] = {{0.1, 0.1, 0.1, 0.01},
                               {0.10577350269189626, 0.10577350269189626, 0.10577350269189626, 0.01},
                               {0.2, 0.1, 0.1, 0.012},
                               {0.21, 0.1, 0.1, 0.008},
                               {0.2, 0.112, 0.1, 0.009},
                               {0.3, 0.3, 0.3, 0.01}};
  for (const auto& e : expect) {
    bool found = false;
    for (std::size_t i = 0; i < p.size() && !found; ++i)
      found = std::abs(p.x[i] - e[0]) < 1e-12 && std::abs(p.y[i] - e[1]) < 1e-12 && std::abs(p.z[i] - e[2]) < 1e-12 &&
              std::abs(p.radius[i] - e[3]) < 1e-15;
    EXPECT_TRUE(found) << "sphere at " << e[0] << ", " << e[1] << ", " << e[2];
  }
  // Two spheres of radius R, centres R apart: V = 9/4 pi R^3.
  const std::size_t two = c.id[0] == 0 ? 0 : 1;  // the file's cluster 0
  EXPECT_NEAR(c.mass[two], kRho * 2.25 * std::numbers::pi * R * R * R, 1e-12 * c.mass[two]);
  EXPECT_NEAR(c.x[two], 0.1 + 0.5 * 0.00577350269189626, 1e-12);  // centroid at the midpoint
  int free_spheres = 0;
  for (std::size_t i = 0; i < p.size(); ++i) free_spheres += p.cluster[i] < 0;
  EXPECT_EQ(free_spheres, 1);
}

TEST(ClusterFile, AnIdGapAndOverlappingClustersAreNamed) {
  const std::string gap = write_file("cluster_file_gap", "0 0 0 0.01 0\n0.005 0 0 0.01 0\n0.1 0 0 0.01 2\n");
  try {
    build_simulation(file_scene(gap));
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/sources/0/path"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("id 1 is missing"), std::string::npos) << e.what();
  }
  std::filesystem::remove(gap);
  // max_overlap_ratio 0.05 (default): 0.0196 apart (0.04 of the radius) is accepted,
  // 0.019 apart (0.1) is not.
  const std::string ok = write_file("cluster_file_touch", "0 0 0 0.01 0\n0.0196 0 0 0.01 1\n");
  EXPECT_NO_THROW(build_simulation(file_scene(ok)));
  std::filesystem::remove(ok);
  const std::string bad = write_file("cluster_file_overlap", "0 0 0 0.01 0\n0.019 0 0 0.01 1\n");
  try {
    build_simulation(file_scene(bad));
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("lines 1 (cluster 0) and 2 (cluster 1) overlap by 0.1"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace voidspan::dem
