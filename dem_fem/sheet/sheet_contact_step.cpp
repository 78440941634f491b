#include "dem_fem/sheet/sheet_contact_step.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dem_fem/sheet/sheet_contact_energy.h"
#include "dem_fem/sheet/sheet_contact_law.h"
#include "dem_fem/sheet/sheet_contact_select.h"

namespace voidspan::dem {

using namespace scv;

namespace {

constexpr double kPi = 3.14159265358979323846;
/// Below this many spheres near the sheet the step runs on one thread (a parallel region
/// costs more than the work). Results are the same either way.
constexpr std::size_t kParallelMinSpheres = 64;

struct StepContext {
  const SheetTopology& topo;
  const SheetNodesView& nodes;
  std::span<const SheetProps> sheets;
  const SheetSpheresView& spheres;
  const SheetBroadPhase& bp;
  double dt;
  const SheetContactParams& params;
  const SheetContactStore& old;
  SheetContactWork& work;
};

void check_inputs(const SheetTopology& topo, const SheetNodesView& nodes, std::span<const SheetProps> sheets,
                  const SheetSpheresView& sp, const SheetBroadPhase& bp) {
  const std::size_t nn = nodes.size(), ns = sp.size();
  for (std::size_t a : {nodes.y.size(), nodes.z.size(), nodes.vx.size(), nodes.vy.size(), nodes.vz.size()})
    if (a != nn) throw std::invalid_argument("sheet contact: node arrays differ in length");
  if (nn != topo.n_nodes)
    throw std::invalid_argument("sheet contact: " + std::to_string(nn) + " nodes given, topology has " +
                                std::to_string(topo.n_nodes));
  for (std::size_t a : {sp.y.size(), sp.z.size(), sp.radius.size(), sp.vx.size(), sp.vy.size(), sp.vz.size(),
                        sp.wx.size(), sp.wy.size(), sp.wz.size()})
    if (a != ns) throw std::invalid_argument("sheet contact: sphere arrays differ in length");
  for (std::uint32_t s : topo.tri_sheet)
    if (s >= sheets.size()) throw std::invalid_argument("sheet contact: triangle of sheet " + std::to_string(s) +
                                                        " but only " + std::to_string(sheets.size()) + " sheets");
  for (std::size_t i = 0; i < sheets.size(); ++i) {
    const SheetProps& p = sheets[i];
    // k_t divides the slip work and the spring energy; tan(delta) must be finite.
    if (!(p.thickness >= 0.0) || !(p.e_ni >= 0.0) || !(p.e_ti > 0.0) || !(p.delta_upper >= 0.0) ||
        !(p.delta_upper < 1.5707963267948966) || !(p.delta_lower >= 0.0) || !(p.delta_lower < 1.5707963267948966))
      throw std::invalid_argument("sheet contact: sheet " + std::to_string(i) +
                                  " needs thickness >= 0 m, E_ni >= 0, E_ti > 0 N/m^3 and 0 <= delta < 90 deg");
  }
  if (!bp.built || bp.sx0.size() != ns || bp.nx0.size() != nn)
    throw std::invalid_argument("sheet contact: broad phase not built for these spheres and nodes");
}

V3 sheet_point_velocity(const SheetCandidate& c, const SheetNodesView& nodes) {
  V3 v{};
  for (int i = 0; i < c.n_nodes; ++i) v = v + c.w[i] * nodes.vel(c.nodes[i]);
  return v;
}

void write_slot(SheetContactStore& st, std::size_t k, const SheetCandidate& c, std::uint32_t sphere,
                const SheetLawResult& r, double kn, double kt, std::uint32_t age) {
  st.sphere[k] = sphere;
  st.sheet[k] = c.sheet;
  st.feature[k] = c.feature;
  st.age[k] = age;
  st.side[k] = c.side;
  st.sliding[k] = r.sliding ? 1 : 0;
  st.nx[k] = c.n.x;
  st.ny[k] = c.n.y;
  st.nz[k] = c.n.z;
  st.ftx[k] = r.ft.x;
  st.fty[k] = r.ft.y;
  st.ftz[k] = r.ft.z;
  st.qx[k] = c.q.x;
  st.qy[k] = c.q.y;
  st.qz[k] = c.q.z;
  st.w0[k] = c.w[0];
  st.w1[k] = c.w[1];
  st.w2[k] = c.w[2];
  st.un[k] = c.un;
  st.kn[k] = kn;
  st.kt[k] = kt;
  st.fx[k] = r.f.x;
  st.fy[k] = r.f.y;
  st.fz[k] = r.f.z;
}

/// The centre crossed the sheet near the feature of candidate cd since the step of its
/// previous slot o (SheetContactFlip): the normal turned by more than 90 degrees in one
/// step, or, at an edge or node (unsigned distance), the side changed while the centre
/// was inside the sheet's material (d < e/2: overlap > R). A sphere rolling round a free
/// border or over a ridge keeps d ~ R + e/2 and turns its normal a little per step.
bool passed_through(const SheetCandidate& cd, const SheetContactStore& old, std::uint32_t o,
                    const SheetTopology& topo, double half_thickness) {
  if (cd.n.x * old.nx[o] + cd.n.y * old.ny[o] + cd.n.z * old.nz[o] < 0.0) return true;
  return topo.kind(cd.feature) != SheetFeatureKind::kFace && cd.side != old.side[o] && cd.d < half_thickness;
}

/// Everything of broad-phase sphere k: writes only its own ranges of the work buffers
/// (candidates and staging at its pair offset, `handled` of its old slots, sums[k]).
void process_sphere(const StepContext& x, std::size_t k) {
  const SheetBroadPhase& bp = x.bp;
  const SheetContactStore& old = x.old;
  SheetContactWork& w = x.work;
  const std::uint32_t s = bp.sphere[k], b = bp.begin[k], e = bp.begin[k + 1];
  const V3 c = x.spheres.pos(s), v = x.spheres.vel(s), om = x.spheres.spin(s);
  const double R = x.spheres.radius[s];
  const auto range = std::equal_range(old.sphere.begin(), old.sphere.end(), s);
  const auto o0 = static_cast<std::uint32_t>(range.first - old.sphere.begin());
  const auto o1 = static_cast<std::uint32_t>(range.second - old.sphere.begin());

  // §2.1 narrow phase on every candidate triangle, keeping those that overlap.
  SheetCandidate* cand = &w.cand[b];
  std::uint32_t m = 0;
  for (std::uint32_t j = b; j < e; ++j) {
    const std::uint32_t t = bp.tri[j];
    const double reach = R + 0.5 * x.sheets[x.topo.tri_sheet[t]].thickness;
    auto held = [&](std::uint32_t, V3 nt) { return held_face_side(old, o0, o1, x.topo, t, nt, c); };
    if (make_sheet_candidate(x.topo, x.nodes, t, c, reach, held, cand[m]) && cand[m].un > 0.0) ++m;
  }
  m = select_sheet_contacts(cand, m, x.params.shadow_tol_rel);  // §2.3
  std::uint8_t* used = w.handled.data() + o0;
  match_sheet_slots(cand, m, old, o0, o1, x.topo, x.params.match_radius_rel * R, &w.match[b], used,
                    &w.by_feature[b]);  // §2.6

  SheetSphereSums sum{};
  sum.flip = kNoFlip;
  const double area = kPi * R * R;  // S = pi D^2 / 4 of the member sphere (physics.md decision 5)
  for (std::uint32_t j = 0; j < m; ++j) {
    const SheetCandidate& cd = cand[j];
    const SheetProps& sp = x.sheets[cd.sheet];
    const double kn = sp.e_ni * area, kt = sp.e_ti * area;
    // §2.5: particle contact point x_c = c - (R - U_n/2) n and its velocity; sheet point
    // velocity with the weights of the force split.
    const V3 r = -(R - 0.5 * cd.un) * cd.n;
    const V3 v_rel = (v + cross(om, r)) - sheet_point_velocity(cd, x.nodes);
    const double mu = cd.side > 0 ? w.mu_upper[cd.sheet] : w.mu_lower[cd.sheet];
    const std::uint32_t o = w.match[b + j];
    V3 ft_old{};
    double kt_old = kt;
    std::uint32_t age = 0;
    if (o != kNoSlot) {
      if (sum.flip == kNoFlip && passed_through(cd, old, o, x.topo, 0.5 * sp.thickness)) sum.flip = j;
      age = old.age[o] + 1;
      kt_old = old.kt[o];
      if (x.params.reset_tangential_on_feature_change && !w.by_feature[b + j]) {
        sum.friction += sheet_slot_tangential_energy(old, o);  // the broken variant still balances
      } else {
        ft_old = {old.ftx[o], old.fty[o], old.ftz[o]};
      }
      sum.centring_n += 0.5 * x.dt * sheet_slot_normal_spring_power(old, o, x.topo, x.nodes, v);
    } else {
      ++sum.created;
    }
    const SheetLawResult lr = sheet_contact_law({cd.n, cd.un, v_rel, kn, kt, mu, x.dt}, ft_old, kt_old);
    const std::size_t slot = std::size_t{b} + j;
    write_slot(w.staging, slot, cd, s, lr, kn, kt, age);
    sum.centring_n -= 0.5 * x.dt * sheet_slot_normal_spring_power(w.staging, slot, x.topo, x.nodes, v);
    const V3 tq = cross(r, lr.f);  // §2.7 moment about the sphere centre
    sum.f[0] += lr.f.x;
    sum.f[1] += lr.f.y;
    sum.f[2] += lr.f.z;
    sum.t[0] += tq.x;
    sum.t[1] += tq.y;
    sum.t[2] += tq.z;
    sum.friction += lr.heat;
    sum.centring_t += lr.centring;
    sum.sliding += lr.sliding ? 1u : 0u;
    const SheetFeatureKind kind = x.topo.kind(cd.feature);
    sum.face += kind == SheetFeatureKind::kFace ? 1u : 0u;
    sum.edge += kind == SheetFeatureKind::kEdge ? 1u : 0u;
    sum.node += kind == SheetFeatureKind::kNode ? 1u : 0u;
  }
  // §2.6: an unmatched slot is a lost contact; its spring is released as heat and its
  // normal spring books its lag (sheet_contact_energy.h).
  for (std::uint32_t o = o0; o < o1; ++o) {
    if (used[o - o0]) continue;
    used[o - o0] = 1;
    ++sum.lost;
    sum.friction += sheet_slot_tangential_energy(old, o);
    sum.centring_n += 0.5 * x.dt * sheet_slot_normal_spring_power(old, o, x.topo, x.nodes, v);
  }
  sum.count = m;
  w.sums[k] = sum;
}

/// Node side (§2.7): -w_i F of every slot gathered per node through a counting sort by
/// node (stable, so each node sums its terms in slot order).
void gather_node_forces(const SheetTopology& topo, const SheetContactStore& st, SheetContactWork& w,
                        SheetContactResult& out) {
  const std::size_t nn = topo.n_nodes, ns = st.size();
  w.node_start.assign(nn + 1, 0);
  std::uint32_t nd[3];
  for (std::size_t i = 0; i < ns; ++i) {
    const int c = topo.feature_nodes(st.feature[i], nd);
    for (int j = 0; j < c; ++j) ++w.node_start[nd[j] + 1];
  }
  std::size_t touched = 0;
  for (std::size_t v = 0; v < nn; ++v) {
    touched += w.node_start[v + 1] > 0 ? 1 : 0;
    w.node_start[v + 1] += w.node_start[v];
  }
  w.node_entry.resize(w.node_start[nn]);
  w.node_fill.assign(w.node_start.begin(), w.node_start.end() - 1);
  for (std::size_t i = 0; i < ns; ++i) {
    const int c = topo.feature_nodes(st.feature[i], nd);
    for (int j = 0; j < c; ++j) w.node_entry[w.node_fill[nd[j]]++] = static_cast<std::uint32_t>(3 * i + j);
  }
  out.node.resize(touched);
  out.nfx.resize(touched);
  out.nfy.resize(touched);
  out.nfz.resize(touched);
  std::size_t u = 0;
  for (std::size_t v = 0; v < nn; ++v)
    if (w.node_start[v + 1] > w.node_start[v]) out.node[u++] = static_cast<std::uint32_t>(v);
#pragma omp parallel for schedule(static) if (touched > 8 * kParallelMinSpheres)
  for (std::size_t q = 0; q < touched; ++q) {
    const std::uint32_t v = out.node[q];
    double f[3] = {0.0, 0.0, 0.0};
    for (std::uint32_t k = w.node_start[v]; k < w.node_start[v + 1]; ++k) {
      const std::uint32_t i = w.node_entry[k] / 3, j = w.node_entry[k] % 3;
      const double wi = j == 0 ? st.w0[i] : (j == 1 ? st.w1[i] : st.w2[i]);
      f[0] -= wi * st.fx[i];
      f[1] -= wi * st.fy[i];
      f[2] -= wi * st.fz[i];
    }
    out.nfx[q] = f[0];
    out.nfy[q] = f[1];
    out.nfz[q] = f[2];
  }
}

}  // namespace

void sheet_contact_step(const SheetTopology& topo, const SheetNodesView& nodes, std::span<const SheetProps> sheets,
                        const SheetSpheresView& spheres, const SheetBroadPhase& bp, double dt,
                        const SheetContactParams& params, SheetContactStore& slots, SheetContactWork& w,
                        SheetContactResult& out) {
  check_inputs(topo, nodes, sheets, spheres, bp);
  if (!(dt >= 0.0) || !std::isfinite(dt)) throw std::invalid_argument("sheet contact: dt must be finite and >= 0 s");
  const std::size_t np = bp.n_pairs(), nw = bp.sphere.size();
  w.cand.resize(np);
  w.match.resize(np);
  w.by_feature.resize(np);
  w.staging.resize(np);
  w.sums.resize(nw);
  w.out_begin.resize(nw + 1);
  w.handled.assign(slots.size(), 0);
  w.mu_upper.resize(sheets.size());
  w.mu_lower.resize(sheets.size());
  for (std::size_t i = 0; i < sheets.size(); ++i) {
    w.mu_upper[i] = std::tan(sheets[i].delta_upper);
    w.mu_lower[i] = std::tan(sheets[i].delta_lower);
  }

  const StepContext x{topo, nodes, sheets, spheres, bp, dt, params, slots, w};
#pragma omp parallel for schedule(dynamic, 16) if (nw > kParallelMinSpheres)
  for (std::size_t k = 0; k < nw; ++k) process_sphere(x, k);

  // Fixed-order reductions: spheres in list order, then the slots of spheres that left
  // the candidate list (a rebuild found no triangle near them) in slot order.
  SheetContactEnergy en;
  SheetContactCounts cnt;
  std::size_t with_contact = 0;
  w.out_begin[0] = 0;
  for (std::size_t k = 0; k < nw; ++k) {
    const SheetSphereSums& s = w.sums[k];
    en.friction += s.friction;
    en.centring_tangential += s.centring_t;
    en.centring_normal += s.centring_n;
    cnt.face += s.face;
    cnt.edge += s.edge;
    cnt.node += s.node;
    cnt.sliding += s.sliding;
    cnt.created += s.created;
    cnt.lost += s.lost;
    with_contact += s.count > 0 ? 1 : 0;
    w.out_begin[k + 1] = w.out_begin[k] + s.count;
  }
  for (std::size_t o = 0; o < slots.size(); ++o) {
    if (w.handled[o]) continue;
    ++cnt.lost;
    en.friction += sheet_slot_tangential_energy(slots, o);
    en.centring_normal += 0.5 * dt * sheet_slot_normal_spring_power(slots, o, topo, nodes, spheres.vel(slots.sphere[o]));
  }
  cnt.contacts = w.out_begin[nw];
  out.flips.clear();
  for (std::size_t k = 0; k < nw; ++k)
    if (w.sums[k].flip != kNoFlip) {
      const SheetCandidate& cd = w.cand[bp.begin[k] + w.sums[k].flip];
      out.flips.push_back({bp.sphere[k], cd.sheet, cd.feature});
    }

  // Compaction: the staging ranges, in sphere order, become the new slot store.
  SheetContactStore::for_each_array_pair(slots, w.staging, [&](auto& dst, const auto& src) {
    dst.resize(cnt.contacts);
    for (std::size_t k = 0; k < nw; ++k)  // 1-3 slots a sphere: a plain loop, not a memmove call
      for (std::uint32_t i = 0; i < w.sums[k].count; ++i) dst[w.out_begin[k] + i] = src[bp.begin[k] + i];
  });

  out.sphere.resize(with_contact);
  for (auto* a : {&out.fx, &out.fy, &out.fz, &out.tx, &out.ty, &out.tz}) a->resize(with_contact);
  std::size_t q = 0;
  for (std::size_t k = 0; k < nw; ++k) {
    const SheetSphereSums& s = w.sums[k];
    if (s.count == 0) continue;
    out.sphere[q] = bp.sphere[k];
    out.fx[q] = s.f[0];
    out.fy[q] = s.f[1];
    out.fz[q] = s.f[2];
    out.tx[q] = s.t[0];
    out.ty[q] = s.t[1];
    out.tz[q] = s.t[2];
    ++q;
  }
  gather_node_forces(topo, slots, w, out);
  out.energy = en;
  out.counts = cnt;
}

void add_sheet_contact_sphere_forces(const SheetContactResult& r, std::span<double> fx, std::span<double> fy,
                                     std::span<double> fz, std::span<double> tx, std::span<double> ty,
                                     std::span<double> tz) {
  for (std::size_t q = 0; q < r.sphere.size(); ++q) {
    const std::uint32_t s = r.sphere[q];
    fx[s] += r.fx[q];
    fy[s] += r.fy[q];
    fz[s] += r.fz[q];
    tx[s] += r.tx[q];
    ty[s] += r.ty[q];
    tz[s] += r.tz[q];
  }
}

void add_sheet_contact_node_forces(const SheetContactResult& r, std::span<double> fx, std::span<double> fy,
                                   std::span<double> fz) {
  for (std::size_t q = 0; q < r.node.size(); ++q) {
    const std::uint32_t v = r.node[q];
    fx[v] += r.nfx[q];
    fy[v] += r.nfy[q];
    fz[v] += r.nfz[q];
  }
}

}  // namespace voidspan::dem
