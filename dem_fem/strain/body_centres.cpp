#include "dem_fem/strain/body_centres.h"

#include <algorithm>

namespace voidspan::dem::strain {

BodyCentres body_centres(const Simulation& sim, std::optional<std::int32_t> material) {
  const ParticleView p = particles(sim);
  const ClusterView c = clusters(sim);
  struct Entry {
    BodyCentres::Key key;
    Vec3d x;
    std::int32_t material;
  };
  std::vector<Entry> e;
  e.reserve(p.size());
  std::vector<std::int32_t> cluster_material(c.size(), -1);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.cluster[i] >= 0) {
      auto& m = cluster_material[static_cast<std::size_t>(p.cluster[i])];
      if (m < 0) m = p.material[i];
    } else {
      e.push_back({{false, p.id[i]}, {p.x[i], p.y[i], p.z[i]}, p.material[i]});
    }
  }
  for (std::size_t k = 0; k < c.size(); ++k) e.push_back({{true, c.id[k]}, {c.x[k], c.y[k], c.z[k]}, cluster_material[k]});
  if (material) std::erase_if(e, [&](const Entry& x) { return x.material != *material; });
  std::sort(e.begin(), e.end(), [](const Entry& a, const Entry& b) { return a.key < b.key; });
  BodyCentres out;
  for (const auto& x : e) {
    out.key.push_back(x.key);
    out.position.push_back(x.x);
    out.material.push_back(x.material);
  }
  return out;
}

BodyCentres inside(const BodyCentres& b, const Region& region) {
  BodyCentres out;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (region.contains(b.position[i])) {
      out.key.push_back(b.key[i]);
      out.position.push_back(b.position[i]);
      out.material.push_back(b.material[i]);
    }
  return out;
}

MatchedCentres match(const BodyCentres& ref, const BodyCentres& now) {
  MatchedCentres m;
  std::size_t j = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    while (j < now.size() && now.key[j] < ref.key[i]) {
      ++m.only_in_current;
      ++j;
    }
    if (j < now.size() && now.key[j] == ref.key[i]) {
      m.reference.push_back(ref.position[i]);
      m.current.push_back(now.position[j]);
      ++j;
    } else {
      ++m.only_in_reference;
    }
  }
  m.only_in_current += now.size() - j;
  return m;
}

}  // namespace voidspan::dem::strain
