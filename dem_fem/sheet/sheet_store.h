// Structure-of-arrays store of the fibre-membrane sheets (fem-dem §1). One store holds
// any number of sheets; each sheet owns a contiguous range of nodes, of elements and of
// element-family entries, and a contiguous run of fibre families:
//   element-family entry of element e (of sheet s) and family k (0 <= k < K_s):
//     ef = s.ef_first + k * s.element_count + (e - s.element_first)   (element_family_index),
//   law: families[s.family_first + k].
// Family-major, so that the force kernel runs one family over contiguous elements (SIMD).
// Element order may be permuted within a sheet if every family's run is permuted the same
// way; the node -> element gather (sheet_gather.h) is rebuilt then.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dem_fem/sheet/fibre_families.h"
#include "dem_fem/sheet/sheet_vec.h"

namespace voidspan::dem {

/// What a nodal degree of freedom does (one code per DOF: x, y, z).
enum class Motion : std::uint8_t {
  free = 0,        ///< integrated
  fixed = 1,       ///< does not move
  prescribed = 2,  ///< moves at the prescribed velocity (v_prescribed_*)
};

/// Loads of one sheet, applied by the force stage (sheet_forces.h).
struct SheetLoads {
  SheetVec3 dead_load_Pa{0.0, 0.0, 0.0};  ///< force per reference area, fixed direction [N/m^2]
  /// Follower pressure [Pa], along the current element normal (x1-x0) x (x2-x0) / |..|
  /// when positive; split exactly 1/3 to each node (fem-dem §1.7).
  double follower_pressure_Pa = 0.0;
};

/// Per-sheet data (few sheets: plain structs).
struct SheetInfo {
  std::string name;
  std::int32_t node_first = 0, node_count = 0;
  std::int32_t element_first = 0, element_count = 0;
  std::int32_t family_first = 0, family_count = 0;
  std::size_t ef_first = 0;
  double areal_mass_kg_per_m2 = 0.0;  ///< physical rho_s (gravity uses it, not the scaled mass)
  double thickness_m = 0.0;           ///< for the contact body (sheet_contact*); no bending
  double mass_scaling = 1.0;          ///< nodal masses are mass_scaling * rho_s * area
  SheetLoads loads;
};

/// The element-family entry of element e (store index) and family k of `sheet`.
inline std::size_t element_family_index(const SheetInfo& sheet, std::size_t e, std::size_t k) {
  return sheet.ef_first + k * static_cast<std::size_t>(sheet.element_count) +
         (e - static_cast<std::size_t>(sheet.element_first));
}

/// A fibre family of an element went past its strain or strength at break.
struct SheetBreakEvent {
  std::int32_t sheet = 0, element = 0, family = 0;  ///< element: store index; family: 0..K_s-1
  std::int64_t step = 0;
  double time_s = 0.0;
  double stretch = 0.0;          ///< lambda that broke it
  double tension_N_per_m = 0.0;  ///< T(lambda) it would have carried
  double energy_J = 0.0;         ///< elastic energy A0 W(lambda) released (booked as dissipated)
};

/// Cumulative energy terms booked by the integrator (sheet_integrate.h); the stored
/// terms (kinetic, elastic) are evaluated on demand (sheet_energy.h). Every force works
/// through the time-centred vbar = (v^{n-1/2} + v^{n+1/2}) / 2, for which the leapfrog
/// changes the kinetic energy exactly: dK = (f_ext - f_int - f_damp) . vbar dt.
struct SheetLedger {
  double work_external_J = 0.0;  ///< of f (loads + contact forces), all DOFs
  double work_internal_J = 0.0;  ///< of f_int, all DOFs (= elastic + broken energy, to O(dt^2))
  double work_supports_J = 0.0;  ///< of the reactions of fixed / prescribed DOFs
  double damping_J = 0.0;        ///< dissipated by Cundall local damping
  double broken_J = 0.0;         ///< elastic energy released by fibre breaks
  /// Not cumulative: (dt/2) f_int^n . v^{n+1/2} of the last step, the elastic energy gained
  /// from x^n (where the forces were evaluated) to x^{n+1/2}. The time-centred work reaches
  /// x^{n+1/2}, so comparing it with E(x^n) alone would leave an O(dt) term (the power
  /// times dt/2); with this lag the balance closes to O(dt^2). Reset by the force stage.
  double elastic_lag_J = 0.0;
};

struct SheetStore {
  // --- per node
  std::vector<double> x, y, z;                                         // current position [m]
  std::vector<double> vx, vy, vz;                                      // velocity at the last half step [m/s]
  std::vector<double> fx, fy, fz;                                      // external + contact force of this step [N]
  std::vector<double> fint_x, fint_y, fint_z;                          // internal (resisting) force f_int [N]
  std::vector<double> x_ref, y_ref, z_ref;                             // reference (unstressed) position [m]
  std::vector<double> area;                                            // tributary reference area sum_e A0_e / 3 [m^2]
  std::vector<double> mass;                                            // lumped mass, scaled [kg]
  std::vector<double> inv_mass;                                        // 1 / mass; 0 when no DOF is free
  std::vector<double> v_prescribed_x, v_prescribed_y, v_prescribed_z;  // of prescribed DOFs, else 0 [m/s]
  std::vector<std::uint8_t> motion_x, motion_y, motion_z;              // Motion per DOF
  std::vector<std::int32_t> node_sheet;

  // --- per element
  std::vector<std::int32_t> n0, n1, n2;  // node indices, counter-clockwise about the reference normal
  std::vector<double> area0;             // reference area A0 [m^2]
  std::vector<std::int32_t> element_sheet;

  // --- per element and fibre family (layout in the header comment)
  std::vector<double> c0, c1, c2;    // c_ik = g_i . a0_k [1/m] (sum_i c_ik = 0)
  std::vector<double> stretch;       // lambda_k at the last force evaluation (1 before any)
  std::vector<double> tension;       // T_k(lambda_k) [N/m] carried at the last force evaluation
  std::vector<std::uint8_t> broken;  // 1 = broken for good

  // --- per sheet and per family (small)
  std::vector<SheetInfo> sheets;
  std::vector<FibreFamily> families;

  // --- run state
  std::vector<SheetBreakEvent> breaks;  // in the order they happened (then by element, family)
  SheetLedger ledger;

  std::size_t node_count() const { return x.size(); }
  std::size_t element_count() const { return n0.size(); }
  std::size_t element_family_count() const { return c0.size(); }

  /// Every per-node array (doubles first, then the codes, then int32): one place for
  /// resize, permutation and serialisation so no array is ever forgotten.
  template <class F>
  void for_each_node_array(F&& f) {
    for (auto* a : {&x,
                    &y,
                    &z,
                    &vx,
                    &vy,
                    &vz,
                    &fx,
                    &fy,
                    &fz,
                    &fint_x,
                    &fint_y,
                    &fint_z,
                    &x_ref,
                    &y_ref,
                    &z_ref,
                    &area,
                    &mass,
                    &inv_mass,
                    &v_prescribed_x,
                    &v_prescribed_y,
                    &v_prescribed_z})
      f(*a);
    for (auto* a : {&motion_x, &motion_y, &motion_z}) f(*a);
    f(node_sheet);
  }
  template <class F>
  void for_each_element_array(F&& f) {
    for (auto* a : {&n0, &n1, &n2}) f(*a);
    f(area0);
    f(element_sheet);
  }
  template <class F>
  void for_each_element_family_array(F&& f) {
    for (auto* a : {&c0, &c1, &c2, &stretch, &tension}) f(*a);
    f(broken);
  }
  template <class F>
  void for_each_array(F&& f) {
    for_each_node_array(f);
    for_each_element_array(f);
    for_each_element_family_array(f);
  }
};

}  // namespace voidspan::dem
