#include "dem_fem/diagnostics/domain_check.h"

#include <algorithm>
#include <sstream>

#include "dem_fem/diagnostics/energy.h"
#include "dem_fem/neighbors/spatial_sort.h"
#include "dem_fem/model/permute.h"
#include "dem_fem/def/errors.h"
#include "dem_fem/core/simulation_state.h"

namespace voidspan::dem {

namespace {

bool outside(const SimulationState& s, std::size_t i) {
  const double c[3] = {s.p.x[i], s.p.y[i], s.p.z[i]};
  for (int a = 0; a < 3; ++a)
    if (!(c[a] >= s.domain_min[a] && c[a] <= s.domain_max[a])) return true;
  return false;
}

}  // namespace

void remove_spheres(SimulationState& s, const std::vector<std::size_t>& gone) {
  std::vector<std::uint8_t> drop(s.p.size(), 0), drop_cluster(s.clusters.size(), 0);
  for (std::size_t i : gone) {
    drop[i] = 1;
    if (s.p.cluster[i] >= 0) drop_cluster[static_cast<std::size_t>(s.p.cluster[i])] = 1;
  }
  // The work gravity did on them stays in the ledger (energy.cpp: W_g = Phi + offset).
  for (std::size_t i = 0; i < s.ranges.last(SphereRanges::kVertical); ++i)
    if (drop[i]) s.energy.gravity_offset += gravity_term_of_sphere(s, i);
  for (std::size_t c = 0; c < s.clusters.size(); ++c)
    if (drop_cluster[c]) s.energy.gravity_offset += gravity_term_of_cluster(s, c);
  const ClusterStore& cs = s.clusters;
  std::vector<std::uint32_t> keep_c;
  for (std::size_t c = 0; c < cs.size(); ++c)
    if (!drop_cluster[c]) keep_c.push_back(static_cast<std::uint32_t>(c));
  std::array<std::vector<std::uint32_t>, SphereRanges::kMembers> keep;
  for (int r = 0; r < SphereRanges::kMembers; ++r)
    for (std::size_t i = s.ranges.first(r); i < s.ranges.last(r); ++i)
      if (!drop[i]) keep[static_cast<std::size_t>(r)].push_back(static_cast<std::uint32_t>(i));
  apply_body_order(s, keep, keep_c);
}

void domain_check_stage(SimulationState& s) {
  if (!s.left_domain) return;
  s.left_domain = false;
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < s.p.size(); ++i)
    if (outside(s, i) && s.p.inv_mass[i] > 0) out.push_back(i);
  if (out.empty()) return;
  std::ostringstream ids;
  for (std::size_t k = 0; k < out.size() && k < 20; ++k) ids << ' ' << s.cold.id[out[k]];
  if (out.size() > 20) ids << " ... (" << out.size() << " in all)";
  std::ostringstream msg;
  msg << "step " << s.step << ": sphere id(s)" << ids.str() << " left the domain [" << s.domain_min[0] << ", "
      << s.domain_max[0] << "] x [" << s.domain_min[1] << ", " << s.domain_max[1] << "] x [" << s.domain_min[2] << ", "
      << s.domain_max[2] << "]";
  switch (s.leave_policy) {
    case DomainDef::LeavePolicy::error:
      throw SimulationFailure(msg.str() + " (policy \"error\"; set /domain/leave_policy to warn or remove)");
    case DomainDef::LeavePolicy::warn: {
      // Warn once per sphere: the flag stays set while it is outside.
      std::vector<std::size_t> fresh;
      for (std::size_t i : out)
        if (s.warned_ids.insert(s.cold.id[i]).second) fresh.push_back(i);
      if (!fresh.empty()) s.warnings.push_back(msg.str() + " (policy \"warn\": kept)");
      s.left_domain = true;  // keep checking while outside
      break;
    }
    case DomainDef::LeavePolicy::remove:
      s.warnings.push_back(msg.str() + " (policy \"remove\": removed)");
      remove_spheres(s, out);
      break;
  }
}

}  // namespace voidspan::dem
