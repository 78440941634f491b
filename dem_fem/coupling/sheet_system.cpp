#include "dem_fem/coupling/sheet_system.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "dem_fem/core/added_forces.h"
#include "dem_fem/core/archive.h"
#include "dem_fem/def/errors.h"
#include "dem_fem/sheet/sheet_build.h"
#include "dem_fem/sheet/sheet_contact_geometry.h"
#include "dem_fem/sheet/sheet_supports.h"
#include "dem_fem/sheet/sheet_contact_energy.h"
#include "dem_fem/sheet/sheet_energy.h"
#include "dem_fem/sheet/sheet_error.h"
#include "dem_fem/sheet/sheet_forces.h"
#include "dem_fem/sheet/sheet_integrate.h"
#include "dem_fem/sheet/sheet_scene_def.h"
#include "dem_fem/store/pair_store.h"

namespace voidspan::dem {

void SheetSystemDeleter::operator()(SheetSystem* p) const { delete p; }

namespace {

SheetNodesView nodes_view(const SheetStore& st) {
  return SheetNodesView{st.x, st.y, st.z, st.vx, st.vy, st.vz};
}

SheetSpheresView spheres_view(const ParticleStore& p) {
  return SheetSpheresView{p.x, p.y, p.z, p.radius, p.vx, p.vy, p.vz, p.wx, p.wy, p.wz};
}

/// The contact broad phase's skin: the particles' Verlet skin (the same trade-off of
/// rebuilds against candidates), or, without particles, anything (no contact runs).
double contact_skin(const SimulationState& s) { return s.neighbors.skin > 0.0 ? s.neighbors.skin : 1e-3; }

std::string sheet_name(const SheetSystem& S, std::size_t sheet) {
  const std::string& n = S.store.sheets[sheet].name;
  return S.pointer[sheet] + (n.empty() ? std::string() : " (\"" + n + "\")");
}

// ---------------------------------------------------------------- checkpoint and remap

void describe_sheets(Archive& a, SimulationState& s) {
  SheetSystem& S = *s.sheets;
  std::uint64_t nodes = S.store.node_count(), elements = S.store.element_count();
  a.value(nodes);
  a.value(elements);
  if (a.reading() && (nodes != S.store.node_count() || elements != S.store.element_count()))
    throw SceneError(a.what() + ": the checkpoint's sheets have " + std::to_string(nodes) + " nodes and " +
                     std::to_string(elements) + " elements, the scene's " + std::to_string(S.store.node_count()) +
                     " and " + std::to_string(S.store.element_count()) + "; restart with the same /sheets");
  // The reference mesh is the scene's (parameters such as the fibre stiffness or the
  // interface may change on a restart, the mesh may not): it must come back unchanged.
  std::vector<double> ref;
  std::vector<std::int32_t> tri;
  if (a.reading()) {
    ref = S.store.x_ref;
    ref.insert(ref.end(), S.store.y_ref.begin(), S.store.y_ref.end());
    ref.insert(ref.end(), S.store.z_ref.begin(), S.store.z_ref.end());
    for (const auto* t : {&S.store.n0, &S.store.n1, &S.store.n2}) tri.insert(tri.end(), t->begin(), t->end());
  }
  S.store.for_each_array([&](auto& v) { a.vec(v); });
  if (a.reading()) {
    bool same = true;
    const std::size_t n = S.store.node_count();
    for (std::size_t i = 0; i < n && same; ++i)
      same = ref[i] == S.store.x_ref[i] && ref[n + i] == S.store.y_ref[i] && ref[2 * n + i] == S.store.z_ref[i];
    const std::size_t ne = S.store.element_count();
    for (std::size_t e = 0; e < ne && same; ++e)
      same = tri[e] == S.store.n0[e] && tri[ne + e] == S.store.n1[e] && tri[2 * ne + e] == S.store.n2[e];
    if (!same)
      throw SceneError(a.what() + ": the checkpoint's sheet mesh (reference node positions or triangles) is not the "
                                  "scene's; restart with the same /sheets/*/mesh");
    // The masses come back scaled; the factor is not stored: read it off them (a restart
    // reported 1 for an auto-scaled sheet otherwise).
    for (SheetInfo& info : S.store.sheets)
      for (std::int32_t i = info.node_first; i < info.node_first + info.node_count; ++i)
        if (S.store.area[i] > 0 && info.areal_mass_kg_per_m2 > 0) {
          info.mass_scaling = S.store.mass[i] / (info.areal_mass_kg_per_m2 * S.store.area[i]);
          break;
        }
  }
  a.vec(S.store.breaks);
  a.value(S.store.ledger);
  S.slots.for_each_array([&](auto& v) { a.vec(v); });
  a.value(S.contact_friction);
  a.value(S.contact_centring);
  a.value(S.contact_work_on_sheet);
  a.value(S.breaks_reported);
  if (a.reading()) S.bp.built = false;  // rebuilt from the restored positions: the same list
}

void remap_sheet_slots(SimulationState& s, const std::vector<std::uint32_t>& order, const std::vector<std::uint32_t>& inv) {
  SheetSystem& S = *s.sheets;
  S.contact_friction += remap_sheet_contact_spheres(S.slots, order, inv.size());
  S.bp.built = false;  // it lists old sphere indices
}

// ---------------------------------------------------------------- ledger

void add_sheet_ledger(const SimulationState& s, EnergyLedger& L) {
  SheetSystem& S = *s.sheets;  // the sums use the gather's scratch; values are not changed
  const SheetEnergy e = sheet_energy(S.store, S.gather);
  L.sheet_kinetic = e.kinetic_J;
  L.sheet_elastic = e.elastic_J;
  L.sheet_dissipation = e.ledger.damping_J + e.ledger.broken_J;
  // The reactions of the particles are internal to the coupled system: their work on
  // the nodes is taken out, what remains is the input from gravity, loads and supports.
  L.work_sheet_loads = e.ledger.work_external_J - S.contact_work_on_sheet + e.ledger.work_supports_J;
  L.sheet_contact_elastic = sheet_contact_elastic_energy(S.slots);
  L.sheet_contact_friction = S.contact_friction;
  L.contact_time_centring += S.contact_centring;
  if (s.ledger && S.contacts)
    L.contact_time_centring += sheet_contact_spring_lag(S.slots, S.topo, nodes_view(S.store), spheres_view(s.p), s.dt);
}

// ---------------------------------------------------------------- stages

const char* feature_kind_name(SheetFeatureKind k) {
  return k == SheetFeatureKind::kFace ? "face" : (k == SheetFeatureKind::kEdge ? "edge" : "node");
}

[[noreturn]] void throw_pass_through(const SimulationState& s, const SheetSystem& S, std::uint32_t sphere,
                                     std::uint32_t sheet, std::uint32_t feature, const std::string& why) {
  std::ostringstream os;
  os << "particle id " << s.cold.id[sphere] << " passed through sheet " << sheet_name(S, sheet) << " at element "
     << sheet_feature_element(S.topo, feature) << " (" << feature_kind_name(S.topo.kind(feature)) << " contact) at step "
     << s.step << " (" << why << "): reduce dt, raise the interface stiffness E_ni or thicken the sheet";
  throw SimulationFailure(os.str());
}

/// A particle has gone through the sheet when its centre is past the mid-surface of the
/// face it touches (the held side keeps pushing it the wrong way), or, at an edge or
/// node (unsigned distance), when its contact's normal reversed since the previous step
/// (SheetContactFlip): stop the run.
void check_pass_through(const SimulationState& s, const SheetSystem& S) {
  for (const SheetContactFlip& f : S.result.flips)
    throw_pass_through(s, S, f.sphere, f.sheet, f.feature,
                       "its contact went to the other side of the sheet between two steps, with the centre inside "
                       "the sheet or its normal turned by more than 90 degrees");
  const SheetContactStore& c = S.slots;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const std::uint32_t i = c.sphere[k];
    const double reach = s.p.radius[i] + 0.5 * S.props[c.sheet[k]].thickness;
    if (c.un[k] <= reach) continue;
    std::ostringstream why;
    why << "overlap " << c.un[k] << " m > radius + thickness/2 = " << reach << " m";
    throw_pass_through(s, S, i, c.sheet[k], c.feature[k], why.str());
  }
}

/// The contact code's parallel loops take the default team size (they were written
/// without the engine); the run's thread count must bound them, or a 1-thread run on a
/// shared machine spins a second thread in every barrier (measured: 97 % of the step).
/// Their results do not depend on the team size.
struct TeamSize {
  int saved;
  explicit TeamSize(int threads) : saved(omp_get_max_threads()) { omp_set_num_threads(std::max(1, threads)); }
  ~TeamSize() { omp_set_num_threads(saved); }
};

void sheet_contacts_stage(SimulationState& s) {
  SheetSystem& S = *s.sheets;
  const TeamSize team(s.threads);
  clear_sheet_forces(S.store);
  const SheetNodesView nodes = nodes_view(S.store);
  const SheetSpheresView spheres = spheres_view(s.p);
  refresh_sheet_broad_phase(S.bp, S.topo, nodes, S.props, spheres, contact_skin(s));
  sheet_contact_step(S.topo, nodes, S.props, spheres, S.bp, s.dt, S.params, S.slots, S.work, S.result);
  check_pass_through(s, S);
  const SheetContactResult& r = S.result;
  SphereForceInbox& in = s.inboxes[S.inbox];
  in.clear();
  for (std::size_t k = 0; k < r.sphere.size(); ++k) in.push(r.sphere[k], r.fx[k], r.fy[k], r.fz[k], r.tx[k], r.ty[k], r.tz[k]);
  in.index_blocks((s.p.size() + kScatterBlock - 1) / kScatterBlock, kScatterBlock);
  add_sheet_contact_node_forces(r, S.store.fx, S.store.fy, S.store.fz);
  if (s.ledger) {
    S.contact_friction += r.energy.friction;
    S.contact_centring += r.energy.centring_tangential + r.energy.centring_normal;
  }
}

void check_sheet_finite(const SimulationState& s, const SheetSystem& S) {
  const SheetStore& st = S.store;
  for (std::size_t i = 0; i < st.node_count(); ++i) {
    if (std::isfinite(st.x[i] + st.y[i] + st.z[i] + st.vx[i] + st.vy[i] + st.vz[i])) continue;
    std::int32_t element = -1;
    for (std::size_t e = 0; e < st.element_count() && element < 0; ++e)
      if (st.n0[e] == static_cast<std::int32_t>(i) || st.n1[e] == static_cast<std::int32_t>(i) ||
          st.n2[e] == static_cast<std::int32_t>(i))
        element = static_cast<std::int32_t>(e);
    std::ostringstream os;
    os << "non-finite position or velocity of sheet " << sheet_name(S, static_cast<std::size_t>(st.node_sheet[i]))
       << " node " << i << " (element " << element << ") at step " << s.step;
    for (std::size_t k = 0; k < S.slots.size(); ++k) {
      std::uint32_t nd[3];
      const int nn = S.topo.feature_nodes(S.slots.feature[k], nd);
      for (int m = 0; m < nn; ++m)
        if (nd[m] == i) os << "; touched by particle id " << s.cold.id[S.slots.sphere[k]];
    }
    throw NonFiniteFailure(os.str());
  }
}

void report_breaks(SimulationState& s, SheetSystem& S) {
  for (; S.breaks_reported < S.store.breaks.size(); ++S.breaks_reported) {
    const SheetBreakEvent& b = S.store.breaks[S.breaks_reported];
    std::ostringstream os;
    os << "sheet " << sheet_name(S, static_cast<std::size_t>(b.sheet)) << ": fibre family " << b.family
       << " of element " << b.element << " broke at step " << b.step << " (t = " << b.time_s
       << " s, strain " << b.stretch - 1.0 << ", tension " << b.tension_N_per_m << " N/m)";
    s.warnings.push_back(os.str());
  }
}

void sheet_stage(SimulationState& s) {
  SheetSystem& S = *s.sheets;
  SheetStore& st = S.store;
  // f holds this step's reactions; without particles no contact stage cleared it.
  if (!S.contacts) clear_sheet_forces(st);
  const SheetForceStep fs{s.step, s.time, {s.gx, s.gy, s.gz}, s.dt};
  const std::size_t breaks = compute_sheet_forces(st, S.gather, fs);
  const SheetContactResult& r = S.result;
  const bool centre = s.ledger && S.contacts && !r.node.empty();
  if (centre)
    for (std::size_t k = 0; k < r.node.size(); ++k) {
      const std::uint32_t i = r.node[k];
      S.v_before[3 * k] = st.vx[i], S.v_before[3 * k + 1] = st.vy[i], S.v_before[3 * k + 2] = st.vz[i];
    }
  integrate_sheet(st, S.gather, SheetIntegrateDef{s.dt, s.sheet_alpha(), s.ledger, s.kick_dt()});
  if (centre) {
    // The integrator books every force through vbar; the contact law booked its heat
    // with v^{n-1/2}. The node side of the second-order ledger, -f.(v^+ - v^-) dt/2,
    // as the sphere integrators do for theirs; and the reactions' work, which the
    // coupled ledger takes out of the sheet's external work (internal to the system).
    double c = 0.0, w = 0.0;
    for (std::size_t k = 0; k < r.node.size(); ++k) {
      const std::uint32_t i = r.node[k];
      const double f[3] = {r.nfx[k], r.nfy[k], r.nfz[k]};
      const double v1[3] = {st.vx[i], st.vy[i], st.vz[i]};
      for (int a = 0; a < 3; ++a) {
        c -= f[a] * (v1[a] - S.v_before[3 * k + a]);
        w += f[a] * (v1[a] + S.v_before[3 * k + a]);
      }
    }
    S.contact_centring += 0.5 * s.dt * c;
    S.contact_work_on_sheet += 0.5 * s.dt * w;
  }
  check_sheet_finite(s, S);
  if (breaks > 0) report_breaks(s, S);
}

// ---------------------------------------------------------------- build

/// The largest particle-sheet stiffness of a sphere of radius r: k = E pi D^2 / 4.
double contact_stiffness(const SheetProps& p, double r) {
  return std::max(p.e_ni, p.e_ti) * std::numbers::pi * r * r;
}

/// One sphere on one node of the lightest free node, the stiffest face (no live slot
/// yet at build: sheet_contact_dt_single is the per-contact bound). A free sphere's
/// inverse mass at its surface, with its rotation, is 3.5/m (sheet_contact_energy.h);
/// used for cluster members too (1/M + r^2/I_min is about that for compact bodies).
double contact_time_step(const SimulationState& s, const SheetSystem& S) {
  double node_im = 0.0;
  for (double im : S.store.inv_mass) node_im = std::max(node_im, im);
  double dt = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    if (!(s.p.inv_mass[i] > 0.0) && node_im == 0.0) continue;
    for (const SheetProps& pr : S.props)
      dt = std::min(dt, sheet_contact_dt_single(contact_stiffness(pr, s.p.radius[i]), 3.5 * s.p.inv_mass[i], node_im));
  }
  return dt;
}

/// Point-to-triangle distance test of every sphere against every triangle's contact
/// body, through the broad phase (its listing rule bounds the candidates).
void check_initial_overlaps(const SimulationState& s, SheetSystem& S, const std::vector<double>& tol) {
  const SheetNodesView nodes = nodes_view(S.store);
  const SheetSpheresView spheres = spheres_view(s.p);
  build_sheet_broad_phase(S.bp, S.topo, nodes, S.props, spheres, 0.0);
  for (std::size_t k = 0; k < S.bp.sphere.size(); ++k) {
    const std::uint32_t i = S.bp.sphere[k];
    for (std::uint32_t q = S.bp.begin[k]; q < S.bp.begin[k + 1]; ++q) {
      const std::uint32_t t = S.bp.tri[q];
      const std::uint32_t sheet = S.topo.tri_sheet[t];
      const scv::V3 c = spheres.pos(i);
      const TriangleClosestPoint cp = closest_point_on_triangle(
          nodes.pos(S.topo.tri[t][0]), nodes.pos(S.topo.tri[t][1]), nodes.pos(S.topo.tri[t][2]), c);
      const double d = std::sqrt(scv::norm2(c - cp.q));
      const double overlap = s.p.radius[i] + 0.5 * S.props[sheet].thickness - d;
      if (overlap <= tol[sheet]) continue;
      std::ostringstream os;
      os << S.pointer[sheet] << ": particle id " << s.cold.id[i] << " starts inside the sheet at element " << t
         << " (overlap " << overlap << " m > initial_overlap_tolerance_m = " << tol[sheet]
         << " m): move the sheet or the particles apart";
      throw SceneError(os.str());
    }
  }
  S.bp = SheetBroadPhase{};
}

}  // namespace

std::string sheet_field_pointer(const std::string& field) {
  std::string out = "/";
  for (char ch : field) {
    if (ch == '.' || ch == '[') {
      if (out.back() != '/') out += '/';
    } else if (ch != ']') {
      out += ch;
    }
  }
  return out;
}

std::int32_t sheet_feature_element(const SheetTopology& topo, std::uint32_t f) {
  switch (topo.kind(f)) {
    case SheetFeatureKind::kFace: return static_cast<std::int32_t>(topo.index(f));
    case SheetFeatureKind::kEdge: return static_cast<std::int32_t>(topo.edge_tri[topo.index(f)][0]);
    case SheetFeatureKind::kNode: {
      const std::uint32_t v = topo.index(f);
      return topo.node_tri_begin[v] < topo.node_tri_begin[v + 1] ? static_cast<std::int32_t>(topo.node_tri[topo.node_tri_begin[v]]) : -1;
    }
  }
  return -1;
}

void build_sheet_system(SimulationState& s, bool check_initial_overlap) {
  if (s.def.sheets.empty()) return;
  s.sheets.reset(new SheetSystem);
  SheetSystem& S = *s.sheets;
  std::vector<double> tol;
  for (std::size_t k = 0; k < s.def.sheets.size(); ++k) {
    const SheetSceneDef& d = *s.def.sheets[k];
    // The sheet part names fields "sheets[k].<field>"; the pointer form maps them to the
    // config. A mesh read from a file is named by its file and line instead.
    const std::string ctx = "sheets[" + std::to_string(k) + "]";
    try {
      const int id = add_sheet(S.store, d.mesh, d.def, ctx);
      for (std::size_t j = 0; j < d.supports.size(); ++j)
        apply_sheet_support(S.store, id, d.supports[j], ctx + ".supports[" + std::to_string(j) + "]");
    } catch (const SheetError& e) {
      std::string msg = e.what();
      const std::string field = e.field();
      if (msg.compare(0, field.size(), field) == 0) msg = msg.substr(field.size());
      if (!d.mesh_file.empty() && field.find(".mesh") != std::string::npos)
        msg += " (mesh file \"" + d.mesh_file + "\")";
      throw SceneError(sheet_field_pointer(field) + msg);
    }
    SheetProps p = d.contact;
    p.thickness = d.def.thickness_m;
    S.props.push_back(p);
    S.pointer.push_back(d.pointer);
    tol.push_back(d.initial_overlap_tolerance_m);
  }
  S.gather = build_sheet_gather(S.store, s.threads);
  S.gather.parallel_min = s.parallel_min;
  std::vector<std::array<std::uint32_t, 3>> tri(S.store.element_count());
  std::vector<std::uint32_t> tri_sheet(S.store.element_count());
  for (std::size_t e = 0; e < tri.size(); ++e) {
    tri[e] = {static_cast<std::uint32_t>(S.store.n0[e]), static_cast<std::uint32_t>(S.store.n1[e]),
              static_cast<std::uint32_t>(S.store.n2[e])};
    tri_sheet[e] = static_cast<std::uint32_t>(S.store.element_sheet[e]);
  }
  S.topo = build_sheet_topology(tri, tri_sheet, static_cast<std::uint32_t>(S.store.node_count()));
  S.v_before.assign(3 * S.store.node_count(), 0.0);  // at most every node receives a reaction
  S.contacts = s.p.size() > 0 || s.def.restart_from.has_value();
  if (S.contacts) {
    S.inbox = register_force_inbox(s, "sheet_contacts");
    s.sphere_keyed.push_back({"sheet_contacts", &remap_sheet_slots});
  }
  if (check_initial_overlap && s.p.size() > 0) check_initial_overlaps(s, S, tol);
  s.sections.push_back({"sheets", &describe_sheets});
  s.add_sheet_ledger = &add_sheet_ledger;
}

double choose_sheet_time_step(SimulationState& s, double target_dt_s, double margin, bool rescale) {
  if (!s.sheets) return std::numeric_limits<double>::infinity();
  SheetSystem& S = *s.sheets;
  const double damp = damped_time_step_factor(s.sheet_alpha());
  S.limits.mass_scaling.assign(S.store.sheets.size(), 1.0);
  for (std::size_t k = 0; k < S.store.sheets.size(); ++k) {
    if (rescale && s.def.sheets[k]->auto_mass_scaling && std::isfinite(target_dt_s)) {
      // required_mass_scaling works on the undamped limit: the damped one is damp times it.
      const SheetMassScaling m = required_mass_scaling(S.store, static_cast<int>(k), target_dt_s / (margin * damp));
      set_mass_scaling(S.store, static_cast<int>(k), std::max(m.factor, s.def.sheets[k]->def.mass_scaling));
    }
    S.limits.mass_scaling[k] = S.store.sheets[k].mass_scaling;
  }
  const SheetTimeStep ts = sheet_critical_time_step(S.store);
  S.limits.sheet_s = ts.critical_s * damp;
  S.limits.sheet_undamped_s = ts.critical_s;
  S.limits.sheet_node = ts.node;
  S.limits.contact_s = S.contacts ? contact_time_step(s, S) : std::numeric_limits<double>::infinity();
  const double safety = s.def.time_step.safety_factor;
  s.dt_limits.sheet_s = safety * S.limits.sheet_s;
  s.dt_limits.sheet_node = S.limits.sheet_node;
  s.dt_limits.sheet_contact_s = safety * S.limits.contact_s;
  return safety * std::min(S.limits.sheet_s, S.limits.contact_s);
}

void check_sheet_time_step(const SimulationState& s, double dt) {
  if (!s.sheets) return;
  const SheetSystem& S = *s.sheets;
  std::ostringstream os;
  if (dt > S.limits.sheet_s) {
    const std::size_t sheet = static_cast<std::size_t>(S.store.node_sheet[static_cast<std::size_t>(S.limits.sheet_node)]);
    os << "/time_step/dt_s = " << dt << " s is above the stable limit " << S.limits.sheet_s << " s of sheet "
       << sheet_name(S, sheet) << " (node " << S.limits.sheet_node << ", mass scaling " << S.limits.mass_scaling[sheet]
       << "); use dt <= " << S.limits.sheet_s << " s, set " << S.pointer[sheet]
       << "/mass_scaling higher or \"auto\", or omit dt_s";
    throw SceneError(os.str());
  }
  if (dt > S.limits.contact_s) {
    os << "/time_step/dt_s = " << dt << " s is above the particle-sheet contact limit " << S.limits.contact_s
       << " s (stiffest interface on the lightest node); use dt <= " << S.limits.contact_s
       << " s or lower /sheets/*/interface E_ni, E_ti";
    throw SceneError(os.str());
  }
}

void check_stage_sheet_damping(const SimulationState& s) {
  if (!s.sheets || s.sheets->store.node_count() == 0) return;
  const double undamped = s.sheets->limits.sheet_undamped_s;
  double local = s.def.damping.local_alpha;
  std::optional<double> own = s.def.damping.sheet_local_alpha;
  for (std::size_t k = 0; k < s.def.stages.size(); ++k) {
    const StageDef& st = s.def.stages[k];
    if (st.local_alpha) local = *st.local_alpha;
    if (st.sheet_local_alpha) own = st.sheet_local_alpha;
    if (!st.local_alpha && !st.sheet_local_alpha) continue;
    const double alpha = own.value_or(local), limit = undamped * damped_time_step_factor(alpha);
    if (s.dt <= limit) continue;
    std::ostringstream os;
    os << "/stages/" << k << "/damping/" << (st.sheet_local_alpha ? "sheet_local_alpha" : "local_alpha")
       << ": the sheet nodes' damping " << alpha << " lowers their stable limit to " << limit
       << " s, below the step in use " << s.dt << " s; lower it, lower /time_step/safety_factor, or raise the "
       << "sheets' mass_scaling";
    throw SceneError(os.str());
  }
}

void add_sheet_contact_stage(SimulationState& s) {
  if (s.sheets && s.sheets->contacts) s.stages.add("sheet_contacts", &sheet_contacts_stage);
}

void add_sheet_stage(SimulationState& s) {
  if (s.sheets) s.stages.add("sheet", &sheet_stage);
}

}  // namespace voidspan::dem
