// Elastic supports (fem-dem §3.8): each supported sphere (vertical_only) hangs on a
// vertical linear spring to its initial height, F_z = -k_s (z - z_0), k_s = E A / H.
// The `support` stage runs before the fused sphere stage and fills its force inbox;
// the stage exists only when some source has an elastic_support.
//
// Ledger (second-order, diagnostics/energy.h): the integration centres the whole force
// on a sphere, support included, -F.(v^+ - v^-) dt/2; like a contact's normal spring
// the support needs no centring (its energy is taken at N+1/2, the mean of U(z^{N+1})
// and U(z^N)), so the stage books the opposite of its share, summed by parts:
// k dt/2 sum_n d^n (u^{n+1/2} - u^{n-1/2}) = -k dt^2/2 sum_n (u^{n-1/2})^2
// + k dt/2 d^N u^{N+1/2} - (the same at the start), d = z - z_0: per step
// +k dt^2/2 (u^{n-1/2})^2, and -k dt/2 d^N u^{N+1/2} while the ledger is read
// (support_pending_centring), its start value banked at build.
//
// Lowered supports (stage action lower_support): z_0 = c^n moves down by rate * dt per
// step, before the step's force, until its floor. Two more terms keep the ledger exact:
// the work of the anchor, the energy above taken at c^n minus at c^{n-1} with the
// positions of the step before (added to the walls' work), and in the sum by parts
// d^n - d^{n-1} = dt u^{n-1/2} - (c^n - c^{n-1}), booked as -k dt/2 (c^n - c^{n-1}) u^{n-1/2}.
#pragma once

#include <cstdint>
#include <vector>

namespace voidspan::dem {

struct SimulationState;
struct RegionDef;

/// Fills the support store from the scene's sources: `source_of_sphere[i]` is the
/// source index of sphere i (store order). Registers the inbox, the checkpoint section
/// and the sphere remap when some sphere is supported. Build time.
void build_elastic_support(SimulationState& s, const std::vector<std::int32_t>& source_of_sphere);
/// From the next step on, lowers z_0 of the supports of the spheres whose centre lies in
/// `region` (of material index `material`, if >= 0) at `speed` [m/s] until `depth` [m]
/// below its current value. Returns the number of supports set moving.
std::int64_t lower_supports(SimulationState& s, const RegionDef& region, std::int32_t material, double speed,
                            double depth);
/// Adds the support stage to the stage list (when the store is not empty).
void add_support_stage(SimulationState& s);

/// Spring energy at N+1/2 [J].
double support_elastic_energy(const SimulationState& s);
/// The booked centring plus the pending term of the last step [J].
double support_centring(const SimulationState& s);
/// Sum of the support forces on the spheres, F_z = -k_s (z - z_0), now [N].
double support_force_sum(const SimulationState& s);

}  // namespace voidspan::dem
