// Structure-of-arrays particle stores (architecture.md, dem_fem/particles/).
// ParticleStore holds what the hot loops read every step; ParticleColdStore what only
// setup, output and diagnostics read. Index order is internal: spheres sorted by
// mobility range, then cluster members (see SphereRanges), re-sorted spatially now and then.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace voidspan::dem {

struct ParticleStore {
  std::vector<double> x, y, z;     // centre [m]
  std::vector<double> vx, vy, vz;  // velocity at the last half step [m/s]
  std::vector<double> wx, wy, wz;  // angular velocity (world) [rad/s]
  std::vector<double> fx, fy, fz;  // contact + wall force of this step [N]
  std::vector<double> tx, ty, tz;  // torque about the sphere centre [N m]
  std::vector<double> radius;
  std::vector<double> inv_mass;     // of the owning body (cluster mass for members), 0 = immobile
  std::vector<double> inv_inertia;  // sphere: 1/(0.4 m R^2); members: unused (body inertia)
  std::vector<std::int32_t> material;
  std::vector<std::int32_t> cluster;  // owning cluster index, -1 for a free sphere

  std::size_t size() const { return x.size(); }

  /// Calls f on every array (doubles first, then int32): one place for resize,
  /// permutation and serialisation so no array is ever forgotten.
  template <class F>
  void for_each_array(F&& f) {
    for (auto* a : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz,
                    &radius, &inv_mass, &inv_inertia})
      f(*a);
    f(material);
    f(cluster);
  }
};

/// Copies row k of a force and torque source (any type with fx..tz indexable by k:
/// chunks, inboxes, contact stores) into row i of `to` (Add = false) or adds it.
template <bool Add, class To, class From>
inline void put_wrench(To& to, std::size_t i, const From& from, std::size_t k) {
  if constexpr (Add) {
    to.fx[i] += from.fx[k], to.fy[i] += from.fy[k], to.fz[i] += from.fz[k];
    to.tx[i] += from.tx[k], to.ty[i] += from.ty[k], to.tz[i] += from.tz[k];
  } else {
    to.fx[i] = from.fx[k], to.fy[i] = from.fy[k], to.fz[i] = from.fz[k];
    to.tx[i] = from.tx[k], to.ty[i] = from.ty[k], to.tz[i] = from.tz[k];
  }
}

struct ParticleColdStore {
  std::vector<std::int64_t> id;  // stable sphere id (scene order)

  template <class F>
  void for_each_array(F&& f) {
    f(id);
  }
};

/// Index ranges of the sphere store, in this order: free spheres, translation-only,
/// vertical-only, fixed, cluster members. begin[k]..begin[k+1] is range k; integrators
/// loop over their range only, so fixed items cost nothing.
struct SphereRanges {
  enum Range : int { kFree = 0, kNoRotation, kVertical, kFixed, kMembers, kCount };
  std::array<std::size_t, kCount + 1> begin{};
  std::size_t first(int r) const { return begin[static_cast<std::size_t>(r)]; }
  std::size_t last(int r) const { return begin[static_cast<std::size_t>(r) + 1]; }
  std::size_t spheres_end() const { return begin[kMembers]; }
  std::size_t end() const { return begin[kCount]; }
};

}  // namespace voidspan::dem
