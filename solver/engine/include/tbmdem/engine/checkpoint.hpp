#pragma once
// Checkpoints of a Simulation ("--resume continues a killed run to bitwise
// the same result"). A checkpoint holds every field of the engine that evolves in a
// run — particle arrays (sleeping flags included), the pair lists' persistent state
// and last forces, each boundary's motion, loads and wake setting, the sleeping
// chunks, the energy budget, bond counts, broken bonds, run statistics, step, time
// and Δt — but no shapes and no laws: it is restored into a Simulation the caller
// builds from the same spheres, law, options and boundaries (the same count and
// order), typically before its first run. That Simulation then continues bitwise as
// the saved one would have, on any thread count. (With sleeping on, the statistic
// of interacting pair-steps also depends on where run() calls end: checkpoint
// between run() calls the uninterrupted run would also make.)
//
// Format (version kCheckpointFormatVersion), little-endian as in memory:
//   "TBMDEMCK"  u32 version  u32 byte-order mark 0x01020304  u64 payload bytes
//   u32 tag length, tag bytes  u64 spheres  u64 pairs  u64 boundaries
//   payload (the field list in simulation_checkpoint.cpp, visit_state)
//   u64 scene-state bytes, scene state (what the scene adds: a cut's passes and history)
//   u64 FNV-1a of every byte before it (header, payload and scene state)
// Nothing of it is used before its length and checksum are checked, and a file that
// goes on beyond them is refused too: every byte is covered.
// Restoring refuses (tbmdem::InputError, one sentence) a stream that is not a
// checkpoint, another version or byte order, a truncated or damaged file (checksum),
// another sphere or boundary count, other spheres (radius or mass by index) or
// another scene tag (by the first differing row when both tags are run identities), and
// leaves the Simulation unchanged when it does.

#include <cstdint>
#include <filesystem>
#include <string_view>

#include "tbmdem/engine/simulation.hpp"

namespace tbmdem::dem {

/// Version 2: the ejected-sphere fields of the domain limit; 3: sleeping; 4: the
/// rotation state and moments of moment-carrying bonds; 5: the scene's state inside the
/// checksum.
inline constexpr std::uint32_t kCheckpointFormatVersion = 6;

/// Writes `simulation`'s state to `path` atomically (a killed run leaves the previous
/// checkpoint or the new one, never half of one). `scene_tag`: an opaque string of
/// the scene (e.g. a hash of its canonical input) that read_checkpoint must match.
/// Throws InputError naming the path when it cannot be written.
void write_checkpoint(const Simulation& simulation, const std::filesystem::path& path, std::string_view scene_tag = {},
                      std::string_view scene_state = {});

/// Restores the state saved at `path` into `simulation` (see above) and returns the
/// scene state saved with it. Throws InputError naming the path and what differs;
/// `simulation` is then unchanged.
std::string read_checkpoint(Simulation& simulation, const std::filesystem::path& path, std::string_view scene_tag = {});

}  // namespace tbmdem::dem
