// Rigid clusters (clumps) as bodies (fem-dem §3.2). Members are contiguous spheres of
// the ParticleStore: cluster c owns spheres member_begin[c] .. member_begin[c+1].
// Orientation q maps body -> world; the body frame is the principal frame, so the
// inertia is the diagonal inv_inertia_{1,2,3}. Angular momentum L is in the world frame.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace voidspan::dem {

struct ClusterStore {
  std::vector<double> x, y, z, vx, vy, vz;       // centroid and its velocity
  std::vector<double> Lx, Ly, Lz;                // world angular momentum (half step)
  std::vector<double> wx, wy, wz;                // world angular velocity (half step)
  std::vector<double> qw, qx, qy, qz;            // body -> world
  std::vector<double> fx, fy, fz, tx, ty, tz;    // reduced force / torque about the centroid
  std::vector<double> mass, inv_mass;
  std::vector<double> inv_i1, inv_i2, inv_i3;    // principal inverse inertia (body axes)
  std::vector<double> i_min;                     // smallest principal inertia (dt estimate)
  std::vector<std::int32_t> mobility;            // Mobility enum value
  std::vector<std::int64_t> id;
  std::vector<std::uint32_t> member_begin;       // size()+1 entries, into ParticleStore
  // Body-frame member offsets, indexed by sphere index - member_begin[0].
  std::vector<double> ox, oy, oz;

  std::size_t size() const { return x.size(); }

  /// Per-cluster arrays (not member_begin / offsets), for checkpointing.
  template <class F>
  void for_each_array(F&& f) {
    for (auto* a : {&x, &y, &z, &vx, &vy, &vz, &Lx, &Ly, &Lz, &wx, &wy, &wz, &qw, &qx, &qy, &qz,
                    &fx, &fy, &fz, &tx, &ty, &tz, &mass, &inv_mass, &inv_i1, &inv_i2, &inv_i3, &i_min})
      f(*a);
    f(mobility);
    f(id);
  }
};

}  // namespace voidspan::dem
