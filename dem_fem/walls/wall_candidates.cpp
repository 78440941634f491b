#include "dem_fem/walls/wall_candidates.h"

#include "dem_fem/core/simulation_state.h"

namespace voidspan::dem {

void build_wall_candidates(SimulationState& s) {
  if (s.walls.size() == 0) return;
  WallContactStore old = std::move(s.wall_contacts);
  WallContactStore& wc = s.wall_contacts;
  wc = WallContactStore{};
  const ParticleStore& p = s.p;
  const double skin = s.neighbors.skin;
  std::size_t o = 0;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    if (p.inv_mass[i] == 0.0) continue;
    for (std::uint32_t w = 0; w < s.walls.size(); ++w) {
      const auto& pt = s.walls.point[w];
      const auto& nv = s.walls.normal[w];
      const double gap = (p.x[i] - pt[0]) * nv[0] + (p.y[i] - pt[1]) * nv[1] + (p.z[i] - pt[2]) * nv[2] - p.radius[i];
      if (gap >= skin) continue;
      wc.p.push_back(i);
      wc.w.push_back(w);
      double hx = 0, hy = 0, hz = 0;
      std::uint8_t st = 0;
      while (o < old.size() && (old.p[o] < i || (old.p[o] == i && old.w[o] < w))) ++o;
      if (o < old.size() && old.p[o] == i && old.w[o] == w) {
        hx = old.xix[o];
        hy = old.xiy[o];
        hz = old.xiz[o];
        st = old.state[o];
      }
      wc.xix.push_back(hx);
      wc.xiy.push_back(hy);
      wc.xiz.push_back(hz);
      wc.state.push_back(st);
    }
  }
  const std::size_t n = wc.p.size();
  for (auto* a : {&wc.fx, &wc.fy, &wc.fz, &wc.tx, &wc.ty, &wc.tz}) a->assign(n, 0.0);
}

}  // namespace voidspan::dem
