// The contact law's compile-time variant for a scene (cundall_strack.h: Viscous, Zeta,
// Ledger; Single: one material, parameters in registers), picked once at build time by
// the pair and wall kernels alike.
#pragma once

#include "dem_fem/model/material_table.h"

namespace voidspan::dem {

/// make.template operator()<Viscous, Zeta, Ledger, Single>() for the variant the
/// materials and the ledger setting call for; returns what it returns.
template <class Make>
auto pick_law_variant(const MaterialTable& m, bool ledger, const Make& make) {
  const bool single = m.count == 1;
  const auto with = [&]<bool Viscous, bool Zeta, bool Ledger>() {
    return single ? make.template operator()<Viscous, Zeta, Ledger, true>()
                  : make.template operator()<Viscous, Zeta, Ledger, false>();
  };
  const auto damping = [&]<bool Ledger>() {
    if (!m.any_viscous) return with.template operator()<false, false, Ledger>();
    return m.any_zeta ? with.template operator()<true, true, Ledger>() : with.template operator()<true, false, Ledger>();
  };
  return ledger ? damping.template operator()<true>() : damping.template operator()<false>();
}

}  // namespace voidspan::dem
