// Gathering permutation shared by the spatial sort and particle removal:
// out[k] = in[order[k]]; `order` may be shorter than `in` (removal).
#pragma once

#include <cstdint>
#include <vector>

namespace voidspan::dem {

template <class T>
void gather_in_place(std::vector<T>& a, const std::vector<std::uint32_t>& order, std::vector<T>& scratch) {
  scratch.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = a[order[k]];
  a.swap(scratch);
}

template <class Store>
void gather_store(Store& s, const std::vector<std::uint32_t>& order) {
  std::vector<double> sd;
  std::vector<std::int32_t> si;
  std::vector<std::int64_t> sl;
  s.for_each_array([&](auto& a) {
    using V = std::decay_t<decltype(a)>;
    if constexpr (std::is_same_v<V, std::vector<double>>) gather_in_place(a, order, sd);
    else if constexpr (std::is_same_v<V, std::vector<std::int32_t>>) gather_in_place(a, order, si);
    else gather_in_place(a, order, sl);
  });
}

}  // namespace voidspan::dem
