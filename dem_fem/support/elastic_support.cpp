#include "dem_fem/support/elastic_support.h"

#include <algorithm>
#include <numeric>

#include "dem_fem/core/added_forces.h"
#include "dem_fem/core/archive.h"
#include "dem_fem/core/simulation_state.h"
#include "dem_fem/store/pair_store.h"

namespace voidspan::dem {

namespace {

void support_stage(SimulationState& s) {
  SupportStore& sup = s.support;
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
  }
  sup.sphere.swap(out.sphere);
  sup.z0.swap(out.z0);
  sup.k.swap(out.k);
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
