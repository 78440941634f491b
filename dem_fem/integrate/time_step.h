// Time-step estimates (fem-dem §3.3).
//  critical: yade's GlobalStiffnessTimeStepper generalised to clusters. Per body and
//    world axis a, from the current contacts:
//      K_a   = sum [(k_n - k_t) n_a^2 + k_t]                                (translation)
//      K_r,a = sum [k_n ((e_a x r).n)^2 + k_t (|e_a x r|^2 - ((e_a x r).n)^2)]  (rotation)
//    with r = x_c - x_G (so a cluster's lever arm includes the member offset and normal
//    forces make torque). dt_crit = sqrt(2) min sqrt(m/K_a), sqrt(I_min/K_r,a): the
//    Gershgorin bound of the stiffness matrix row, exact for a uniform chain. A body with
//    no contact is assumed to have one of its own material's k_n (so the estimate is
//    finite and a loose start does not hide a stiff step).
//  default: dt = safety * min_body sqrt(m / k_max) (and sqrt(I_min / (k_max r_max^2)) for
//    clusters), k_max the stiffest pair k_n of the scene; safety = 0.2 by default, i.e.
//    ~16 steps per contact duration pi sqrt(m*/k) and ~7x below dt_crit of a single contact.
#pragma once

#include <cstddef>
#include <cstdint>

#include "dem_fem/def/values.h"

namespace voidspan::dem {

struct SimulationState;

TimeStepEstimate estimate_critical_time_step(const SimulationState& s);
/// The particles' step and the body that sets it (TimeStepLimits' particle fields, times
/// `safety`; particles_s is +inf when no body can move).
TimeStepLimits particle_time_step_limit(const SimulationState& s, double safety);
/// The default step from those limits; throws when no body can move and dt_s is not given.
double default_time_step(const SimulationState& s, const TimeStepLimits& limits);

}  // namespace voidspan::dem
