// Cluster stages (present only when the scene has clusters):
//  "cluster_reduce":    F_G = sum f_m, T_G = sum (t_m + (x_m - x_G) x f_m)  (fem-dem §3.2;
//                       member torques are about the member centre, so this is
//                       sum (x_c - x_G) x f, pitfall §3.11.6);
//  "cluster_integrate": leapfrog translation, angular-momentum + quaternion leapfrog
//                       for rotation (never the sphere formula), then member positions
//                       x_m = x_G + R(q) s_m and velocities v_m = v_G + w x (x_m - x_G).
#pragma once

#include "dem_fem/core/stage_list.h"

namespace voidspan::dem {

void cluster_reduce_stage(SimulationState& s);
StageFn select_cluster_integrate_stage(bool local_damping, bool ledger);

/// Places member spheres from the cluster state (build, restart).
void update_cluster_members(SimulationState& s);

}  // namespace voidspan::dem
