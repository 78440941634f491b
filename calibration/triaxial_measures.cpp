// Sample measures of a triaxial box (docs/triaxial.md §Measures): wall stresses, the
// Love-Weber average stress from the contacts, porosity with the clusters' union
// volumes, raw and mechanical coordination.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "calibration/control_volume.h"
#include "calibration/errors.h"
#include "calibration/triaxial_dem.h"
#include "dem_fem/diagnostics/box_cut_volume.h"
#include "dem_fem/scene/simulation.h"

namespace voidspan::calib {

using dem::ContactKind;
using dem::ContactRecord;

namespace {

/// Box faces in the order walls() reports them: xmin, xmax, ymin, ymax, zmin, zmax.
constexpr std::size_t kFaces = 6;

}  // namespace

SampleMeasures measure_sample(const dem::Simulation& sim, double density, double target_Pa) {
  SampleMeasures m;
  const auto ws = dem::walls(sim);
  if (ws.size() < kFaces) throw RunFailure("triaxial: the box has fewer than six faces");
  const double lx = ws[1].point[0] - ws[0].point[0];
  const double ly = ws[3].point[1] - ws[2].point[1];
  const double lz = ws[5].point[2] - ws[4].point[2];
  m.volume_m3 = lx * ly * lz;
  m.height_m = lz;
  m.sigma_lateral_Pa = 0.25 * (ws[0].stress_Pa + ws[1].stress_Pa + ws[2].stress_Pa + ws[3].stress_Pa);
  m.sigma_axial_Pa = 0.5 * (ws[4].stress_Pa + ws[5].stress_Pa);
  for (std::size_t f = 0; f < kFaces; ++f)
    if (ws[f].control == dem::WallControlDef::Mode::stress)
      m.max_face_error = std::max(m.max_face_error, std::abs(ws[f].stress_Pa - target_Pa) / target_Pa);

  const dem::ParticleView p = dem::particles(sim);
  const dem::ClusterView c = dem::clusters(sim);
  // Solid volume: a cluster's union volume is its mass / density (the engine's masses
  // come from the exact union, cluster_properties.h); free spheres count whole.
  double solid = 0.0;
  for (std::size_t k = 0; k < c.size(); ++k) solid += c.mass[k] / density;
  std::int64_t max_id = 0;
  std::size_t free_spheres = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    max_id = std::max(max_id, p.id[i]);
    if (p.cluster[i] < 0) {
      solid += 4.0 / 3.0 * std::numbers::pi * p.radius[i] * p.radius[i] * p.radius[i];
      ++free_spheres;
    }
  }
  m.porosity = 1.0 - solid / m.volume_m3;
  m.coordination_raw = dem::coordination_number(sim);

  // Bodies: clusters 0..C-1, then the free spheres C.. (by sphere index).
  std::vector<std::int32_t> index_of(static_cast<std::size_t>(max_id) + 1, -1);
  for (std::size_t i = 0; i < p.size(); ++i) index_of[static_cast<std::size_t>(p.id[i])] = static_cast<std::int32_t>(i);
  std::vector<std::int32_t> body_of(p.size());
  std::int32_t next_free = static_cast<std::int32_t>(c.size());
  for (std::size_t i = 0; i < p.size(); ++i) body_of[i] = p.cluster[i] >= 0 ? p.cluster[i] : next_free++;
  const std::size_t bodies = c.size() + free_spheres;
  auto centre = [&](std::size_t i) -> dem::Vec3d {
    if (p.cluster[i] >= 0) {
      const auto k = static_cast<std::size_t>(p.cluster[i]);
      return {c.x[k], c.y[k], c.z[k]};
    }
    return {p.x[i], p.y[i], p.z[i]};
  };

  std::vector<int> per_body(bodies, 0);
  std::array<double, 9> s{};
  for (const ContactRecord& r : dem::contacts(sim)) {
    const std::int32_t ia = index_of[static_cast<std::size_t>(r.id_a)];
    if (ia < 0) continue;
    const dem::Vec3d xa = centre(static_cast<std::size_t>(ia));
    dem::Vec3d xb;
    if (r.kind == ContactKind::particle_particle) {
      const std::int32_t ib = index_of[static_cast<std::size_t>(r.id_b)];
      if (ib < 0) continue;
      xb = centre(static_cast<std::size_t>(ib));
      ++per_body[static_cast<std::size_t>(body_of[static_cast<std::size_t>(ia)])];
      ++per_body[static_cast<std::size_t>(body_of[static_cast<std::size_t>(ib)])];
    } else {
      xb = r.point;  // a wall (or sheet) is the body b with its centre at the contact point
    }
    // Compression positive: sigma = (1/V) sum l (x) f, l from body a to body b and f the
    // force on b (fem-dem §3.7 with the sign flipped from yade's tension-positive form).
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) s[3 * i + j] += r.force[i] * (xb[j] - xa[j]);
  }
  for (double& v : s) v /= m.volume_m3;
  m.love_weber_Pa = s;

  // Mechanical coordination (Thornton 2000): Z_m = (2C - N1) / (N - N0 - N1), the
  // rattlers (bodies with 0 or 1 particle contacts) removed with their contacts.
  std::int64_t twice_c = 0, n0 = 0, n1 = 0;
  for (int k : per_body) {
    twice_c += k;
    n0 += k == 0;
    n1 += k == 1;
  }
  const auto active = static_cast<std::int64_t>(bodies) - n0 - n1;
  m.coordination_mechanical = active > 0 ? static_cast<double>(twice_c - n1) / static_cast<double>(active) : 0.0;
  return m;
}

double inner_porosity(const dem::Simulation& sim, double density, double inset_D) {
  const auto ws = dem::walls(sim);
  if (ws.size() < kFaces) throw RunFailure("triaxial: the box has fewer than six faces");
  double d_max = 0.0;
  for (double r : dem::particles(sim).radius) d_max = std::max(d_max, 2.0 * r);
  const double inset = inset_D * d_max;
  dem::AxisBox box;
  for (std::size_t a = 0; a < 3; ++a) {
    box.lo[a] = ws[2 * a].point[a] + inset;
    box.hi[a] = ws[2 * a + 1].point[a] - inset;
    if (!(box.hi[a] > box.lo[a])) {
      std::ostringstream o;
      o << "the inner control volume is empty: the box is " << ws[2 * a + 1].point[a] - ws[2 * a].point[a]
        << " m wide along axis " << a << " and the inset " << inset_D << " x " << d_max
        << " m (largest member diameter) from each face; lower it (0 = the whole box)";
      throw CalibInputError("measures.porosity_inset_D", o.str());
    }
  }
  return box_porosity(sim, density, box);
}

}  // namespace voidspan::calib
