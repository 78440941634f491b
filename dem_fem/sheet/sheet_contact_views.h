// What the particle-sheet contact reads from the engine (fem-dem §2), as plain spans so
// that it depends on neither the particle nor the membrane store. Time levels are the
// engine's: positions x^n, velocities v^{n-1/2} (leapfrog half step).
#pragma once

#include <cstddef>
#include <span>

#include "dem_fem/sheet/sheet_contact_vec.h"

namespace voidspan::dem {

/// Sheet nodes (all sheets share one node numbering).
struct SheetNodesView {
  std::span<const double> x, y, z;     ///< position x^n [m]
  std::span<const double> vx, vy, vz;  ///< velocity v^{n-1/2} [m/s] (0 for pinned nodes)

  std::size_t size() const { return x.size(); }
  scv::V3 pos(std::size_t i) const { return {x[i], y[i], z[i]}; }
  scv::V3 vel(std::size_t i) const { return {vx[i], vy[i], vz[i]}; }
};

/// Particle spheres (free spheres and cluster members alike). For a cluster member the
/// engine stores v = v_G + w x (c - x_G) and w = the cluster's angular velocity, so the
/// velocity of the contact point is v + w x (x_c - c) = v_G + w x (x_c - x_G) (§2.5), and
/// the torque returned about the sphere centre becomes (x_c - x_G) x F once the cluster
/// reduction adds (c - x_G) x F (§2.7): the body centroid is not needed here.
struct SheetSpheresView {
  std::span<const double> x, y, z;     ///< centre x^n [m]
  std::span<const double> radius;      ///< [m]
  std::span<const double> vx, vy, vz;  ///< velocity v^{n-1/2} [m/s]
  std::span<const double> wx, wy, wz;  ///< angular velocity w^{n-1/2} [rad/s]

  std::size_t size() const { return x.size(); }
  scv::V3 pos(std::size_t i) const { return {x[i], y[i], z[i]}; }
  scv::V3 vel(std::size_t i) const { return {vx[i], vy[i], vz[i]}; }
  scv::V3 spin(std::size_t i) const { return {wx[i], wy[i], wz[i]}; }
};

/// Contact properties of one sheet (physics.md decision 5, fem-dem §2.4).
struct SheetProps {
  double thickness = 0.005;     ///< e [m]: the contact body is the mid-surface swept by a ball of radius e/2
  double delta_upper = 0.5236;  ///< interface friction angle on the +n face [rad] (e.g. 30 deg, fill above)
  double delta_lower = 0.4363;  ///< on the -n face [rad] (e.g. 25 deg, subsoil below)
  double e_ni = 1e7;            ///< normal interface modulus E_ni [N/m^3]: k_ni = E_ni pi D^2/4
  double e_ti = 1e7;            ///< tangential interface modulus E_ti [N/m^3]: k_ti = E_ti pi D^2/4
};

/// Numerical choices of the contact (defaults are the production values).
struct SheetContactParams {
  /// Shadow filter tolerance of §2.3 relative to R + e/2: candidate j is dropped when
  /// d_j (n_i.n_j) >= d_i - tol. It only has to absorb round-off (a flat sheet gives
  /// exact equality); it also sets the smallest concave crease that yields a second
  /// contact (half-angle a with 2 d a^2 > tol, i.e. a > 2e-5 rad at the default).
  double shadow_tol_rel = 1e-9;
  /// Third matching rule of §2.6: a candidate takes over the unmatched slot whose
  /// previous contact point is nearest, if closer than this times R.
  double match_radius_rel = 1.0;
  /// The deliberately broken variant of §4.5 (regression guard only): the tangential
  /// force is reset whenever a contact changes feature, as a history keyed by triangle
  /// would do.
  bool reset_tangential_on_feature_change = false;
};

}  // namespace voidspan::dem
