// Checkpoints of a Simulation: the format is described in checkpoint.hpp, the list
// of serialized fields is SimulationCheckpoint::visit_state below.
#include <algorithm>
#include <bit>
#include <concepts>
#include <cstring>
#include <fstream>
#include <istream>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "tbmdem/engine/checkpoint.hpp"
#include "tbmdem/engine/checkpoint_fields.hpp"
#include "tbmdem/engine/neighbour_search.hpp"
#include "tbmdem/engine/run_identity.hpp"
#include "tbmdem/models/atomic_write.hpp"
#include "tbmdem/models/fnv1a.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

namespace {

static_assert(sizeof(double) == 8 && sizeof(std::size_t) == 8 && sizeof(bool) == 1,
              "the checkpoint format stores doubles, sizes and flags as 8, 8 and 1 bytes");
static_assert(std::endian::native == std::endian::little, "the checkpoint format is little-endian as in memory");

constexpr char kMagic[8] = {'T', 'B', 'M', 'D', 'E', 'M', 'C', 'K'};
constexpr std::uint32_t kByteOrderMark = 0x01020304u;
constexpr std::size_t kMaxTagBytes = 65536;
// Offsets in the header: magic, version, byte-order mark, payload bytes, tag length.
constexpr std::size_t kVersionAt = 8, kByteOrderAt = 12, kPayloadBytesAt = 16, kTagLengthAt = 24, kTagAt = 28;
// Fewest bytes one element of a variable-length list takes in the payload: a count
// read from the file is refused before anything is allocated if the rest is shorter.
constexpr std::size_t kPairBytes = 2 * 4 + 2 * 1 + 4 * 8 + 6 * 8;
constexpr std::size_t kBoundaryPairBytes = 4 + 2 + 13 * 8;
constexpr std::size_t kBrokenBondBytes = 3 * 8 + 2 * 4 + 1 + 8 + 8;

/// The checksum of a checkpoint: FNV-1a (models/fnv1a.hpp) from the engine's basis.
std::uint64_t fnv1a(const char* data, std::size_t bytes) { return models::fnv1a_64(data, bytes, kEngineHashBasis); }

template <class T>
concept Raw = std::is_arithmetic_v<T> || std::is_enum_v<T>;

template <Raw T>
void put(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}
template <Raw T>
T get(const std::string& in, std::size_t at) {
  T v;
  std::memcpy(&v, in.data() + at, sizeof v);
  return v;
}

/// Reads until `bytes` holds `total` bytes or the stream ends (in chunks, so a
/// damaged length never allocates more than the stream holds). False at the end.
bool fill(std::istream& in, std::string& bytes, std::size_t total) {
  constexpr std::size_t kChunk = std::size_t(1) << 20;
  while (bytes.size() < total) {
    const std::size_t old = bytes.size(), want = std::min(kChunk, total - old);
    bytes.resize(old + want);
    in.read(bytes.data() + old, std::streamsize(want));
    const auto got = std::size_t(std::max<std::streamsize>(in.gcount(), 0));
    bytes.resize(old + got);
    if (got < want) return false;
  }
  return true;
}

/// A tag as text for a message: printable ASCII as is, the rest as \xNN, at most 64 characters.
std::string quoted(std::string_view tag) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string s = "\"";
  for (std::size_t k = 0; k < tag.size() && k < 64; ++k) {
    const auto c = static_cast<unsigned char>(tag[k]);
    if (c >= 0x20 && c < 0x7f && c != '"' && c != '\\') {
      s += char(c);
    } else {
      s += "\\x";
      s += kHex[c >> 4];
      s += kHex[c & 15];
    }
  }
  if (tag.size() > 64) s += "...";
  return s + "\"";
}

/// Refuses a checkpoint of other inputs: when both tags are run identities (run_identity.hpp),
/// by the first row that differs; otherwise by the tags themselves.
[[noreturn]] void refuse_other_tag(std::string_view saved, std::string_view own) {
  std::string difference;
  try {
    const RunIdentity then = RunIdentity::parse(saved), now = RunIdentity::parse(own);
    if (!then.rows().empty() && !now.rows().empty())
      difference = then.first_difference(now, "in the checkpoint", "now");
  } catch (const std::invalid_argument&) {  // opaque tags: named as they are
  }
  if (!difference.empty()) throw InputError("it was written for other inputs (" + difference + ").");
  throw InputError("the checkpoint's scene tag is " + quoted(saved) + " but this scene's is " + quoted(own) +
                   ": it was written for other inputs.");
}

std::string plural(std::uint64_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

struct SimulationCheckpoint {
  // ---------------------------------------------------------------------------
  // THE FIELD LIST: every field of a Simulation that evolves in a run, in file
  // order. save_state and restore_state both run this one function (Writer or
  // Reader; Sim is const Simulation or Simulation), so a new evolving field — a
  // per-particle array, a counter, a member of Simulation — is one line here (and a
  // bump of kCheckpointFormatVersion). Not stored, because restore derives them
  // exactly (derive() below) or the next step recomputes them before reading them:
  //   slot_of_sphere_              from particles_.id, as rebuild_lists does
  //   pairs_.stiffness, .damping   ContactLaw::update_constants, a pure function of
  //                                radii, masses, bonded and L0 (as at every rebuild)
  //   pairs_.slot, slots_per_particle   build_gather_slots(i, j)
  //   pairs_.broke                 0 between steps (the breakage stage clears it)
  //   block_sums_                  per-step scratch of the pair pass
  //   search_ (the cell grid)      rebuilt from scratch by every rebuild and resort
  //                                before it is read; grid() after a restore shows
  //                                the target's own last grid until the next rebuild
  // Inputs are not stored either (spheres' shapes, laws, options, boundary shapes):
  // the caller builds them again; radius and mass by sphere are compared on restore.
  // ---------------------------------------------------------------------------
  template <class Archive, class Sim>
  static void visit_state(Archive& ar, Sim& s) {
    // Step, time, Δt and the neighbour-list bookkeeping.
    ar(s.skin_);
    ar(s.dt_);
    ar(s.dt_critical_);
    ar(s.time_);
    ar(s.step_);
    ar(s.initialized_);
    ar(s.needs_rebuild_);
    ar(s.rebuilds_since_resort_);

    // Particles: n entries each, in slot order (the constructor fixed n, the header checked it).
    auto& p = s.particles_;
    const std::size_t n = p.size();
    ar.array(p.x, n);
    ar.array(p.y, n);
    ar.array(p.z, n);
    ar.array(p.vx, n);
    ar.array(p.vy, n);
    ar.array(p.vz, n);
    ar.array(p.wx, n);
    ar.array(p.wy, n);
    ar.array(p.wz, n);
    ar.array(p.fx, n);  // the last step's forces and torques: force()/torque() after a restore
    ar.array(p.fy, n);
    ar.array(p.fz, n);
    ar.array(p.tx, n);
    ar.array(p.ty, n);
    ar.array(p.tz, n);
    ar.array(p.radius, n);  // inputs, but permuted by the re-sorts: stored in slot order
    ar.array(p.mass, n);
    ar.array(p.inv_mass, n);
    ar.array(p.inv_inertia, n);
    ar.array(p.x_ref, n);
    ar.array(p.y_ref, n);
    ar.array(p.z_ref, n);
    ar.array(p.id, n);
    ar.array(p.motion, n);
    ar.array(p.asleep, n);
    ar.array(p.calm, n);

    // Sphere pairs: the state that survives rebuilds, then the last step's forces
    // (pairs of a sleeping chunk keep theirs, and gather reads them again).
    auto& pr = s.pairs_;
    std::size_t pairs = pr.size();
    ar.count(pairs, kPairBytes);
    ar.resize(pr, pairs);  // restore: state sized, results zeroed (n + 1: the padding entry)
    ar.array(pr.i, pairs);
    ar.array(pr.j, pairs);
    ar.array(pr.bonded, pairs);
    ar.array(pr.fresh, pairs);
    ar.array(pr.rest_length, pairs);
    ar.array(pr.utx, pairs);
    ar.array(pr.uty, pairs);
    ar.array(pr.utz, pairs);
    ar.array(pr.fx, pairs);
    ar.array(pr.fy, pairs);
    ar.array(pr.fz, pairs);
    ar.array(pr.sx, pairs);
    ar.array(pr.sy, pairs);
    ar.array(pr.sz, pairs);
    // Moment-carrying bonds (version 4): whether the pairs have a rotation state,
    // then the state and the last step's moments.
    bool rotational = pr.rotational;
    ar(rotational);
    if (rotational != pr.rotational)
      throw InputError(std::string("the checkpoint's pairs ") + (rotational ? "carry" : "carry no") +
                       " bond moments but the simulation's law " + s.law_->name() +
                       (rotational ? " has none" : " has them") + ": it belongs to another scene.");
    if (rotational) {
      ar.array(pr.twist, pairs);
      ar.array(pr.bendx, pairs);
      ar.array(pr.bendy, pairs);
      ar.array(pr.bendz, pairs);
      ar.array(pr.mx, pairs);
      ar.array(pr.my, pairs);
      ar.array(pr.mz, pairs);
    }
    // A law's own per-pair state (version 6): its layout, then its doubles and bytes.
    std::uint32_t law_doubles = pr.law_doubles, law_bytes = pr.law_bytes;
    ar(law_doubles);
    ar(law_bytes);
    if (law_doubles != pr.law_doubles || law_bytes != pr.law_bytes)
      throw InputError("the checkpoint's pairs keep " + std::to_string(law_doubles) + " numbers and " +
                       std::to_string(law_bytes) + " flags of law state each, but the simulation's law " +
                       s.law_->name() + " keeps " + std::to_string(pr.law_doubles) + " and " +
                       std::to_string(pr.law_bytes) + ": it belongs to another scene.");
    ar.array(pr.law_state, pairs * law_doubles);
    ar.array(pr.law_flags, pairs * law_bytes);

    // Sphere–boundary pairs: u_t, then the last step's results.
    auto& bp = s.boundary_pairs_;
    std::size_t boundary_pairs = bp.size();
    ar.count(boundary_pairs, kBoundaryPairBytes);
    ar.resize(bp, boundary_pairs);
    ar.array(bp.particle, boundary_pairs);
    ar.array(bp.boundary, boundary_pairs);
    ar.array(bp.utx, boundary_pairs);
    ar.array(bp.uty, boundary_pairs);
    ar.array(bp.utz, boundary_pairs);
    ar.array(bp.fx, boundary_pairs);
    ar.array(bp.fy, boundary_pairs);
    ar.array(bp.fz, boundary_pairs);
    ar.array(bp.tx, boundary_pairs);
    ar.array(bp.ty, boundary_pairs);
    ar.array(bp.tz, boundary_pairs);
    ar.array(bp.cx, boundary_pairs);
    ar.array(bp.cy, boundary_pairs);
    ar.array(bp.cz, boundary_pairs);
    ar.array(bp.power, boundary_pairs);

    // Boundaries (the header checked their count): motion and loads.
    for (auto& boundary : s.boundaries_) {
      BoundaryState b = boundary->state();
      ar(b.pivot);
      ar(b.pivot_at_build);
      ar(b.velocity);
      ar(b.angular_velocity);
      ar(b.loads.force);
      ar(b.loads.torque);
      ar(b.loads.contacts);
      ar(b.loads.work);
      ar(b.wakes_sleepers);
      ar.restored([&] { boundary->set_state(b); });
    }

    // Sleeping: which chunks of spheres and pairs are at rest, as the last update_sleep
    // left them (stored, not derived: a change since then, such as a sphere ejected in
    // the last step, is not in them until the next update).
    ar.list(s.dormant_pair_chunk_);
    ar.list(s.dormant_particle_chunk_);
    ar(s.free_spheres_);

    // Energy budget.
    auto& e = s.energy_;
    ar(e.kinetic);
    ar(e.elastic);
    ar(e.gravity_potential);
    ar(e.damping_dissipated);
    ar(e.friction_dissipated);
    ar(e.local_damping_dissipated);
    ar(e.bond_breakage);
    ar(e.ejected_kinetic);
    ar(e.sleeping_kinetic);
    ar(e.boundary_work);
    ar(e.prescribed_work);

    // Bonds: counts and the damage field.
    ar(s.bonds_.intact);
    ar(s.bonds_.broken_tension);
    ar(s.bonds_.broken_shear);
    ar(s.bonds_.removed_with_spheres);
    std::size_t broken = s.broken_.size();
    ar.count(broken, kBrokenBondBytes);
    ar.resize(s.broken_, broken);
    for (auto& b : s.broken_) {
      ar(b.position);
      ar(b.sphere_a);
      ar(b.sphere_b);
      ar(b.mode);
      ar(b.step);
      ar(b.time);
    }

    // Run statistics (the timings are not part of the bitwise state; they keep
    // cumulative reports right across a resume).
    auto& st = s.stats_;
    ar(st.steps);
    ar(st.rebuilds);
    ar(st.boundary_rebuilds);
    ar(st.resorts);
    ar(st.ejected);
    ar(st.interacting_pair_steps);
    ar(st.listed_pair_steps);
    ar(st.min_critical_time_step);
    ar(st.awake_sphere_steps);
    ar(st.free_sphere_steps);
    ar(st.seconds.neighbour);
    ar(st.seconds.pair_forces);
    ar(st.seconds.boundary_forces);
    ar(st.seconds.gather);
    ar(st.seconds.breakage);
    ar(st.seconds.integrate);
  }

  static std::string serialize(const Simulation& s, std::string_view tag, std::string_view scene_state) {
    if (tag.size() > kMaxTagBytes)
      throw InputError("the scene tag is " + std::to_string(tag.size()) + " bytes long: it must be at most " +
                       std::to_string(kMaxTagBytes) + ".");
    std::string out;
    out.reserve(kTagAt + tag.size() + 24 + s.memory_bytes() + 64);
    out.append(kMagic, sizeof kMagic);
    put(out, kCheckpointFormatVersion);
    put(out, kByteOrderMark);
    put(out, std::uint64_t(0));  // payload bytes, set below
    put(out, std::uint32_t(tag.size()));
    out.append(tag);
    put(out, std::uint64_t(s.size()));
    put(out, std::uint64_t(s.pairs_.size()));
    put(out, std::uint64_t(s.boundaries_.size()));
    const std::size_t payload_at = out.size();
    CheckpointWriter w(out);
    visit_state(w, s);
    const auto payload_bytes = std::uint64_t(out.size() - payload_at);
    std::memcpy(out.data() + kPayloadBytesAt, &payload_bytes, sizeof payload_bytes);
    put(out, std::uint64_t(scene_state.size()));
    out.append(scene_state);
    put(out, fnv1a(out.data(), out.size()));
    return out;
  }

  /// Recomputes what visit_state does not store (see its list).
  static void derive(Simulation& s) {
    const auto& p = s.particles_;
    for (std::size_t k = 0; k < p.size(); ++k) s.slot_of_sphere_[p.id[k]] = std::uint32_t(k);
    s.update_pair_constants();
    build_gather_slots(p.size(), s.pairs_);
  }

  /// Indices a corrupt payload could carry out of range (a payload that passed its
  /// checksum does not, unless it was crafted): refused before anything uses them.
  static void check_structure(const Simulation& s, std::uint64_t header_pairs) {
    const auto& p = s.particles_;
    const std::size_t n = p.size();
    std::vector<std::uint8_t> seen(n, 0);
    for (std::size_t k = 0; k < n; ++k) {
      if (p.id[k] >= n || seen[p.id[k]]++)
        refuse_malformed("maps slot " + std::to_string(k) + " to sphere " + std::to_string(p.id[k]) +
                         ", which is out of range or taken twice");
    }  // (motion is only ever compared with Motion values, never an index: any byte is safe)
    const auto& pr = s.pairs_;
    if (pr.size() != header_pairs)
      refuse_malformed("holds " + std::to_string(pr.size()) + " pairs but its header says " +
                       std::to_string(header_pairs));
    for (std::size_t q = 0; q < pr.size(); ++q) {
      const bool sorted = q == 0 || pr.i[q - 1] < pr.i[q] || (pr.i[q - 1] == pr.i[q] && pr.j[q - 1] < pr.j[q]);
      if (!(pr.i[q] < pr.j[q] && pr.j[q] < n && sorted))
        refuse_malformed("lists pair " + std::to_string(q) + " as slots (" + std::to_string(pr.i[q]) + ", " +
                         std::to_string(pr.j[q]) + "), not an ordered pair of the sorted list below " +
                         std::to_string(n));
      if (pr.bonded[q] > (pr.law_bytes > 0 ? kHeld : kBonded) || pr.fresh[q] > 1)
        refuse_malformed("gives pair " + std::to_string(q) + " a flag out of range");
    }
    const auto& bp = s.boundary_pairs_;
    const std::size_t nb = s.boundaries_.size();
    for (std::size_t q = 0; q < bp.size(); ++q) {
      const bool sorted = q == 0 || bp.particle[q - 1] < bp.particle[q] ||
                          (bp.particle[q - 1] == bp.particle[q] && bp.boundary[q - 1] < bp.boundary[q]);
      if (!(bp.particle[q] < n && bp.boundary[q] < nb && sorted))
        refuse_malformed("lists boundary pair " + std::to_string(q) + " as slot " + std::to_string(bp.particle[q]) +
                         " and boundary " + std::to_string(bp.boundary[q]) + ", out of range or out of order");
    }
    for (std::size_t k = 0; k < s.broken_.size(); ++k) {
      const BrokenBond& b = s.broken_[k];
      if (b.sphere_a >= n || b.sphere_b >= n || (b.mode != BreakMode::Tension && b.mode != BreakMode::Shear))
        refuse_malformed("records broken bond " + std::to_string(k) + " with spheres or a mode out of range");
    }
  }

  /// The sleeping chunk flags are indexed by sphere and pair: they must have the
  /// lengths update_sleep gives them (it recomputes them here; the stored values are
  /// then put back).
  static void check_sleep_chunks(Simulation& s) {
    std::vector<std::uint8_t> pairs = s.dormant_pair_chunk_, particles = s.dormant_particle_chunk_;
    s.update_sleep(false);
    if (s.dormant_pair_chunk_.size() != pairs.size() || s.dormant_particle_chunk_.size() != particles.size())
      refuse_malformed("holds sleeping flags for " + std::to_string(particles.size()) + " sphere and " +
                       std::to_string(pairs.size()) + " pair chunks where the engine has " +
                       std::to_string(s.dormant_particle_chunk_.size()) + " and " +
                       std::to_string(s.dormant_pair_chunk_.size()));
    s.dormant_pair_chunk_.swap(pairs);
    s.dormant_particle_chunk_.swap(particles);
    s.list_sleep_chunks();
  }

  /// Radius and mass by the user's sphere index: what makes two scenes of the same
  /// count different scenes.
  struct Identity {
    std::vector<double> radius, mass, inv_mass, inv_inertia;
  };
  static Identity identity(const Simulation& s) {
    const auto& p = s.particles_;
    Identity id;
    for (auto* v : {&id.radius, &id.mass, &id.inv_mass, &id.inv_inertia}) v->resize(p.size());
    for (std::size_t k = 0; k < p.size(); ++k) {
      const std::uint32_t u = p.id[k];
      id.radius[u] = p.radius[k];
      id.mass[u] = p.mass[k];
      id.inv_mass[u] = p.inv_mass[k];
      id.inv_inertia[u] = p.inv_inertia[k];
    }
    return id;
  }
  static void check_identity(const Simulation& s, const Identity& before) {
    const auto& p = s.particles_;
    for (std::size_t k = 0; k < p.size(); ++k) {
      const std::uint32_t u = p.id[k];
      const auto differs = [&](const char* what, double saved, double own, const char* unit) {
        throw InputError("the checkpoint's sphere " + std::to_string(u) + " has " + what + " " + format_number(saved) +
                         " " + unit + " but the simulation's has " + format_number(own) + " " + unit +
                         ": the checkpoint belongs to another scene.");
      };
      if (!(p.radius[k] == before.radius[u])) differs("radius", p.radius[k], before.radius[u], "m");
      if (!(p.mass[k] == before.mass[u])) differs("mass", p.mass[k], before.mass[u], "kg");
      if (!(p.inv_mass[k] == before.inv_mass[u] && p.inv_inertia[k] == before.inv_inertia[u]))
        differs("mass", p.mass[k], before.mass[u], "kg");
    }
  }

  static std::string restore(Simulation& s, std::istream& in, std::string_view tag) {
    // 1. The header and the checksum, before anything of `s` changes.
    std::string bytes;
    if (!fill(in, bytes, sizeof kMagic) || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
      if (!bytes.empty() && std::memcmp(bytes.data(), kMagic, bytes.size()) == 0)
        throw InputError("the checkpoint is truncated: it ends inside its header.");
      throw InputError("the data is not a tbmdem checkpoint: it does not begin with TBMDEMCK.");
    }
    if (!fill(in, bytes, kByteOrderAt)) throw InputError("the checkpoint is truncated: it ends inside its header.");
    const auto version = get<std::uint32_t>(bytes, kVersionAt);
    if (version != kCheckpointFormatVersion)
      throw InputError("the checkpoint has format version " + std::to_string(version) +
                       " but this build reads version " + std::to_string(kCheckpointFormatVersion) +
                       ": it must be written again by this build.");
    if (!fill(in, bytes, kTagAt)) throw InputError("the checkpoint is truncated: it ends inside its header.");
    if (get<std::uint32_t>(bytes, kByteOrderAt) != kByteOrderMark)
      throw InputError("the checkpoint was written with another byte order or is damaged: it cannot be read here.");
    const auto tag_bytes = get<std::uint32_t>(bytes, kTagLengthAt);
    if (tag_bytes > kMaxTagBytes)
      throw InputError("the checkpoint's scene tag is " + std::to_string(tag_bytes) +
                       " bytes long, above the limit of " + std::to_string(kMaxTagBytes) + ": the file is damaged.");
    const std::size_t counts_at = kTagAt + tag_bytes, payload_at = counts_at + 3 * 8;
    if (!fill(in, bytes, payload_at)) throw InputError("the checkpoint is truncated: it ends inside its header.");
    const auto payload_bytes = get<std::uint64_t>(bytes, kPayloadBytesAt);
    if (payload_bytes > std::numeric_limits<std::size_t>::max() / 2)
      throw InputError("the checkpoint announces a payload of " + std::to_string(payload_bytes) +
                       " bytes: the file is damaged.");
    const std::size_t scene_at = payload_at + std::size_t(payload_bytes) + 8;
    if (!fill(in, bytes, scene_at))
      throw InputError("the checkpoint is truncated: it holds " + std::to_string(bytes.size()) + " of the " +
                       std::to_string(scene_at) + " bytes its header announces.");
    const auto scene_bytes = get<std::uint64_t>(bytes, scene_at - 8);
    if (scene_bytes > std::numeric_limits<std::size_t>::max() / 4)
      throw InputError("the checkpoint announces a scene state of " + std::to_string(scene_bytes) +
                       " bytes: the file is damaged.");
    const std::size_t total = scene_at + std::size_t(scene_bytes) + 8;
    if (!fill(in, bytes, total))
      throw InputError("the checkpoint is truncated: it holds " + std::to_string(bytes.size()) + " of the " +
                       std::to_string(total) + " bytes its header announces.");
    if (get<std::uint64_t>(bytes, total - 8) != fnv1a(bytes.data(), total - 8))
      throw InputError("the checkpoint's checksum does not match its contents: the file is damaged.");
    if (in.peek() != std::char_traits<char>::eof())
      throw InputError("the checkpoint goes on beyond the " + std::to_string(total) +
                       " bytes its header announces and its checksum covers: the file is damaged.");

    // 2. Is it this scene's? Its inputs first (the most telling refusal), then its counts.
    const std::string_view saved_tag(bytes.data() + kTagAt, tag_bytes);
    if (saved_tag != tag) refuse_other_tag(saved_tag, tag);
    const auto spheres = get<std::uint64_t>(bytes, counts_at);
    const auto pairs = get<std::uint64_t>(bytes, counts_at + 8);
    const auto boundaries = get<std::uint64_t>(bytes, counts_at + 16);
    if (spheres != s.size())
      throw InputError("the checkpoint holds " + plural(spheres, "sphere", "spheres") + " but the simulation has " +
                       std::to_string(s.size()) + ": it belongs to another scene.");
    if (boundaries != s.boundaries_.size())
      throw InputError("the checkpoint holds " + plural(boundaries, "boundary", "boundaries") +
                       " but the simulation has " + std::to_string(s.boundaries_.size()) +
                       ": it belongs to another scene.");

    // 3. The payload, straight into `s`; any refusal puts `s` back as it was.
    const Identity before = identity(s);
    std::string backup;
    CheckpointWriter w(backup);
    visit_state(w, std::as_const(s));
    try {
      CheckpointReader r(bytes.data() + payload_at, std::size_t(payload_bytes));
      visit_state(r, s);
      r.finish();
      check_structure(s, pairs);
      check_sleep_chunks(s);
      check_identity(s, before);
      derive(s);
    } catch (...) {
      CheckpointReader r(backup.data(), backup.size());
      visit_state(r, s);
      derive(s);
      throw;
    }
    return bytes.substr(scene_at, std::size_t(scene_bytes));
  }
};

void Simulation::save_state(std::ostream& out, std::string_view scene_tag, std::string_view scene_state) const {
  const std::string bytes = SimulationCheckpoint::serialize(*this, scene_tag, scene_state);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  if (!out) throw InputError("the checkpoint could not be written completely to its stream (disk full?).");
}

std::string Simulation::restore_state(std::istream& in, std::string_view scene_tag) {
  return SimulationCheckpoint::restore(*this, in, scene_tag);
}

void write_checkpoint(const Simulation& simulation, const std::filesystem::path& path, std::string_view scene_tag,
                      std::string_view scene_state) {
  write_file_atomically(path, SimulationCheckpoint::serialize(simulation, scene_tag, scene_state));
}

std::string read_checkpoint(Simulation& simulation, const std::filesystem::path& path, std::string_view scene_tag) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("the checkpoint " + path.string() + " cannot be opened: it must exist and be readable.");
  try {
    return simulation.restore_state(in, scene_tag);
  } catch (const InputError& e) {
    throw InputError(path.string() + ": " + e.what());
  }
}

}  // namespace tbmdem::dem
