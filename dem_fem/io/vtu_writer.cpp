#include "dem_fem/io/vtu_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <ostream>
#include <stdexcept>

#include "dem_fem/io/atomic_file.h"
#include "dem_fem/io/vtu_grid.h"

namespace voidspan::dem::io {

namespace {

using vtu::Array;
using vtu::Grid;
using vtu::put;
using vtu::write_grid;

double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

void require_sizes(std::size_t n, std::size_t m, const char* what) {
  if (m != n) throw std::invalid_argument(std::string("VTU writer: ") + what + " has " + std::to_string(m) +
                                          " entries, expected " + std::to_string(n));
}

}  // namespace

void write_particles_vtu(const std::string& path, const ParticleView& p) {
  const std::size_t n = p.size();
  for (auto [name, size] : {std::pair{"y", p.y.size()}, {"z", p.z.size()}, {"vx", p.vx.size()},
                            {"vy", p.vy.size()}, {"vz", p.vz.size()}, {"radius", p.radius.size()}})
    require_sizes(n, size, name);
  Grid g;
  g.points = n;
  g.point = [&](std::size_t i) { return Vec3d{p.x[i], p.y[i], p.z[i]}; };
  g.cell_sizes.assign(n, 1);
  g.cell_type = vtu::kVertex;
  g.point_data.push_back({"radius_m", "Float64", 1, [&](std::ostream& o, std::size_t i, int) { put(o, p.radius[i]); }});
  g.point_data.push_back({"velocity_m_per_s", "Float64", 3, [&](std::ostream& o, std::size_t i, int c) {
                            put(o, (c == 0 ? p.vx : c == 1 ? p.vy : p.vz)[i]);
                          }});
  if (!p.x_ref.empty()) {  // since the last reference_positions (staged runs)
    require_sizes(n, p.x_ref.size(), "x_ref");
    g.point_data.push_back({"displacement_m", "Float64", 3, [&](std::ostream& o, std::size_t i, int c) {
                              put(o, c == 0 ? p.x[i] - p.x_ref[i] : c == 1 ? p.y[i] - p.y_ref[i] : p.z[i] - p.z_ref[i]);
                            }});
  }
  auto int_array = [&](const std::string& name, auto v) {
    if (v.empty()) return;  // optional columns
    require_sizes(n, v.size(), name.c_str());
    g.point_data.push_back({name, "Int64", 1, [v](std::ostream& o, std::size_t i, int) {
                              put(o, static_cast<std::int64_t>(v[i]));
                            }});
  };
  int_array("cluster_id", p.cluster);
  int_array("id", p.id);
  int_array("material", p.material);
  write_grid(path, g);
}

void write_contacts_vtu(const std::string& path, const ContactLines& c) {
  const std::size_t n = c.size();
  require_sizes(n, c.end_b_m.size(), "end_b_m");
  require_sizes(n, c.normal_force_N.size(), "normal_force_N");
  require_sizes(n, c.wall.size(), "wall");
  require_sizes(n, c.kind.size(), "kind");
  Grid g;
  g.points = 2 * n;
  g.point = [&](std::size_t i) { return i % 2 ? c.end_b_m[i / 2] : c.end_a_m[i / 2]; };
  g.cell_sizes.assign(n, 2);
  g.cell_type = vtu::kLine;
  g.cell_data.push_back({"normal_force_N", "Float64", 1,
                         [&](std::ostream& o, std::size_t i, int) { put(o, c.normal_force_N[i]); }});
  g.cell_data.push_back({"kind", "Int64", 1,
                         [&](std::ostream& o, std::size_t i, int) { put(o, static_cast<std::int64_t>(c.kind[i])); }});
  g.cell_data.push_back({"wall", "Int64", 1,
                         [&](std::ostream& o, std::size_t i, int) { put(o, static_cast<std::int64_t>(c.wall[i])); }});
  write_grid(path, g);
}

std::vector<Vec3d> clip_plane_to_box(const Vec3d& point, const Vec3d& normal, const Box& box) {
  const double len = std::sqrt(dot(normal, normal));
  if (!(len > 0)) return {};
  const Vec3d n{normal[0] / len, normal[1] / len, normal[2] / len};
  const double scale = std::sqrt(dot({box.max_m[0] - box.min_m[0], box.max_m[1] - box.min_m[1],
                                      box.max_m[2] - box.min_m[2]},
                                     {box.max_m[0] - box.min_m[0], box.max_m[1] - box.min_m[1],
                                      box.max_m[2] - box.min_m[2]}));
  const double eps = 1e-12 * std::max(scale, 1e-300);
  auto corner = [&](int k) {
    return Vec3d{k & 1 ? box.max_m[0] : box.min_m[0], k & 2 ? box.max_m[1] : box.min_m[1],
                k & 4 ? box.max_m[2] : box.min_m[2]};
  };
  auto dist = [&](const Vec3d& x) {
    return dot({x[0] - point[0], x[1] - point[1], x[2] - point[2]}, n);
  };
  std::vector<Vec3d> pts;
  for (int k = 0; k < 8; ++k)
    if (std::abs(dist(corner(k))) <= eps) pts.push_back(corner(k));
  for (int k = 0; k < 8; ++k) {
    for (int axis = 0; axis < 3; ++axis) {
      const int j = k | (1 << axis);
      if (j == k) continue;  // each edge once: from the corner with the bit clear
      const Vec3d a = corner(k), b = corner(j);
      const double da = dist(a), db = dist(b);
      if (std::abs(da) <= eps || std::abs(db) <= eps || (da > 0) == (db > 0)) continue;
      const double t = da / (da - db);
      pts.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])});
    }
  }
  if (pts.size() < 3) return {};
  // Order the corners by angle around their centroid in the plane's own (u, v) basis.
  Vec3d mid{0, 0, 0};
  for (const auto& q : pts)
    for (int i = 0; i < 3; ++i) mid[i] += q[i] / static_cast<double>(pts.size());
  const Vec3d helper = std::abs(n[0]) < 0.9 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0};
  const Vec3d u = cross(n, helper), v = cross(n, u);
  auto angle = [&](const Vec3d& q) {
    const Vec3d d{q[0] - mid[0], q[1] - mid[1], q[2] - mid[2]};
    return std::atan2(dot(d, v), dot(d, u));
  };
  std::sort(pts.begin(), pts.end(), [&](const Vec3d& a, const Vec3d& b) { return angle(a) < angle(b); });
  return pts;
}

void write_walls_vtu(const std::string& path, std::span<const WallState> walls, const Box& domain) {
  std::vector<Vec3d> pts;
  std::vector<const WallState*> drawn;
  Grid g;
  for (const auto& w : walls) {
    const auto poly = clip_plane_to_box(w.point, w.normal, domain);
    if (poly.empty()) continue;
    pts.insert(pts.end(), poly.begin(), poly.end());
    g.cell_sizes.push_back(static_cast<std::int64_t>(poly.size()));
    drawn.push_back(&w);
  }
  g.points = pts.size();
  g.point = [&](std::size_t i) { return pts[i]; };
  g.cell_type = vtu::kPolygon;
  g.cell_data.push_back({"force_N", "Float64", 3,
                         [&](std::ostream& o, std::size_t i, int c) { put(o, drawn[i]->force[c]); }});
  g.cell_data.push_back({"wall_index", "Int64", 1, [&](std::ostream& o, std::size_t i, int) {
                           put(o, static_cast<std::int64_t>(drawn[i] - walls.data()));
                         }});
  write_grid(path, g);
}

void PvdSeries::add(double time_s, const std::string& file) {
  entries_.push_back({time_s, file});
  write_file_atomically(path_, [&](std::ostream& os) {
    os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
          "  <Collection>\n";
    for (const auto& e : entries_) {
      os << "    <DataSet timestep=\"";
      put(os, e.time_s);
      os << "\" group=\"\" part=\"0\" file=\"" << e.file << "\"/>\n";
    }
    os << "  </Collection>\n</VTKFile>\n";
  });
}

void write_sheets_vtu(const std::string& path, const SheetOutput& s) {
  Grid g;
  g.points = s.position.size();
  g.point = [&](std::size_t i) { return s.position[i]; };
  g.cell_sizes.assign(s.triangles.size(), 3);
  for (const auto& t : s.triangles)
    for (std::int32_t v : t) g.connectivity.push_back(v);
  g.cell_type = vtu::kTriangle;
  auto vec = [&](const char* name, const std::vector<Vec3d>& v) {
    g.point_data.push_back({name, "Float64", 3, [&v](std::ostream& o, std::size_t i, int c) { put(o, v[i][c]); }});
  };
  vec("displacement_m", s.displacement);
  vec("velocity_m_per_s", s.velocity);
  vec("contact_force_N", s.contact_force);
  g.point_data.push_back({"sheet", "Int64", 1, [&](std::ostream& o, std::size_t i, int) {
                            put(o, static_cast<std::int64_t>(s.node_sheet[i]));
                          }});
  g.cell_data.push_back({"sheet", "Int64", 1, [&](std::ostream& o, std::size_t e, int) {
                           put(o, static_cast<std::int64_t>(s.element_sheet[e]));
                         }});
  // One array per fibre family slot (families of different sheets share a slot).
  const std::size_t K = s.families;
  for (std::size_t k = 0; k < K; ++k) {
    const std::string f = "family" + std::to_string(k);
    g.cell_data.push_back({f + "_strain", "Float64", 1, [&s, k, K](std::ostream& o, std::size_t e, int) {
                             put(o, s.strain[e * K + k]);
                           }});
    g.cell_data.push_back({f + "_tension_N_per_m", "Float64", 1, [&s, k, K](std::ostream& o, std::size_t e, int) {
                             put(o, s.tension_N_per_m[e * K + k]);
                           }});
    g.cell_data.push_back({f + "_broken", "Int64", 1, [&s, k, K](std::ostream& o, std::size_t e, int) {
                             put(o, static_cast<std::int64_t>(s.broken[e * K + k]));
                           }});
  }
  write_grid(path, g);
}

VtuSeriesWriter::VtuSeriesWriter(std::string directory, bool with_contacts)
    : dir_(std::move(directory)),
      with_contacts_(with_contacts),
      particles_((std::filesystem::path(dir_) / "particles.pvd").string()),
      contacts_((std::filesystem::path(dir_) / "contacts.pvd").string()),
      walls_((std::filesystem::path(dir_) / "walls.pvd").string()),
      sheets_((std::filesystem::path(dir_) / "sheets.pvd").string()) {
  std::filesystem::create_directories(dir_);
}

void VtuSeriesWriter::write(std::int64_t step, double time_s, const ParticleView& particles,
                            const ContactLines& contacts, std::span<const WallState> walls,
                            const Box& domain, const SheetOutput* sheets) {
  char tag[32];
  std::snprintf(tag, sizeof tag, "%010lld.vtu", static_cast<long long>(step));
  auto emit = [&](PvdSeries& series, const std::string& kind, auto&& writer) {
    const std::string file = kind + "_" + tag;
    writer((std::filesystem::path(dir_) / file).string());
    series.add(time_s, file);
  };
  emit(particles_, "particles", [&](const std::string& p) { write_particles_vtu(p, particles); });
  if (with_contacts_) emit(contacts_, "contacts", [&](const std::string& p) { write_contacts_vtu(p, contacts); });
  if (!walls.empty()) emit(walls_, "walls", [&](const std::string& p) { write_walls_vtu(p, walls, domain); });
  if (sheets && sheets->size() > 0) emit(sheets_, "sheets", [&](const std::string& p) { write_sheets_vtu(p, *sheets); });
}

}  // namespace voidspan::dem::io
