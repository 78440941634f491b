#include "calibration/seed_plan.h"

#include <set>

namespace voidspan::calib {

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double uniform01(std::uint64_t& state) { return static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53; }

SeedPlan make_seed_plan(std::uint64_t master, std::size_t crn_count, std::size_t reserve_count,
                        std::size_t fresh_count) {
  std::uint64_t state = master;
  std::set<std::uint64_t> seen;
  auto draw = [&](std::size_t count) {
    std::vector<std::uint64_t> v;
    while (v.size() < count) {
      const std::uint64_t s = splitmix64(state) >> 32;
      if (seen.insert(s).second) v.push_back(s);
    }
    return v;
  };
  // Each set draws from its own stream, so growing one set leaves the others as they
  // were (a 32-bit collision, skipped to keep the seeds distinct, aside).
  const std::uint64_t base = state;
  SeedPlan p;
  state = base ^ 0x1ULL;
  p.crn = draw(crn_count);
  state = base ^ 0x2000000000000000ULL;
  p.reserve = draw(reserve_count);
  state = base ^ 0x4000000000000000ULL;
  p.fresh = draw(fresh_count);
  return p;
}

}  // namespace voidspan::calib
