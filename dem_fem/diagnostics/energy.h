// Energy ledger and state measures computed from the stores on demand (fem-dem §3.4,
// §3.7, §4.12). Cumulative terms (friction, damping, work) are accumulated by the
// stages; the stored terms (kinetic, elastic) are evaluated here.
//
// Second-order ledger (why the ledger used to be first order, and the fix).
// The leapfrog (v^{n+1/2} = v^{n-1/2} + dt a^n, x^{n+1} = x^n + dt v^{n+1/2}) changes the
// half-step kinetic energy by exactly
//   K^{n+1/2} - K^{n-1/2} = (m/2)(v^+ + v^-).(v^+ - v^-) = F^n . vbar^n dt,  vbar^n = (v^- + v^+)/2,
// so every force works through the time-centred vbar^n (Cundall damping is booked that
// way, exactly; for gravity the sum telescopes to a state function, see energy.cpp).
// The contact law, run before the kick, only sees v^- =
// v^{n-1/2} and books its heat (dashpots c v^-.v^- dt, slip -F_t.v_t^- dt - dE_spring)
// with it. Per step the difference, F_c . (vbar - v^-) dt = F_c . (v^+ - v^-) dt/2, is
// O(dt^2) and does not telescope over a contact (dashpot: ~ (c dt/4)(v_end^2 - v_0^2)
// per collision; slip: ~ F_t . (v_t,end - v_t,0) dt/2 per slip episode, plus the
// stick/slip switches), hence an O(dt) global residual. Measured split on the bundled
// settle scene: all of the O(dt) term is this; elastic storage (half-step K with
// U(x^{n+1})) and gravity are second order by themselves.
// Fix, booked in `centring` (EnergyLedger::contact_time_centring):
//  1. integrators (fused in the kick, one fma per DOF): -F.(v^+ - v^-) dt/2 -
//     T.(w^+ - w^-) dt/2, with F, T the whole contact force and torque of the step;
//  2. kernels, normal spring: its part of 1., -g.(v^+ - v^-) dt/2 with g = k_n delta n, is
//     not wanted. With the elastic energy taken at N+1/2 (energy.cpp) the leapfrog
//     keeps K + U_n of a normal spring up to a telescoping term, k_n/4 (u_n dt)^2, with
//     no centring at all; booking it would add an error of k_n/2 (u_n dt)^2 a step,
//     several times the gravity work at safety 0.2. So the kernels book the opposite,
//     k_n dt/2 sum_n (delta n)^n.(u^{n+1/2} - u^{n-1/2}) per contact, summed by parts
//     so that it needs only what the kernel has (cundall_strack.h,
//     spring_centring_term): k_n dt/2 ((delta n)^{n-1} - (delta n)^n).u^{n-1/2} each
//     step, the first term left out at onset; the remainder, k_n dt/2 (delta n)^n.
//     u^{n+1/2}, is booked when the contact opens and added when the ledger is read
//     while it touches (contacts/spring_lag.h). For spheres the sum is exact to
//     round-off: the bundled settle scene's residual is the same to 12 digits as with
//     the earlier per-sphere sums of g that the integrators subtracted from F (those
//     cost three stores per contact side, three loads per sphere and 24 bytes per cross
//     pair). Cluster members move by the quaternion update, not by dt v, so there the
//     sum by parts is exact only to O(dt^2) per step (clusters example: 2.6e-4 against
//     3.0e-4 before);
//  3. kernels, sticking contacts: + k_t/2 |v_t dt|^2 (the law's incremental spring books
//     -F_t.v_t dt = dE_spring + c_t v_t^2 dt + k_t/2 |v_t dt|^2 and drops the last term;
//     the centring of F_t in 1. contains its opposite).
// Separately (O(1), not O(dt)): when a contact opens, the tangential spring energy
// k_t/2 |xi|^2 is released and must be booked as friction heat; with dashpots the
// capped spring is not small at separation (F_n = k_n delta - c_n v_n < 0 there).
// Result: residual / 4 when dt halves (energy_balance_test, ConvergenceOrder).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem_fem/def/values.h"

namespace voidspan::dem {

struct SimulationState;

double kinetic_translational(const SimulationState& s);
double kinetic_rotational(const SimulationState& s);
double elastic_energy(const SimulationState& s);
/// Phi = sum m g.(x - dt/2 v) over the moving bodies (spheres, clusters): the work of
/// gravity since the start is Phi - Phi(start) (energy.cpp); the per-body terms are
/// for banking bodies that leave the run.
double gravity_potential_term(const SimulationState& s);
double gravity_term_of_sphere(const SimulationState& s, std::size_t i);
double gravity_term_of_cluster(const SimulationState& s, std::size_t c);
EnergyLedger compute_ledger(const SimulationState& s);
/// Records the initial kinetic and elastic energy (build time).
void start_energy_ledger(SimulationState& s);

/// The state before the first step (positions and the given velocities v(0)), by id.
/// The first step kicks by dt/2 (SimulationState::dt_previous), so from then on the run
/// is the leapfrog started from v^{-1/2} = 2 v(0) - v^{1/2}, a level the ledger's start
/// (kinetic energy, the springs' N = -1 level, gravity's Phi = m g.(x - dt/2 v)) did not
/// see: correct_ledger_start re-evaluates the three at x(0) with that velocity after the
/// first step (and restores the state), so the ledger stays exact to second order for
/// launched bodies and contacts touching at t = 0 (an O(dt) offset otherwise).
struct LedgerStart {
  std::vector<std::int64_t> sphere_id, cluster_id;
  std::vector<double> sphere_v;   // x y z vx vy vz wx wy wz, array after array (every sphere)
  std::vector<double> cluster_v;  // x y z vx vy vz wx wy wz Lx Ly Lz, array after array
};
LedgerStart capture_ledger_start(const SimulationState& s);
void correct_ledger_start(SimulationState& s, const LedgerStart& start);
/// After the first step at a changed dt: the kick was (dt_previous + dt) / 2 while Phi
/// telescopes by dt (set_time_step banked Phi's jump at the change): banks the
/// difference of gravity's work, (kick - dt) sum m g.(v^- + v^+) / 2.
void bank_kick_change(SimulationState& s, const LedgerStart& before, double kick);
double compute_unbalanced_force_ratio(const SimulationState& s);
double compute_coordination_number(const SimulationState& s);
std::int64_t count_touching_pairs(const SimulationState& s);
/// The bodies the unbalanced-force ratio averages over: moving spheres and free clusters.
std::int64_t count_free_bodies(const SimulationState& s);
std::int64_t count_touching_wall_contacts(const SimulationState& s);

}  // namespace voidspan::dem
