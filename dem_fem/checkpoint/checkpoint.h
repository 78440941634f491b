// Binary checkpoint of the full dynamic state (positions, velocities, spins, clusters,
// walls, contact histories, Verlet reference state and skin, domain box, step counter,
// energy ledger).
// Layout: magic "VSDEMCKP", u32 format version, u64 payload length, payload, u64 FNV-1a
// of the payload. Payload: the scene's material and wall counts, then the sections
// (name, u64 length, bytes) in registration order. Restoring it into a simulation built from the same scene continues
// bitwise identically (the derived CSR offsets are rebuilt deterministically).
#pragma once

#include <string>

namespace voidspan::dem {

// 2: also carries the Verlet skin, the largest radius and the domain box.
// 3: pair forces stored as 3 doubles per pair (the 64-byte per-pair j-side is gone).
// 4: the energy accumulators carry the time-centring term of the second-order ledger.
// 5: wall contacts no longer carry per-contact dissipation (summed per sphere block);
//    the two-part cut of the sphere order is kept.
// 6: the energy accumulators carry the offset of the work of gravity (a state function)
//    instead of its per-step sum.
// 7: the time-centring term includes the normal springs' share, less the lag of the
//    contacts still touching (contacts/spring_lag.h); a format-6 value would be off by it.
// 8: the neighbour state carries the active pair sublist's epoch (travel since the
//    Verlet build, the epoch's first step, the whole-list flag); x0 is the epoch's start.
// 9: the payload is a list of named sections, one per store (core/state_registry.h),
//    read by name; a body type adds its own.
// 10: the clock carries the previous step (the kick of the next step, so a checkpoint
//    taken before the first step restarts with the half kick from v(0)).
inline constexpr unsigned kCheckpointVersion = 10;

struct SimulationState;

/// Registers the sections of the core stores (clock, particles, clusters, walls, pairs,
/// wall contacts, neighbours, energy, domain), at build.
void register_core_sections(SimulationState& s);
/// The payload alone (no header, no checksum; `payload` is overwritten, its capacity
/// reused) and its restore into a state built from the same scene. SceneError on a
/// payload that does not fit the scene.
void snapshot_state(const SimulationState& s, std::string& payload);
void restore_state(SimulationState& s, const std::string& snapshot);
/// The file: header, payload, checksum. SimulationFailure when it cannot be written,
/// SceneError (naming /restart_from) when it cannot be read or does not fit.
void write_checkpoint_file(const SimulationState& s, const std::string& path);
void read_checkpoint_file(SimulationState& s, const std::string& path);

}  // namespace voidspan::dem
