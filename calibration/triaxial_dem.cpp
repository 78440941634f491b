// The triaxial test driver (docs/triaxial.md): scene, REDF preparation with a search on
// the growth friction, consolidation, shear with output rows.
#include "calibration/triaxial_dem.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <cmath>
#include <numbers>
#include <sstream>

#include "calibration/bracket_search.h"
#include "calibration/errors.h"
#include "dem_fem/def/errors.h"
#include "dem_fem/scene/simulation.h"

namespace voidspan::calib {

namespace {

using dem::Simulation;

constexpr const char* kMaterial = "soil";
constexpr std::size_t kZmin = 4, kZmax = 5;
/// Inertial numbers above this are not quasi-static (GDR MiDi 2004: I < 1e-3 quasi-static,
/// 1e-2 the start of the dense-flow regime).
constexpr double kMaxQuasiStaticInertialNumber = 1e-2;
/// Solid fraction of the final sample the box is sized for (porosity ~0.4, looser
/// than any target): the cloud then starts at initial_size_factor^3 of it.
constexpr double kBoxSolidFraction = 0.6;
/// Steps between checks of the equilibrium criteria and between growth increments.
constexpr std::int64_t kChunk = 50;
constexpr std::int64_t kGrowthEvery = 10;
/// Guards: a state that never comes to rest is a failed run, not a hang.
constexpr std::int64_t kMaxSettleSteps = 200'000;
/// Jammed packing: porosity change below kJamPorosityChange over kJamWindow steps with
/// the faces within kJamStressError of sigma3 (a tenth of the REDF tolerance 0.003).
constexpr std::int64_t kJamWindow = 1000;
constexpr double kJamPorosityChange = 3e-4;
constexpr double kJamStressError = 2e-2;

double mean_body_volume(const TriaxialSampleSpec& s) {
  const double a = s.diameter_min_m, b = s.diameter_max_m;
  const double d3 = a == b ? a * a * a : (b * b * b * b - a * a * a * a) / (4.0 * (b - a));  // E[D^3], D uniform
  // Two spheres of radius R, centres R apart: V = 9/4 pi R^3 (fem-dem §3.2).
  return s.clusters ? 2.25 * std::numbers::pi * d3 / 8.0 : std::numbers::pi * d3 / 6.0;
}

double mean_diameter(const TriaxialSampleSpec& s) { return 0.5 * (s.diameter_min_m + s.diameter_max_m); }

/// Runs `n` steps keeping the contact forces only for the last one (the measures read it).
class LastStepForces : public dem::Observer {
 public:
  explicit LastStepForces(std::int64_t last) : last_(last) {}
  bool needs_contact_forces(const Simulation&, std::int64_t step) const override { return step >= last_; }

 private:
  std::int64_t last_;
};

void advance(Simulation& sim, std::int64_t n) {
  dem::RunDef r;
  r.steps = n;
  LastStepForces obs(dem::step_count(sim) + n);
  try {
    dem::run(sim, r, obs);
  } catch (const dem::SimulationFailure& e) {
    throw RunFailure(std::string("triaxial: the simulation failed: ") + e.what());
  }
}

bool at_rest(const Simulation& sim, const TriaxialProtocol& p, double unbalanced) {
  if (dem::unbalanced_force_ratio(sim) > unbalanced) return false;
  return measure_sample(sim, p.sample.density_kg_per_m3, p.sigma3_Pa).max_face_error <= p.equilibrium_stress_error;
}

/// Runs until at rest; RunFailure after kMaxSettleSteps.
void settle(Simulation& sim, const TriaxialProtocol& p, const char* stage, double unbalanced) {
  for (std::int64_t done = 0; !at_rest(sim, p, unbalanced); done += kChunk) {
    if (done >= kMaxSettleSteps) {
      std::ostringstream o;
      o << "triaxial: " << stage << " did not come to rest in " << kMaxSettleSteps << " steps (unbalanced force ratio "
        << dem::unbalanced_force_ratio(sim) << ")";
      throw RunFailure(o.str());
    }
    advance(sim, kChunk);
  }
}

/// The end of a REDF growth: at rest, or jammed: the porosity has stopped changing
/// (a frictionless packing creeps for 1e5 steps with its unbalanced force ratio near
/// 0.03 while its porosity is already fixed to 1e-4).
void settle_packing(Simulation& sim, const TriaxialProtocol& p) {
  const double rho = p.sample.density_kg_per_m3;
  double n_last = measure_sample(sim, rho, p.sigma3_Pa).porosity;
  for (std::int64_t done = 0;; done += kJamWindow) {
    if (at_rest(sim, p, p.preparation_unbalanced)) return;
    if (done >= kMaxSettleSteps)
      throw RunFailure("triaxial: REDF preparation did not come to rest in " + std::to_string(kMaxSettleSteps) + " steps");
    advance(sim, kJamWindow);
    const SampleMeasures m = measure_sample(sim, rho, p.sigma3_Pa);
    if (std::abs(m.porosity - n_last) < kJamPorosityChange && m.max_face_error < kJamStressError) return;
    n_last = m.porosity;
  }
}

/// The porosity the protocol reports and targets: the inner control volume, or the
/// whole box for an inset of 0.
double sample_porosity(const Simulation& sim, const TriaxialProtocol& p) {
  const double rho = p.sample.density_kg_per_m3;
  return p.porosity_inset_D > 0 ? inner_porosity(sim, rho, p.porosity_inset_D)
                                : measure_sample(sim, rho, p.sigma3_Pa).porosity;
}

struct Prepared {
  Simulation sim;
  double porosity = 0;      ///< sample_porosity
  double box_porosity = 0;  ///< whole box
};

/// One REDF preparation: the cloud grows from initial_size_factor to full size while the
/// six faces hold sigma3, with friction mu_g; then it settles.
Prepared prepare(const TriaxialProtocol& p, const MicroParameters& m, std::uint64_t seed, double mu_g) {
  Prepared out{dem::build_simulation(triaxial_scene(p, m, seed)), 0.0};
  Simulation& sim = out.sim;
  dem::set_friction(sim, kMaterial, mu_g);
  const dem::TimeStepEstimate e0 = dem::time_step_estimate(sim);
  const double s0 = p.preparation.initial_size_factor;
  const std::int64_t increments = std::max<std::int64_t>(1, p.preparation.growth_steps / kGrowthEvery);
  const double f = std::pow(1.0 / s0, 1.0 / static_cast<double>(increments));
  for (std::int64_t k = 0; k < increments; ++k) {
    dem::scale_particle_sizes(sim, f);
    advance(sim, kGrowthEvery);
  }
  // The grown bodies are heavier: the stable step grew with sqrt(m) (same k).
  const double dt = p.dt_s ? *p.dt_s : e0.chosen_s * std::pow(1.0 / s0, 1.5);
  try {
    dem::set_time_step(sim, dt);
  } catch (const dem::SceneError& e) {
    throw CalibInputError("dt_s", e.what());
  }
  settle_packing(sim, p);
  out.porosity = sample_porosity(sim, p);
  out.box_porosity = measure_sample(sim, p.sample.density_kg_per_m3, p.sigma3_Pa).porosity;
  return out;
}

/// I = rate d sqrt(rho / sigma3) must be quasi-static unless allow_dynamic.
void check_inertial_number(const TriaxialProtocol& p, double d) {
  const auto& s = p.sample;
  const double i = p.shear.strain_rate_per_s ? *p.shear.strain_rate_per_s * d * std::sqrt(s.density_kg_per_m3 / p.sigma3_Pa)
                                             : p.shear.inertial_number;
  const char* field = p.shear.strain_rate_per_s ? "shear.strain_rate_per_s" : "shear.inertial_number";
  if (!(i > 0)) throw CalibInputError(field, "must be > 0");
  if (i > kMaxQuasiStaticInertialNumber && !p.shear.allow_dynamic) {
    std::ostringstream o;
    o << "inertial number " << i << " is above " << kMaxQuasiStaticInertialNumber
      << " (not quasi-static); lower the rate or set allow_dynamic";
    throw CalibInputError(field, o.str());
  }
}

/// The mean member diameter of the built sample (a packing's d of the inertial number).
double mean_member_diameter(const Simulation& sim) {
  const dem::ParticleView v = dem::particles(sim);
  double sum = 0.0;
  for (double r : v.radius) sum += 2.0 * r;
  return v.size() > 0 ? sum / static_cast<double>(v.size()) : 0.0;
}

/// A packing from a file, as it is: every sphere inside the box within the overlap
/// tolerance (the faces push a sphere cut by them out at the first step).
Prepared load_packing(const TriaxialProtocol& p, const MicroParameters& m) {
  Prepared out;
  try {
    out.sim = dem::build_simulation(triaxial_scene(p, m, 0));
  } catch (const dem::SceneError& e) {
    // The engine names its scene's source; the user wrote sample.packing.path.
    std::string msg = e.what();
    const std::string prefix = "/sources/0/path: ";
    if (msg.rfind(prefix, 0) == 0) msg = msg.substr(prefix.size());
    throw CalibInputError("sample.packing.path", msg);
  }
  const auto& s = p.sample;
  const dem::ParticleView v = dem::particles(out.sim);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double x[3] = {v.x[i], v.y[i], v.z[i]}, r = v.radius[i];
    for (std::size_t a = 0; a < 3; ++a) {
      const double below = r - (x[a] - s.packing_box_min[a]), above = r - (s.packing_box_max[a] - x[a]);
      if (std::max(below, above) > s.packing_max_overlap_ratio * r) {
        std::ostringstream o;
        o << "sphere " << v.id[i] << " at (" << x[0] << ", " << x[1] << ", " << x[2] << "), radius " << r
          << ", crosses the box face " << (below > above ? "min" : "max") << " of axis " << "xyz"[a] << " by "
          << std::max(below, above) / r << " of its radius (more than max_overlap_ratio "
          << s.packing_max_overlap_ratio << "): give the box the packing sits in";
        throw CalibInputError(below > above ? "sample.packing.box_min_m" : "sample.packing.box_max_m", o.str());
      }
    }
  }
  if (p.dt_s) {
    try {
      dem::set_time_step(out.sim, *p.dt_s);
    } catch (const dem::SceneError& e) {
      throw CalibInputError("dt_s", e.what());
    }
  }
  out.porosity = sample_porosity(out.sim, p);
  out.box_porosity = measure_sample(out.sim, p.sample.density_kg_per_m3, p.sigma3_Pa).porosity;
  return out;
}

std::string format_trial(double mu_g, const Prepared& pr) {
  std::ostringstream o;
  o << "REDF mu_g = " << mu_g << " -> porosity " << pr.porosity << " (whole box " << pr.box_porosity << "; "
    << dem::step_count(pr.sim) << " steps)";
  return o.str();
}

/// REDF to the target porosity: n(mu_g) rises with mu_g, so the target is bracketed by
/// mu_g = 0 (densest) and mu (loosest) and found by regula falsi (Illinois variant, which
/// keeps the bracket shrinking from both sides).
Prepared prepare_to_target(const TriaxialProtocol& p, const MicroParameters& m, std::uint64_t seed,
                           std::vector<std::string>& notes, double& mu_used) {
  const double target = p.preparation.target_porosity, tol = p.preparation.porosity_tolerance;
  double a = 0.0, b = m.mu;
  Prepared pa = prepare(p, m, seed, a);
  notes.push_back(format_trial(a, pa));
  mu_used = a;
  if (std::abs(pa.porosity - target) <= tol) return pa;
  if (target < pa.porosity) {
    std::ostringstream o;
    o << "target porosity " << target << " is below the densest state this sample reaches (n_min = " << pa.porosity
      << " with zero growth friction); raise it to at least " << pa.porosity - tol;
    throw CalibInputError("preparation.target_porosity", o.str());
  }
  Prepared pb = prepare(p, m, seed, b);
  notes.push_back(format_trial(b, pb));
  mu_used = b;
  if (std::abs(pb.porosity - target) <= tol) return pb;
  if (target > pb.porosity) {
    std::ostringstream o;
    o << "target porosity " << target << " is above the loosest state this sample reaches (n_max = " << pb.porosity
      << " with growth friction mu = " << m.mu << "); lower it to at most " << pb.porosity + tol;
    throw CalibInputError("preparation.target_porosity", o.str());
  }
  Prepared found;
  const auto trial = [&](double c) {
    Prepared pc = prepare(p, m, seed, c);
    notes.push_back(format_trial(c, pc));
    const double fc = pc.porosity - target;
    if (std::abs(fc) <= tol) found = std::move(pc);
    return fc;
  };
  if (const auto c = illinois_search(trial, a, pa.porosity - target, b, pb.porosity - target, tol,
                                     p.preparation.max_trials - 2)) {
    mu_used = *c;
    return found;
  }
  std::ostringstream o;
  o << "REDF did not reach porosity " << target << " +- " << tol << " in " << p.preparation.max_trials
    << " preparations (the packing noise exceeds the tolerance; trials:";
  for (const auto& n : notes) o << ' ' << n << ';';
  o << ")";
  throw RunFailure(o.str());
}

/// The sample before consolidation: restored from a checkpoint, read from a packing
/// file, or prepared (REDF to the target or one compaction).
Prepared make_prepared(const TriaxialProtocol& p, const MicroParameters& m, std::uint64_t seed,
                       const std::string& from_checkpoint, std::vector<std::string>& notes, double& growth_friction) {
  try {
    if (!from_checkpoint.empty()) {
      Prepared prep{dem::build_simulation(triaxial_scene(p, m, seed))};
      dem::read_checkpoint(prep.sim, from_checkpoint);
      prep.porosity = sample_porosity(prep.sim, p);
      prep.box_porosity = measure_sample(prep.sim, p.sample.density_kg_per_m3, p.sigma3_Pa).porosity;
      notes.push_back("restored the consolidated sample from " + from_checkpoint);
      return prep;
    }
    if (!p.sample.packing_path.empty()) {
      Prepared prep = load_packing(p, m);
      notes.push_back("packing " + p.sample.packing_path + " as it is: " + std::to_string(dem::clusters(prep.sim).size()) +
                      " clusters, porosity " + std::to_string(prep.porosity) + " (whole box " +
                      std::to_string(prep.box_porosity) + ")");
      return prep;
    }
    if (p.preparation.mode == TriaxialPreparationSpec::Mode::redf) return prepare_to_target(p, m, seed, notes, growth_friction);
    growth_friction = p.preparation.compaction_friction;
    Prepared prep = prepare(p, m, seed, growth_friction);
    notes.push_back(format_trial(growth_friction, prep));
    return prep;
  } catch (const dem::SceneError& e) {
    throw CalibInputError("sample", e.what());
  }
}

/// A prepared sample's state in a simulation built with `m`: the step follows k_n.
Prepared restore_prepared(const TriaxialProtocol& p, const MicroParameters& m, std::uint64_t seed,
                          const PreparedSample& ps) {
  Prepared prep{dem::build_simulation(triaxial_scene(p, m, seed)), ps.porosity, ps.box_porosity};
  dem::restore_snapshot(prep.sim, ps.snapshot);
  if (!p.dt_s && m.k_n != ps.prepared_with.k_n) {
    try {
      dem::set_time_step(prep.sim, dem::time_step_s(prep.sim) * std::sqrt(ps.prepared_with.k_n / m.k_n));
    } catch (const dem::SceneError& e) {
      throw CalibInputError("dt_s", e.what());
    }
  }
  return prep;
}

}  // namespace

PreparedSample prepare_sample(const TriaxialProtocol& p, const MicroParameters& m, std::uint64_t seed) {
  validate_protocol(p);
  PreparedSample out;
  out.prepared_with = m;
  Prepared prep = make_prepared(p, m, seed, "", out.notes, out.growth_friction);
  dem::state_snapshot(prep.sim, out.snapshot);
  out.porosity = prep.porosity;
  out.box_porosity = prep.box_porosity;
  return out;
}

void validate_protocol(const TriaxialProtocol& p) {
  const auto& s = p.sample;
  if (s.count < 1) throw CalibInputError("sample.count", "must be >= 1");
  if (!(s.diameter_min_m > 0) || !(s.diameter_max_m >= s.diameter_min_m))
    throw CalibInputError("sample.diameter_max_m", "need 0 < diameter_min_m <= diameter_max_m");
  if (!(s.density_kg_per_m3 > 0)) throw CalibInputError("sample.density_kg_per_m3", "must be > 0");
  if (!(p.sigma3_Pa > 0) || !std::isfinite(p.sigma3_Pa)) throw CalibInputError("sigma3_Pa", "must be > 0");
  const auto& r = p.preparation;
  if (r.mode == TriaxialPreparationSpec::Mode::redf && !(r.target_porosity > 0 && r.target_porosity < 1))
    throw CalibInputError("preparation.target_porosity", "must be in (0, 1)");
  if (!(p.porosity_inset_D >= 0) || !std::isfinite(p.porosity_inset_D))
    throw CalibInputError("measures.porosity_inset_D", "must be >= 0 (largest member diameters; 0 = the whole box)");
  if (!(r.initial_size_factor > 0 && r.initial_size_factor <= 1))
    throw CalibInputError("preparation.initial_size_factor", "must be in (0, 1]");
  if (!(p.time_step_safety > 0 && p.time_step_safety <= 1))
    throw CalibInputError("time_step.safety_factor", "must be in (0, 1] (a share of the stable limit)");
  if (!(p.shear.max_axial_strain > 0 && p.shear.max_axial_strain < 0.5))
    throw CalibInputError("shear.max_axial_strain", "must be in (0, 0.5)");
  if (p.sample.packing_path.empty()) check_inertial_number(p, mean_diameter(s));
  if (!p.sample.packing_path.empty()) {
    for (std::size_t a = 0; a < 3; ++a)
      if (!(p.sample.packing_box_max[a] > p.sample.packing_box_min[a]))
        throw CalibInputError("sample.packing.box_max_m", "must exceed box_min_m on every axis");
  }
}

dem::SceneDef triaxial_scene(const TriaxialProtocol& p, const MicroParameters& mp, std::uint64_t seed) {
  dem::SceneDef d;
  dem::MaterialDef m;
  m.name = kMaterial;
  m.density_kg_per_m3 = p.sample.density_kg_per_m3;
  m.normal_stiffness_N_per_m = mp.k_n;
  m.tangential_stiffness_N_per_m = mp.kt_over_kn * mp.k_n;
  m.friction_coefficient = mp.mu;
  d.materials = {m};
  dem::ParticleSourceDef src;
  src.material = kMaterial;
  dem::WallDef box;
  if (!p.sample.packing_path.empty()) {
    src.kind = dem::ParticleSourceDef::Kind::file;
    src.path = p.sample.packing_path;
    src.cluster_id_column = true;
    src.max_overlap_ratio = p.sample.packing_max_overlap_ratio;
    box.box_min = p.sample.packing_box_min;
    box.box_max = p.sample.packing_box_max;
  } else {
    const double side = std::cbrt(static_cast<double>(p.sample.count) * mean_body_volume(p.sample) / kBoxSolidFraction);
    const double s0 = p.preparation.initial_size_factor;
    src.kind = dem::ParticleSourceDef::Kind::random_cloud;
    src.clusters = p.sample.clusters;
    src.seed = seed;
    src.count = p.sample.count;
    src.box_min = {0, 0, 0};
    src.box_max = {side, side, side};
    src.diameter_min_m = s0 * p.sample.diameter_min_m;
    src.diameter_max_m = s0 * p.sample.diameter_max_m;
    box.box_min = {0, 0, 0};
    box.box_max = {side, side, side};
  }
  d.sources = {src};
  box.kind = dem::WallDef::Kind::box;
  box.name = "box";
  box.material = kMaterial;
  for (auto& f : box.face_control) {
    f.mode = dem::WallControlDef::Mode::stress;
    f.stress_Pa = p.sigma3_Pa;
    f.gain = p.servo_gain;
  }
  d.walls = {box};
  d.gravity_m_per_s2 = {0, 0, 0};
  d.damping.local_alpha = p.local_damping;
  d.time_step.safety_factor = p.time_step_safety;
  d.output.energy_ledger = false;  // not reported; saves time per step
  d.threads = p.threads;
  return d;
}

TriaxialResult run_triaxial(const TriaxialProtocol& p, const MicroParameters& m, std::uint64_t seed,
                            const std::string& from_checkpoint, const PreparedSample* prepared) {
  validate_protocol(p);
  const auto t0 = std::chrono::steady_clock::now();
  TriaxialResult res;
  const double rho = p.sample.density_kg_per_m3;
  Prepared prep;
  if (prepared) {
    prep = restore_prepared(p, m, seed, *prepared);
    res.notes = prepared->notes;
    res.notes.push_back("the preparation above was made once for this seed (k_n " + std::to_string(prepared->prepared_with.k_n) +
                        " N/m) and restored");
    res.growth_friction = prepared->growth_friction;
  } else {
    prep = make_prepared(p, m, seed, from_checkpoint, res.notes, res.growth_friction);
  }
  Simulation& sim = prep.sim;
  res.porosity_after_preparation = prep.porosity;
  res.box_porosity_after_preparation = prep.box_porosity;

  // Consolidation: working friction, all faces at sigma3 (raising friction keeps the
  // packing stable; REDF, fem-dem §3.5 step 5).
  dem::set_friction(sim, kMaterial, m.mu);
  for (std::size_t f = 0; f < 6; ++f) dem::set_wall_stress_control(sim, f, p.sigma3_Pa, p.servo_gain);
  const std::int64_t before = dem::step_count(sim);
  settle(sim, p, "consolidation", p.equilibrium_unbalanced);
  res.notes.push_back("consolidation: " + std::to_string(dem::step_count(sim) - before) + " steps");
  SampleMeasures m0 = measure_sample(sim, rho, p.sigma3_Pa);
  res.porosity_after_consolidation = sample_porosity(sim, p);
  res.box_porosity_after_consolidation = m0.porosity;
  res.coordination_after_consolidation = m0.coordination_raw;
  if (!p.checkpoint_path.empty() && from_checkpoint.empty()) dem::write_checkpoint(sim, p.checkpoint_path);
  if (!p.packing_out_path.empty()) write_packing(sim, p.packing_out_path);

  // Shear: top and bottom faces approach at a constant engineering strain rate.
  const double d = p.sample.packing_path.empty() ? mean_diameter(p.sample) : mean_member_diameter(sim);
  if (!p.sample.packing_path.empty()) check_inertial_number(p, d);
  const double rate = p.shear.strain_rate_per_s ? *p.shear.strain_rate_per_s
                                                : p.shear.inertial_number / (d * std::sqrt(rho / p.sigma3_Pa));
  res.strain_rate_per_s = rate;
  const double h0 = m0.height_m, v0 = m0.volume_m3;
  dem::set_wall_velocity(sim, kZmin, {0, 0, 0.5 * rate * h0});
  dem::set_wall_velocity(sim, kZmax, {0, 0, -0.5 * rate * h0});
  const double dt = dem::time_step_s(sim);
  res.time_step_s = dt;
  PeakPassedMonitor monitor;
  double next_output = 0.0;
  for (;;) {
    const SampleMeasures s = measure_sample(sim, rho, p.sigma3_Pa);
    TriaxialRow r;
    r.step = dem::step_count(sim);
    r.eps_a = -(s.height_m - h0) / h0;
    r.eps_v = -(s.volume_m3 - v0) / v0;
    r.sigma1_Pa = s.sigma_axial_Pa;
    r.sigma3_Pa = s.sigma_lateral_Pa;
    r.q_Pa = r.sigma1_Pa - r.sigma3_Pa;
    r.p_Pa = (r.sigma1_Pa + 2.0 * r.sigma3_Pa) / 3.0;
    r.phi_mobilised_deg = mobilised_friction(r.sigma1_Pa, r.sigma3_Pa) * 180.0 / std::numbers::pi;
    r.porosity = sample_porosity(sim, p);
    r.box_porosity = s.porosity;
    r.coordination_raw = s.coordination_raw;
    r.coordination_mechanical = s.coordination_mechanical;
    r.inertial_number = rate * d * std::sqrt(rho / std::max(r.p_Pa, 1e-12));
    r.unbalanced_force_ratio = dem::unbalanced_force_ratio(sim);
    r.lw_sigma_xx_Pa = s.love_weber_Pa[0];
    r.lw_sigma_yy_Pa = s.love_weber_Pa[4];
    r.lw_sigma_zz_Pa = s.love_weber_Pa[8];
    if (res.rows.empty() || r.eps_a > res.rows.back().eps_a) {
      res.rows.push_back(r);
      auto& h = res.history;
      h.eps_a.push_back(r.eps_a);
      h.eps_v.push_back(r.eps_v);
      h.sigma1.push_back(r.sigma1_Pa);
      h.sigma3.push_back(r.sigma3_Pa);
      h.porosity.push_back(r.porosity);
      h.coordination.push_back(r.coordination_raw);
    }
    if (r.eps_a >= p.shear.max_axial_strain) break;
    if (monitor.update(r.eps_a, r.q_Pa) && p.shear.stop_at_peak) break;
    // Dense sampling over the first 1 % (the initial modulus and nu need several samples).
    next_output += r.eps_a < 0.01 ? 0.2 * p.shear.output_every_strain : p.shear.output_every_strain;
    const double left = std::max(next_output - r.eps_a, 0.0);
    advance(sim, std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(left / (rate * dt)))));
  }
  res.steps = dem::step_count(sim);
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

void write_packing(const Simulation& sim, const std::string& path) {
  const auto ws = dem::walls(sim);
  const dem::ParticleView v = dem::particles(sim);
  const auto clusters = static_cast<std::int64_t>(dem::clusters(sim).size());
  std::ofstream out(path);
  out.precision(17);
  out << "# voidspan triaxial packing: x y z r cluster_id (m)\n";
  if (ws.size() >= 6)
    out << "# box_min_m " << ws[0].point[0] << ' ' << ws[2].point[1] << ' ' << ws[4].point[2] << "\n# box_max_m "
        << ws[1].point[0] << ' ' << ws[3].point[1] << ' ' << ws[5].point[2] << '\n';
  std::int64_t next_free = clusters;
  for (std::size_t i = 0; i < v.size(); ++i)
    out << v.x[i] << ' ' << v.y[i] << ' ' << v.z[i] << ' ' << v.radius[i] << ' '
        << (v.cluster[i] >= 0 ? static_cast<std::int64_t>(v.cluster[i]) : next_free++) << '\n';
  if (!out) throw RunFailure("triaxial: cannot write the packing " + path);
}

DemTriaxialRunner::DemTriaxialRunner(TriaxialProtocol p, const MicroParameters& reference)
    : DemTriaxialRunner(std::move(p)) {
  reference_ = reference;
}

std::size_t DemTriaxialRunner::preparations() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return preparations_;
}

std::shared_ptr<const PreparedSample> DemTriaxialRunner::prepared(std::uint64_t seed) const {
  std::promise<std::shared_ptr<const PreparedSample>> promise;
  std::shared_future<std::shared_ptr<const PreparedSample>> future;
  bool owner = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = cache_.find(seed);
    if (it != cache_.end()) {
      future = it->second;
    } else {
      future = promise.get_future().share();
      cache_.emplace(seed, future);
      ++preparations_;
      owner = true;
    }
  }
  // The first caller of a seed prepares it; the others wait for its result (or error).
  if (owner) {
    try {
      // prepare_sample writes no file (no checkpoint, no packing), so the protocol is shared.
      promise.set_value(std::make_shared<const PreparedSample>(prepare_sample(protocol_, *reference_, seed)));
    } catch (...) {
      promise.set_exception(std::current_exception());
    }
  }
  return future.get();
}

TriaxialHistory DemTriaxialRunner::run(const MicroParameters& params, std::uint64_t seed) const {
  TriaxialProtocol p = protocol_;
  p.checkpoint_path.clear();  // concurrent runs must not share a file
  p.packing_out_path.clear();
  if (!reference_) return run_triaxial(p, params, seed).history;
  const std::shared_ptr<const PreparedSample> prep = prepared(seed);
  return run_triaxial(p, params, seed, "", prep.get()).history;
}

}  // namespace voidspan::calib
