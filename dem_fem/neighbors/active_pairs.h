// The active pair sublist: the pairs of the Verlet list that can touch before the
// sublist is next rebuilt. In the settled 10k bench bed 39.5k pairs are listed (skin
// 5 mm) and 22k touch; the kernel used to test all of them every step.
//
// Epochs. The Verlet build starts one; its x0 are the sphere centres then. The sublist
// keeps the pairs closer than R_i + R_j + inner skin at x0, and those in contact. While
// no sphere has moved half the inner skin from x0, a pair left out cannot touch (both
// spheres together have closed less than its gap), so leaving it out changes no result.
// Then the epoch ends: x0 is reset to the present centres and the sublist rebuilt (a
// pass over the Verlet list). The Verlet list itself stays valid while a sphere's
// travel since its build, bounded by the sum of the closed epochs' largest displacements
// plus the open one's, is under half the outer skin (neighbors/verlet_build.cpp).
//
// Results depend on the sublist only through that bound, which can bring a Verlet
// rebuild (and the periodic spatial sort) earlier than the true largest displacement
// would: deterministic, and saved in checkpoints with the epoch.
#pragma once

namespace voidspan::dem {

struct SimulationState;

/// Ends the epoch when the largest displacement since x0 reaches half the inner skin,
/// and (re)builds the sublist when it is missing or the epoch changed. An epoch shorter
/// than kMinActiveSteps steps leaves the kernels on the whole list until the next
/// Verlet build (its sublist would cost more than it saves). Called by the neighbor
/// stage after the Verlet check, so the kernels always see a valid sublist.
void refresh_active_pairs(SimulationState& s);

inline constexpr long kMinActiveSteps = 8;

}  // namespace voidspan::dem
