#include "dem_fem/sheet/sheet_contact_store.h"

#include <algorithm>
#include <stdexcept>

namespace voidspan::dem {

double remap_sheet_contact_spheres(SheetContactStore& s, std::span<const std::uint32_t> order,
                                   std::size_t n_old_spheres) {
  constexpr std::uint32_t kGone = 0xffffffffu;
  std::vector<std::uint32_t> new_of_old(n_old_spheres, kGone);
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (order[k] >= n_old_spheres) throw std::invalid_argument("remap_sheet_contact_spheres: order out of range");
    new_of_old[order[k]] = static_cast<std::uint32_t>(k);
  }
  double released = 0.0;
  std::vector<std::uint32_t> keep;
  keep.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.sphere[i] >= n_old_spheres) throw std::invalid_argument("remap_sheet_contact_spheres: slot sphere out of range");
    if (new_of_old[s.sphere[i]] == kGone)
      released += sheet_slot_tangential_energy(s, i);
    else
      keep.push_back(static_cast<std::uint32_t>(i));
  }
  // Stable: the slots of one sphere keep their (sheet, slot) order.
  std::stable_sort(keep.begin(), keep.end(), [&](std::uint32_t a, std::uint32_t b) {
    return new_of_old[s.sphere[a]] < new_of_old[s.sphere[b]];
  });
  s.for_each_array([&](auto& v) {
    auto g = v;
    v.resize(keep.size());
    for (std::size_t k = 0; k < keep.size(); ++k) v[k] = g[keep[k]];
  });
  for (auto& sp : s.sphere) sp = new_of_old[sp];
  return released;
}

}  // namespace voidspan::dem
