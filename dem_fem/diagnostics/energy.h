// Energy ledger and state measures computed from the stores on demand (fem-dem §3.4,
// §3.7, §4.12). Cumulative terms (friction, damping, work) are accumulated by the
// stages; the stored terms (kinetic, elastic) are evaluated here.
#pragma once

#include "dem_fem/scene/simulation.h"

namespace voidspan::dem {

double kinetic_translational(const SimulationState& s);
double kinetic_rotational(const SimulationState& s);
double elastic_energy(const SimulationState& s);
EnergyLedger compute_ledger(const SimulationState& s);
/// Records the initial kinetic and elastic energy (build time).
void start_energy_ledger(SimulationState& s);
double compute_unbalanced_force_ratio(const SimulationState& s);
double compute_coordination_number(const SimulationState& s);
std::int64_t count_touching_pairs(const SimulationState& s);

}  // namespace voidspan::dem
