#include "dem_fem/checkpoint/checkpoint.h"

#include <cstring>
#include <fstream>
#include <iterator>
#include <type_traits>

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

/// One routine describes the payload for both directions, so writer and reader can
/// never disagree on the order of fields.
class Archive {
 public:
  explicit Archive(std::string* out) : out_(out) {}
  Archive(const char* in, std::size_t n, std::string path) : in_(in), n_(n), path_(std::move(path)) {}

  template <class T>
  void value(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof(T));
  }
  template <class T>
  void vec(std::vector<T>& v) {
    std::uint64_t n = v.size();
    value(n);
    if (in_) {
      if (n > (n_ - pos_) / std::max<std::size_t>(sizeof(T), 1)) fail();
      v.resize(n);
    }
    if (n) bytes(v.data(), n * sizeof(T));
  }
  bool done() const { return pos_ == n_; }

 private:
  void bytes(void* p, std::size_t n) {
    if (out_) {
      out_->append(static_cast<const char*>(p), n);
      return;
    }
    if (n > n_ - pos_) fail();
    std::memcpy(p, in_ + pos_, n);
    pos_ += n;
  }
  [[noreturn]] void fail() const { throw SceneError(path_ + ": checkpoint payload is truncated or corrupt"); }

  std::string* out_ = nullptr;
  const char* in_ = nullptr;
  std::size_t n_ = 0, pos_ = 0;
  std::string path_;
};

void describe(Archive& a, SimulationState& s) {
  a.value(s.step);
  a.value(s.time);
  a.value(s.dt);
  for (auto& b : s.ranges.begin) {
    std::uint64_t v = b;
    a.value(v);
    b = static_cast<std::size_t>(v);
  }
  s.p.for_each_array([&](auto& v) { a.vec(v); });
  s.cold.for_each_array([&](auto& v) { a.vec(v); });
  s.clusters.for_each_array([&](auto& v) { a.vec(v); });
  a.vec(s.clusters.member_begin);
  a.vec(s.clusters.ox);
  a.vec(s.clusters.oy);
  a.vec(s.clusters.oz);
  a.vec(s.walls.point);
  a.vec(s.walls.velocity);
  a.vec(s.walls.point_at_rebuild);
  a.vec(s.pairs.i);
  a.vec(s.pairs.j);
  a.vec(s.pairs.xix);
  a.vec(s.pairs.xiy);
  a.vec(s.pairs.xiz);
  a.vec(s.pairs.state);
  a.vec(s.pairs.force);  // last evaluation's pair forces (outputs read them)
  a.vec(s.wall_contacts.p);
  a.vec(s.wall_contacts.w);
  for (auto* v : {&s.wall_contacts.xix, &s.wall_contacts.xiy, &s.wall_contacts.xiz, &s.wall_contacts.fx,
                  &s.wall_contacts.fy, &s.wall_contacts.fz, &s.wall_contacts.tx, &s.wall_contacts.ty,
                  &s.wall_contacts.tz})
    a.vec(*v);
  a.vec(s.wall_contacts.state);
  a.vec(s.neighbors.x0);
  a.vec(s.neighbors.y0);
  a.vec(s.neighbors.z0);
  a.value(s.neighbors.max_disp2);
  a.value(s.neighbors.builds);
  a.value(s.neighbors.part_cut);
  a.value(s.neighbors.rebuild_requested);
  a.value(s.neighbors.travel);
  a.value(s.neighbors.epoch_step);
  a.value(s.neighbors.active_all);
  a.value(s.neighbors.epochs);
  a.value(s.energy);
  a.value(s.left_domain);
  // Version 2: what build_simulation derives from the particles at build time, so a
  // restart scene without sources continues on the same skin, cell size and domain.
  a.value(s.neighbors.skin);
  a.value(s.neighbors.max_radius);
  for (int k = 0; k < 3; ++k) {
    a.value(s.domain_min[k]);
    a.value(s.domain_max[k]);
  }
}

void restore_payload(SimulationState& s, const char* payload, std::size_t len, const std::string& what) {
  Archive a(payload, len, what);
  std::uint64_t nmat = 0, nwall = 0;
  a.value(nmat);
  a.value(nwall);
  if (nmat != s.materials.count || nwall != s.walls.size())
    throw SceneError(what + " was written for a scene with " + std::to_string(nmat) +
                     " materials and " + std::to_string(nwall) + " wall planes; this scene has " +
                     std::to_string(s.materials.count) + " and " + std::to_string(s.walls.size()));
  describe(a, s);
  if (!a.done()) throw SceneError(what + " has trailing payload bytes (corrupt file)");
  // Slots and offsets are derived. The cross-block j-sides need no saving: each
  // force evaluation rewrites those of touching pairs, and the others are zero.
  build_pair_derived(s.pairs, s.p, s.neighbors.part_cut);
  s.dt_estimate.chosen_s = s.dt;
}


}  // namespace

void snapshot_state(const SimulationState& s, std::string& payload) {
  payload.clear();  // keeps the capacity: a repeated snapshot allocates nothing
  Archive a(&payload);
  std::uint64_t nmat = s.materials.count, nwall = s.walls.size();
  a.value(nmat);
  a.value(nwall);
  describe(a, const_cast<SimulationState&>(s));  // writing does not modify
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
