#include "dem_fem/diagnostics/domain_check.h"

#include <algorithm>
#include <sstream>

#include "dem_fem/neighbors/spatial_sort.h"
#include "dem_fem/particles/permute.h"
#include "dem_fem/scene/errors.h"
#include "dem_fem/scene/simulation_state.h"

namespace voidspan::dem {

namespace {

bool outside(const SimulationState& s, std::size_t i) {
  const double c[3] = {s.p.x[i], s.p.y[i], s.p.z[i]};
  for (int a = 0; a < 3; ++a)
    if (!(c[a] >= s.domain_min[a] && c[a] <= s.domain_max[a])) return true;
  return false;
}

/// Removes the listed spheres (and whole clusters of listed members).
void remove_spheres(SimulationState& s, const std::vector<std::size_t>& gone) {
  std::vector<std::uint8_t> drop(s.p.size(), 0), drop_cluster(s.clusters.size(), 0);
  for (std::size_t i : gone) {
    drop[i] = 1;
    if (s.p.cluster[i] >= 0) drop_cluster[static_cast<std::size_t>(s.p.cluster[i])] = 1;
  }
  ClusterStore& cs = s.clusters;
  std::vector<std::uint32_t> keep_c, new_index(cs.size(), 0);
  for (std::size_t c = 0; c < cs.size(); ++c) {
    if (drop_cluster[c]) {
      for (std::size_t m = cs.member_begin[c]; m < cs.member_begin[c + 1]; ++m) drop[m] = 1;
      continue;
    }
    new_index[c] = static_cast<std::uint32_t>(keep_c.size());
    keep_c.push_back(static_cast<std::uint32_t>(c));
  }
  std::vector<std::uint32_t> order;
  std::array<std::size_t, SphereRanges::kCount + 1> begin{};
  for (int r = 0; r < SphereRanges::kCount; ++r) {
    begin[static_cast<std::size_t>(r)] = order.size();
    for (std::size_t i = s.ranges.first(r); i < s.ranges.last(r); ++i)
      if (!drop[i]) order.push_back(static_cast<std::uint32_t>(i));
  }
  begin[SphereRanges::kCount] = order.size();
  if (cs.size() > 0) {
    std::vector<double> ox, oy, oz;
    std::vector<std::uint32_t> mb{static_cast<std::uint32_t>(begin[SphereRanges::kMembers])};
    const std::size_t base = cs.member_begin[0];
    for (std::uint32_t c : keep_c) {
      for (std::size_t m = cs.member_begin[c]; m < cs.member_begin[c + 1]; ++m) {
        ox.push_back(cs.ox[m - base]);
        oy.push_back(cs.oy[m - base]);
        oz.push_back(cs.oz[m - base]);
      }
      mb.push_back(mb.back() + cs.member_begin[c + 1] - cs.member_begin[c]);
    }
    gather_store(cs, keep_c);
    cs.ox.swap(ox);
    cs.oy.swap(oy);
    cs.oz.swap(oz);
    cs.member_begin.swap(mb);
  }
  apply_sphere_order(s, order);
  for (std::size_t i = begin[SphereRanges::kMembers]; i < s.p.size(); ++i)
    s.p.cluster[i] = static_cast<std::int32_t>(new_index[static_cast<std::size_t>(s.p.cluster[i])]);
  s.ranges.begin = begin;
  s.neighbors.rebuild_requested = true;
}

}  // namespace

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
