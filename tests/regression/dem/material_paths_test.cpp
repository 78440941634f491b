// The contact kernels have two compiled paths: one material (parameters in registers)
// and several (parameters packed per contact from the material table,
// model/packed_params.h). Two identical materials under different names take the
// second path with the same numbers (mixing identical materials is exact), so the
// trajectory must be bitwise that of the one-material scene: this pins the packed path
// of both the pair and the wall kernel to the one every other test runs.
#include <gtest/gtest.h>

#include "regression/dem/bitwise_compare.h"
#include "validation/dem/dem_scene_helpers.h"

namespace voidspan::dem {
namespace {

using namespace test;

TEST(MaterialPaths, TwinMaterialsGiveTheOneMaterialTrajectory) {
  const SceneDef one = settling_bed(150, 3, 0.2, true);
  SceneDef two = one;
  MaterialDef twin = two.materials[0];
  twin.name = "twin";
  two.materials.push_back(twin);
  two.walls[0].material = "twin";  // walls read the table too
  Simulation a = build_simulation(one), b = build_simulation(two);
  ASSERT_EQ(a.state().materials.count, 1u);
  ASSERT_EQ(b.state().materials.count, 2u);
  RunDef r;
  r.steps = 6000;
  run(a, r);
  run(b, r);
  ASSERT_GE(contact_count(a), 5) << "pairs must be in contact";
  std::size_t on_walls = 0;
  for (std::uint8_t st : a.state().wall_contacts.state) on_walls += st != 0;
  ASSERT_GE(on_walls, 10u) << "spheres must rest on the walls";
  expect_identical(a.state(), b.state());
}

}  // namespace
}  // namespace voidspan::dem
