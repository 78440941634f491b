// The elastic supports of spheres (scene key sources[].elastic_support; fem-dem §3.8):
// per supported sphere its index, the height z_0 of its unloaded spring and the spring
// stiffness k_s. Sphere-keyed: remapped with the spheres (support/elastic_support.cpp).
// A lowered support (stage action lower_support, a trapdoor moved down at a controlled
// rate) moves z_0 down at `rate` until `floor`; both stay empty until a stage lowers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace voidspan::dem {

struct SupportStore {
  std::vector<std::uint32_t> sphere;  // ascending sphere index
  std::vector<double> z0;             // unloaded height [m]
  std::vector<double> k;              // k_s = E A / H [N/m]
  std::vector<double> rate;           // lowering speed of z_0 [m/s], 0 = never lowered (empty: none)
  std::vector<double> floor;          // the z_0 the lowering stops at (and stays at) [m]
  /// Work of the lowered supports on the spheres, cumulative [J] (the ledger's input,
  /// with the walls' work; negative: a trapdoor going down takes energy out).
  double work = 0.0;
  /// The springs' share of the ledger's time-centring, booked by the support stage
  /// (support/elastic_support.h); without the pending term of the last step.
  double centring = 0.0;
  std::size_t inbox = 0;  // index of the support's SphereForceInbox

  std::size_t size() const { return sphere.size(); }
  bool lowering() const { return !rate.empty(); }
};

}  // namespace voidspan::dem
