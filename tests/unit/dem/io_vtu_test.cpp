// VTU / PVD writers: well-formed XML whose counts match the data, walls clipped to
// the domain, and a .pvd that lists the real simulated times.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "dem_fem/io/vtu_writer.h"
#include "io_test_xml.h"

namespace voidspan::dem::io {
namespace {

namespace fs = std::filesystem;
using testing::attributes;
using testing::data_array;
using testing::read_text;
using testing::xml_balance_error;

// Geometry checks compare exact products of box coordinates: round-off only.
constexpr double kGeomTol = 1e-12;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("voidspan_io_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Three spheres held in plain vectors, exposed through the facade's span view.
struct ThreeSpheres {
  std::vector<double> x{0.1, 0.2, 0.3}, y{0, 0, 0}, z{0.05, 0.05, 0.15};
  std::vector<double> vx{1, 0, 0}, vy{0, 2, 0}, vz{0, 0, -3}, zero{0, 0, 0};
  std::vector<double> r{0.05, 0.05, 0.04};
  std::vector<std::int64_t> id{7, 8, 9};
  std::vector<std::int32_t> cluster{-1, 0, 0}, material{0, 0, 0};
  ParticleView view() const {
    return {x, y, z, vx, vy, vz, zero, zero, zero, zero, zero, zero, r, id, cluster, material, {}, {}, {}};
  }
};

TEST(IoVtu, TheXmlCheckerRejectsBrokenDocuments) {
  EXPECT_EQ(xml_balance_error("<?xml version=\"1.0\"?>\n<a x=\"1\"><b/><c>text</c></a>\n"), "");
  EXPECT_NE(xml_balance_error("<a><b></a></b>"), "");
  EXPECT_NE(xml_balance_error("<a><b/>"), "");
  EXPECT_NE(xml_balance_error("<a x=\"1\"</a>"), "");
}

TEST(IoVtu, ParticlesCountsAndArraysMatch) {
  const auto dir = fresh_dir("particles");
  const ThreeSpheres s;
  const std::string path = (dir / "p.vtu").string();
  write_particles_vtu(path, s.view());
  const std::string xml = read_text(path);
  EXPECT_EQ(xml_balance_error(xml), "");
  EXPECT_EQ(attributes(xml, "Piece", "NumberOfPoints"), std::vector<std::string>{"3"});
  EXPECT_EQ(attributes(xml, "Piece", "NumberOfCells"), std::vector<std::string>{"3"});
  EXPECT_EQ(data_array(xml, "radius_m"), s.r);
  EXPECT_EQ(data_array(xml, "velocity_m_per_s"), (std::vector<double>{1, 0, 0, 0, 2, 0, 0, 0, -3}));
  EXPECT_EQ(data_array(xml, "cluster_id"), (std::vector<double>{-1, 0, 0}));
  EXPECT_EQ(data_array(xml, "").size(), 9u);  // the Points array: 3 x 3 coordinates
  EXPECT_EQ(data_array(xml, "offsets"), (std::vector<double>{1, 2, 3}));
  EXPECT_FALSE(fs::exists(path + ".tmp")) << "the temporary file must be renamed away";
}

TEST(IoVtu, ContactLinesJoinCentresAndWallPoints) {
  const ThreeSpheres s;
  std::vector<ContactRecord> records(2);
  records[0].id_a = 8, records[0].id_b = 9, records[0].normal = {0, 0, 1}, records[0].force = {0, 0, 2.5};
  records[1].id_a = 7, records[1].kind = ContactKind::particle_wall, records[1].body_b = 0;
  records[1].point = {0.1, 0, 0}, records[1].normal = {0, 0, -1}, records[1].force = {0, 0, -4};
  const ContactLines lines = contact_lines(s.view(), records);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines.end_a_m[0], (Vec3d{0.2, 0, 0.05}));
  EXPECT_EQ(lines.end_b_m[0], (Vec3d{0.3, 0, 0.15}));
  EXPECT_EQ(lines.end_b_m[1], (Vec3d{0.1, 0, 0}));
  EXPECT_DOUBLE_EQ(lines.normal_force_N[1], 4.0);

  const auto dir = fresh_dir("contacts");
  const std::string path = (dir / "c.vtu").string();
  write_contacts_vtu(path, lines);
  const std::string xml = read_text(path);
  EXPECT_EQ(xml_balance_error(xml), "");
  EXPECT_EQ(attributes(xml, "Piece", "NumberOfPoints"), std::vector<std::string>{"4"});
  EXPECT_EQ(attributes(xml, "Piece", "NumberOfCells"), std::vector<std::string>{"2"});
  EXPECT_EQ(data_array(xml, "normal_force_N"), (std::vector<double>{2.5, 4.0}));
  EXPECT_EQ(data_array(xml, "kind"), (std::vector<double>{0, 1}));
  EXPECT_EQ(data_array(xml, "wall"), (std::vector<double>{-1, 0}));
  EXPECT_EQ(data_array(xml, "types"), (std::vector<double>{3, 3}));
}

TEST(IoVtu, WallPlaneIsClippedToTheDomainBox) {
  const Box box{{0, 0, 0}, {1, 2, 3}};
  const auto floor = clip_plane_to_box({0, 0, 0}, {0, 0, 1}, box);  // lies on a face
  ASSERT_EQ(floor.size(), 4u);
  for (const auto& p : floor) EXPECT_NEAR(p[2], 0.0, kGeomTol);
  const Box cube{{0, 0, 0}, {1, 1, 1}};
  const auto diagonal = clip_plane_to_box({0.5, 0.5, 0.5}, {1, 1, 1}, cube);
  EXPECT_EQ(diagonal.size(), 6u) << "a plane through the centre normal to a diagonal cuts a hexagon";
  for (const auto& p : diagonal) EXPECT_NEAR(p[0] + p[1] + p[2], 1.5, kGeomTol);
  // Consecutive corners are neighbours on the hexagon (ordered, not criss-crossed): equal sides.
  for (std::size_t i = 0; i < diagonal.size(); ++i) {
    const auto& a = diagonal[i];
    const auto& b = diagonal[(i + 1) % diagonal.size()];
    EXPECT_NEAR(std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]), std::sqrt(0.5), kGeomTol);
  }
  EXPECT_TRUE(clip_plane_to_box({0, 0, 5}, {0, 0, 1}, box).empty());

  std::vector<WallState> walls(2);
  walls[0].name = "floor", walls[0].normal = {0, 0, 1}, walls[0].force = {0, 0, -9.81};
  walls[1].name = "outside", walls[1].point = {0, 0, 10};
  const auto dir = fresh_dir("walls");
  const std::string path = (dir / "w.vtu").string();
  write_walls_vtu(path, walls, box);
  const std::string xml = read_text(path);
  EXPECT_EQ(xml_balance_error(xml), "");
  EXPECT_EQ(attributes(xml, "Piece", "NumberOfCells"), std::vector<std::string>{"1"}) << "walls missing the box are skipped";
  EXPECT_EQ(data_array(xml, "force_N"), (std::vector<double>{0, 0, -9.81}));
}

TEST(IoVtu, SeriesPvdListsRealTimesAndIsRewrittenEachFrame) {
  const auto dir = fresh_dir("series");
  const ThreeSpheres s;
  std::vector<WallState> walls(1);
  VtuSeriesWriter series(dir.string(), /*with_contacts=*/true);
  const Box box{{-1, -1, -1}, {1, 1, 1}};
  series.write(0, 0.0, s.view(), ContactLines{}, walls, box);
  series.write(250, 0.0025, s.view(), ContactLines{}, walls, box);
  const std::string pvd = read_text((dir / "particles.pvd").string());
  EXPECT_EQ(xml_balance_error(pvd), "");
  EXPECT_EQ(attributes(pvd, "DataSet", "timestep"), (std::vector<std::string>{"0", "0.0025"}));
  const auto files = attributes(pvd, "DataSet", "file");
  ASSERT_EQ(files.size(), 2u);
  for (const auto& f : files) EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_EQ(attributes(read_text((dir / "contacts.pvd").string()), "DataSet", "timestep").size(), 2u);
  EXPECT_EQ(attributes(read_text((dir / "walls.pvd").string()), "DataSet", "timestep").size(), 2u);
  series.write(500, 0.005, s.view(), ContactLines{}, walls, box);
  EXPECT_EQ(attributes(read_text((dir / "particles.pvd").string()), "DataSet", "timestep").size(), 3u);
  EXPECT_FALSE(fs::exists(dir / "particles.pvd.tmp"));
}

TEST(IoVtu, MismatchedViewSizesAreRejected) {
  ThreeSpheres s;
  s.r.pop_back();
  const auto dir = fresh_dir("mismatch");
  EXPECT_THROW(write_particles_vtu((dir / "p.vtu").string(), s.view()), std::invalid_argument);
}

}  // namespace
}  // namespace voidspan::dem::io
