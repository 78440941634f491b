#include "dem_fem/support/elastic_support.h"

#include <algorithm>
#include <numeric>

#include "dem_fem/core/added_forces.h"
#include "dem_fem/core/archive.h"
#include "dem_fem/core/simulation_state.h"
#include "dem_fem/def/scene_def.h"
#include "dem_fem/store/pair_store.h"

namespace voidspan::dem {

namespace {

/// Moves the lowered supports' z_0 to this step's value and books the ledger's two terms
/// of a moving anchor (header): the springs' energy change at unchanged positions (the
/// work), and the centring of the sum by parts, -k dt/2 (z_0^n - z_0^{n-1}) u^{n-1/2}.
void lower_anchors(SimulationState& s) {
  SupportStore& sup = s.support;
  const ParticleStore& p = s.p;
  double work = 0.0, centring = 0.0;
  for (std::size_t k = 0; k < sup.size(); ++k) {
    if (sup.rate[k] == 0.0 || sup.z0[k] <= sup.floor[k]) continue;  // not lowered, or arrived
    const std::uint32_t i = sup.sphere[k];
    const double c0 = sup.z0[k], c1 = std::max(sup.floor[k], c0 - sup.rate[k] * s.dt);
    sup.z0[k] = c1;
    const double z = p.z[i], zp = z - s.dt * p.vz[i], dc = c1 - c0;
    // U = k/4 ((z^n - c)^2 + (z^{n-1} - c)^2), taken at c1 minus at c0
    work += 0.5 * sup.k[k] * dc * (dc + 2.0 * c0 - z - zp);
    centring -= 0.5 * sup.k[k] * s.dt * dc * p.vz[i];
  }
  if (s.ledger) {
    sup.work += work;
    sup.centring += centring;
  }
}

void support_stage(SimulationState& s) {
  SupportStore& sup = s.support;
  if (sup.lowering()) lower_anchors(s);
  SphereForceInbox& in = s.inboxes[sup.inbox];
  in.clear();
  const ParticleStore& p = s.p;
  double booked = 0.0;
  for (std::size_t k = 0; k < sup.size(); ++k) {
    const std::uint32_t i = sup.sphere[k];
    in.push(i, 0.0, 0.0, -sup.k[k] * (p.z[i] - sup.z0[k]), 0.0, 0.0, 0.0);
    booked += sup.k[k] * p.vz[i] * p.vz[i];
  }
  if (s.ledger) sup.centring += 0.5 * s.dt * s.dt * booked;
  in.index_blocks((p.size() + kScatterBlock - 1) / kScatterBlock, kScatterBlock);
}

void describe_support(Archive& a, SimulationState& s) {
  a.vec(s.support.sphere);
  a.vec(s.support.z0);
  a.vec(s.support.k);
  a.value(s.support.centring);
  // The lowering state; absent from checkpoints written before lower_support existed.
  if (a.reading() && a.done()) return;
  a.vec(s.support.rate);
  a.vec(s.support.floor);
  a.value(s.support.work);
  if (a.reading() && !s.support.rate.empty() &&
      (s.support.rate.size() != s.support.size() || s.support.floor.size() != s.support.size()))
    throw SceneError(a.what() + ": the support lowering does not match the supports (corrupt file)");
}

/// New indices, dropped spheres' springs removed, re-sorted by sphere (the inbox order).
void remap_support(SimulationState& s, const std::vector<std::uint32_t>&, const std::vector<std::uint32_t>& inv) {
  SupportStore& sup = s.support;
  std::vector<std::uint32_t> idx;
  for (std::size_t k = 0; k < sup.size(); ++k)
    if (inv[sup.sphere[k]] != kDroppedSphere) idx.push_back(static_cast<std::uint32_t>(k));
  std::sort(idx.begin(), idx.end(), [&](std::uint32_t a, std::uint32_t b) { return inv[sup.sphere[a]] < inv[sup.sphere[b]]; });
  SupportStore out;
  for (std::uint32_t k : idx) {
    out.sphere.push_back(inv[sup.sphere[k]]);
    out.z0.push_back(sup.z0[k]);
    out.k.push_back(sup.k[k]);
    if (sup.lowering()) {
      out.rate.push_back(sup.rate[k]);
      out.floor.push_back(sup.floor[k]);
    }
  }
  sup.sphere.swap(out.sphere);
  sup.z0.swap(out.z0);
  sup.k.swap(out.k);
  sup.rate.swap(out.rate);
  sup.floor.swap(out.floor);
}

}  // namespace

void build_elastic_support(SimulationState& s, const std::vector<std::int32_t>& source_of_sphere) {
  SupportStore& sup = s.support;
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    const auto src = source_of_sphere[i];
    if (src < 0) continue;
    const ParticleSourceDef& d = s.def.sources[static_cast<std::size_t>(src)];
    if (!d.elastic_support) continue;
    const ElasticSupportDef& e = *d.elastic_support;
    const double area = e.tributary_area_m2.value_or(d.spacing_m * d.spacing_m);
    sup.sphere.push_back(static_cast<std::uint32_t>(i));
    sup.z0.push_back(s.p.z[i]);
    sup.k.push_back(e.modulus_Pa * area / e.thickness_m);
  }
  bool any = false;
  for (const ParticleSourceDef& d : s.def.sources) any = any || d.elastic_support.has_value();
  if (!any) return;  // a scene without supports registers nothing
  sup.inbox = register_force_inbox(s, "support");
  s.sections.push_back({"support", &describe_support});
  s.sphere_keyed.push_back({"support", &remap_support});
  sup.centring = -support_centring(s);  // the start term of the sum by parts (0 at rest)
}

std::int64_t lower_supports(SimulationState& s, const RegionDef& region, std::int32_t material, double speed,
                            double depth) {
  SupportStore& sup = s.support;
  const ParticleStore& p = s.p;
  std::int64_t n = 0;
  for (std::size_t k = 0; k < sup.size(); ++k) {
    const std::uint32_t i = sup.sphere[k];
    if ((material >= 0 && p.material[i] != material) || !region.contains(p.x[i], p.y[i], p.z[i])) continue;
    if (!sup.lowering()) {
      sup.rate.assign(sup.size(), 0.0);
      sup.floor = sup.z0;
    }
    sup.rate[k] = speed;
    sup.floor[k] = sup.z0[k] - depth;
    ++n;
  }
  return n;
}

void add_support_stage(SimulationState& s) {
  for (const ParticleSourceDef& d : s.def.sources)
    if (d.elastic_support) {
      s.stages.add("support", &support_stage);
      return;
    }
}

double support_elastic_energy(const SimulationState& s) {
  const SupportStore& sup = s.support;
  double e = 0.0;
  for (std::size_t k = 0; k < sup.size(); ++k) {
    const std::uint32_t i = sup.sphere[k];
    const double d1 = s.p.z[i] - sup.z0[k], d0 = d1 - s.dt * s.p.vz[i];
    e += 0.25 * sup.k[k] * (d1 * d1 + d0 * d0);
  }
  return e;
}

double support_centring(const SimulationState& s) {
  const SupportStore& sup = s.support;
  double pending = 0.0;
  for (std::size_t k = 0; k < sup.size(); ++k) {
    const std::uint32_t i = sup.sphere[k];
    const double dN = s.p.z[i] - s.dt * s.p.vz[i] - sup.z0[k];
    pending += sup.k[k] * dN * s.p.vz[i];
  }
  return sup.centring - 0.5 * s.dt * pending;
}

double support_force_sum(const SimulationState& s) {
  const SupportStore& sup = s.support;
  double f = 0.0;
  for (std::size_t k = 0; k < sup.size(); ++k) f -= sup.k[k] * (s.p.z[sup.sphere[k]] - sup.z0[k]);
  return f;
}

}  // namespace voidspan::dem
