// The elastic supports of spheres (scene key sources[].elastic_support; fem-dem §3.8):
// per supported sphere its index, the height z_0 of its unloaded spring and the spring
// stiffness k_s. Sphere-keyed: remapped with the spheres (support/elastic_support.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace voidspan::dem {

struct SupportStore {
  std::vector<std::uint32_t> sphere;  // ascending sphere index
  std::vector<double> z0;             // unloaded height [m]
  std::vector<double> k;              // k_s = E A / H [N/m]
  /// The springs' share of the ledger's time-centring, booked by the support stage
  /// (support/elastic_support.h); without the pending term of the last step.
  double centring = 0.0;
  std::size_t inbox = 0;  // index of the support's SphereForceInbox

  std::size_t size() const { return sphere.size(); }
};

}  // namespace voidspan::dem
