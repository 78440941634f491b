#include "dem_fem/checkpoint/checkpoint.h"

#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <type_traits>

#include "dem_fem/core/archive.h"
#include "dem_fem/store/pair_csr.h"
#include "dem_fem/def/errors.h"
#include "dem_fem/core/simulation_state.h"

namespace voidspan::dem {

namespace {

constexpr char kMagic[8] = {'V', 'S', 'D', 'E', 'M', 'C', 'K', 'P'};

std::uint64_t fnv1a(const char* data, std::size_t n) {
  std::uint64_t h = 1469598103934665603ULL;
  for (std::size_t k = 0; k < n; ++k) {
    h ^= static_cast<unsigned char>(data[k]);
    h *= 1099511628211ULL;
  }
  return h;
}

void describe_clock(Archive& a, SimulationState& s) {
  a.value(s.step);
  a.value(s.time);
  a.value(s.dt);
  a.value(s.dt_previous);
  a.value(s.left_domain);
}

void describe_particles(Archive& a, SimulationState& s) {
  for (auto& b : s.ranges.begin) {
    std::uint64_t v = b;
    a.value(v);
    b = static_cast<std::size_t>(v);
  }
  s.p.for_each_array([&](auto& v) { a.vec(v); });
  s.cold.for_each_array([&](auto& v) { a.vec(v); });
}

void describe_clusters(Archive& a, SimulationState& s) {
  s.clusters.for_each_array([&](auto& v) { a.vec(v); });
  a.vec(s.clusters.member_begin);
  a.vec(s.clusters.ox);
  a.vec(s.clusters.oy);
  a.vec(s.clusters.oz);
}

void describe_walls(Archive& a, SimulationState& s) { s.walls.for_each_array([&](auto& v) { a.vec(v); }); }
void describe_pairs(Archive& a, SimulationState& s) { s.pairs.for_each_array([&](auto& v) { a.vec(v); }); }
void describe_wall_contacts(Archive& a, SimulationState& s) { s.wall_contacts.for_each_array([&](auto& v) { a.vec(v); }); }

void describe_neighbors(Archive& a, SimulationState& s) {
  s.neighbors.for_each_array([&](auto& v) { a.vec(v); });
  s.neighbors.for_each_value([&](auto& v) { a.value(v); });
}

void describe_energy(Archive& a, SimulationState& s) { a.value(s.energy); }

void describe_domain(Archive& a, SimulationState& s) {
  for (int k = 0; k < 3; ++k) {
    a.value(s.domain_min[k]);
    a.value(s.domain_max[k]);
  }
}

/// What the payload must match before any section is read: the scene's material and
/// wall counts (the stores are sized by the checkpoint, these by the scene).
struct SceneShape {
  std::uint64_t materials = 0, walls = 0;
};

SceneShape shape_of(const SimulationState& s) { return {s.materials.count, s.walls.size()}; }

void restore_payload(SimulationState& s, const char* payload, std::size_t len, const std::string& what) {
  Archive a(payload, len, what);
  SceneShape got;
  a.value(got);
  const SceneShape want = shape_of(s);
  if (got.materials != want.materials || got.walls != want.walls)
    throw SceneError(what + " was written for a scene with " + std::to_string(got.materials) + " materials and " +
                     std::to_string(got.walls) + " wall planes; this scene has " + std::to_string(want.materials) +
                     " and " + std::to_string(want.walls));
  std::uint64_t count = 0;
  a.value(count);
  struct Found {
    std::size_t offset = 0, length = 0;
  };
  std::map<std::string, Found> found;
  for (std::uint64_t k = 0; k < count; ++k) {
    std::string name;
    a.str(name);
    std::uint64_t n = 0;
    a.value(n);
    const std::size_t at = a.position();
    a.skip(n);
    found[name] = Found{at, static_cast<std::size_t>(n)};
  }
  if (!a.done()) throw SceneError(what + " has trailing payload bytes (corrupt file)");
  for (const StateSection& sec : s.sections) {
    const auto it = found.find(sec.name);
    if (it == found.end())
      throw SceneError(what + " has no \"" + sec.name + "\" section: it was written by a scene without that part");
    Archive part(payload + it->second.offset, it->second.length, what + " (section \"" + sec.name + "\")");
    sec.describe(part, s);
    if (!part.done()) throw SceneError(what + " section \"" + sec.name + "\" has trailing bytes (corrupt file)");
    found.erase(it);
  }
  if (!found.empty())
    throw SceneError(what + " has a \"" + found.begin()->first + "\" section that this scene has no part for");
  // Slots and offsets are derived. The cross-block j-sides need no saving: each
  // force evaluation rewrites those of touching pairs, and the others are zero.
  build_pair_derived(s.pairs, s.p, s.neighbors.part_cut);
  // The active sublist's skin follows the restored skin (derived, not saved): without
  // it a restart ran without the sublist, whose epochs bound the Verlet rebuilds
  // (active_pairs.h), so the lists were rebuilt at other steps (not bitwise). Here it
  // covers the checkpoint file and the in-memory snapshots alike.
  s.neighbors.inner_skin = s.def.neighbors.inner_skin_fraction * s.neighbors.skin;
  s.dt_estimate.chosen_s = s.dt;
}

}  // namespace

void register_core_sections(SimulationState& s) {
  for (const StateSection& sec :
       {StateSection{"clock", &describe_clock}, StateSection{"particles", &describe_particles},
        StateSection{"clusters", &describe_clusters}, StateSection{"walls", &describe_walls},
        StateSection{"pairs", &describe_pairs}, StateSection{"wall_contacts", &describe_wall_contacts},
        StateSection{"neighbors", &describe_neighbors}, StateSection{"energy", &describe_energy},
        StateSection{"domain", &describe_domain}})
    s.sections.push_back(sec);
}

void snapshot_state(const SimulationState& cs, std::string& payload) {
  SimulationState& s = const_cast<SimulationState&>(cs);  // writing does not modify
  payload.clear();  // keeps the capacity: a repeated snapshot allocates nothing
  Archive a(&payload);
  SceneShape shape = shape_of(s);
  a.value(shape);
  std::uint64_t count = s.sections.size();
  a.value(count);
  for (const StateSection& sec : s.sections) {
    std::string name = sec.name;
    a.str(name);
    const std::size_t at = payload.size();
    std::uint64_t n = 0;
    a.value(n);  // patched below
    sec.describe(a, s);
    n = payload.size() - at - sizeof n;
    std::memcpy(payload.data() + at, &n, sizeof n);
  }
}

void write_checkpoint_file(const SimulationState& s, const std::string& path) {
  std::string payload;
  snapshot_state(s, payload);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw SimulationFailure(path + ": cannot open checkpoint for writing");
  const std::uint32_t version = kCheckpointVersion;
  const std::uint64_t len = payload.size(), sum = fnv1a(payload.data(), payload.size());
  out.write(kMagic, sizeof kMagic);
  out.write(reinterpret_cast<const char*>(&version), sizeof version);
  out.write(reinterpret_cast<const char*>(&len), sizeof len);
  out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
  out.write(reinterpret_cast<const char*>(&sum), sizeof sum);
  if (!out) throw SimulationFailure(path + ": writing the checkpoint failed");
}

void read_checkpoint_file(SimulationState& s, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError("/restart_from: cannot open checkpoint \"" + path + "\"");
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t head = sizeof kMagic + sizeof(std::uint32_t) + sizeof(std::uint64_t);
  if (data.size() < head || std::memcmp(data.data(), kMagic, sizeof kMagic) != 0)
    throw SceneError("/restart_from: \"" + path + "\" is not a voidspan DEM checkpoint (bad magic)");
  std::uint32_t version = 0;
  std::uint64_t len = 0, sum = 0;
  std::memcpy(&version, data.data() + sizeof kMagic, sizeof version);
  std::memcpy(&len, data.data() + sizeof kMagic + sizeof version, sizeof len);
  if (version != kCheckpointVersion)
    throw SceneError("/restart_from: \"" + path + "\" has format version " + std::to_string(version) +
                     ", this build reads version " + std::to_string(kCheckpointVersion));
  if (data.size() != head + len + sizeof sum)
    throw SceneError("/restart_from: \"" + path + "\" is truncated (" + std::to_string(data.size()) + " bytes, expected " +
                     std::to_string(head + len + sizeof sum) + ")");
  std::memcpy(&sum, data.data() + head + len, sizeof sum);
  if (sum != fnv1a(data.data() + head, len))
    throw SceneError("/restart_from: \"" + path + "\" fails its checksum (corrupt file)");
  restore_payload(s, data.data() + head, len, "/restart_from: \"" + path + "\"");
}

void restore_state(SimulationState& s, const std::string& snapshot) {
  restore_payload(s, snapshot.data(), snapshot.size(), "in-memory snapshot");
}

}  // namespace voidspan::dem
