// Persistent particle-sheet contacts (fem-dem §2.6): slots keyed by (particle, sheet,
// slot), not by triangle, so the tangential spring survives a change of element. The
// store is sorted by (sphere, sheet, slot order of the step) and is the only state of
// the contact that a checkpoint must hold (the broad phase is rebuilt on restart and
// gives bitwise the same contacts).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <tuple>
#include <vector>

namespace voidspan::dem {

struct SheetContactStore {
  std::vector<std::uint32_t> sphere;   ///< particle sphere index
  std::vector<std::uint32_t> sheet;
  std::vector<std::uint32_t> feature;  ///< global feature id (SheetTopology)
  std::vector<std::uint32_t> age;      ///< steps since the slot was created
  std::vector<std::int8_t> side;       ///< +1 upper (+n) face, -1 lower face
  std::vector<std::uint8_t> sliding;   ///< Coulomb cap active at the last step
  std::vector<double> nx, ny, nz;      ///< unit normal, sheet -> particle
  std::vector<double> ftx, fty, ftz;   ///< tangential force on the particle [N]
  std::vector<double> qx, qy, qz;      ///< closest point on the mid-surface [m]
  std::vector<double> w0, w1, w2;      ///< weights on the feature's canonical nodes
  std::vector<double> un;              ///< overlap U_n [m]
  std::vector<double> kn, kt;          ///< k_ni, k_ti of the contact [N/m]
  std::vector<double> fx, fy, fz;      ///< total force on the particle (F_n n + F_t) [N]

 private:
  // Defined before its first use: a deduced return type must be seen before the member
  // bodies that call it are parsed (clang enforces this inside the class too).
  static constexpr auto members() {
    using S = SheetContactStore;
    return std::make_tuple(&S::sphere, &S::sheet, &S::feature, &S::age, &S::side, &S::sliding, &S::nx, &S::ny,
                           &S::nz, &S::ftx, &S::fty, &S::ftz, &S::qx, &S::qy, &S::qz, &S::w0, &S::w1, &S::w2,
                           &S::un, &S::kn, &S::kt, &S::fx, &S::fy, &S::fz);
  }

 public:
  std::size_t size() const { return sphere.size(); }

  /// Calls f on every array, integers first, then doubles: one list for resize,
  /// compaction, permutation and checkpointing, so no array is ever forgotten.
  template <class F>
  void for_each_array(F&& f) {
    std::apply([&](auto... m) { (f(this->*m), ...); }, members());
  }
  template <class F>
  void for_each_array(F&& f) const {
    std::apply([&](auto... m) { (f(this->*m), ...); }, members());
  }
  /// f(a_array, b_array) for the same member of two stores.
  template <class F>
  static void for_each_array_pair(SheetContactStore& a, const SheetContactStore& b, F&& f) {
    std::apply([&](auto... m) { (f(a.*m, b.*m), ...); }, members());
  }

  void resize(std::size_t n) {
    for_each_array([n](auto& v) { v.resize(n); });
  }

};

/// Elastic energy stored in slot k: k_n U_n^2 / 2 + |F_t|^2 / (2 k_t) [J].
inline double sheet_slot_elastic_energy(const SheetContactStore& s, std::size_t k) {
  const double ft2 = s.ftx[k] * s.ftx[k] + s.fty[k] * s.fty[k] + s.ftz[k] * s.ftz[k];
  return 0.5 * s.kn[k] * s.un[k] * s.un[k] + 0.5 * ft2 / s.kt[k];
}

/// Tangential spring energy of slot k, released as heat when the contact is lost.
inline double sheet_slot_tangential_energy(const SheetContactStore& s, std::size_t k) {
  return 0.5 * (s.ftx[k] * s.ftx[k] + s.fty[k] * s.fty[k] + s.ftz[k] * s.ftz[k]) / s.kt[k];
}

/// Follows a renumbering of the spheres (spatial sort, removal): new sphere k is old
/// sphere order[k] (the engine's gather convention, particles/permute.h); `order` may be
/// shorter than the old count. Slots of removed spheres are dropped and their tangential
/// spring energy is returned (book it as friction heat); the rest are relabelled and
/// re-sorted stably by the new index. The broad phase must be rebuilt afterwards.
double remap_sheet_contact_spheres(SheetContactStore& s, std::span<const std::uint32_t> order,
                                   std::size_t n_old_spheres);

}  // namespace voidspan::dem
