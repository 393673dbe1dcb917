#include "tbmdem/engine/simulation.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>

#include "critical_time_step.hpp"
#include "tbmdem/engine/pair_geometry.hpp"
#include "tbmdem/models/fnv1a.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

namespace {

constexpr std::size_t kParticleBlock = 1024;
constexpr std::size_t kSleepChunk = 128;  // spheres or pairs skipped together when all are at rest
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point& t) {
  const auto now = Clock::now();
  const double s = std::chrono::duration<double>(now - t).count();
  t = now;
  return s;
}

/// body(block, begin, end) over fixed blocks of [0, n), one block per task, taken by
/// whichever thread is free. The blocks' bounds never depend on the threads, and every
/// body writes only its own block's elements and sums (added up in block order
/// afterwards), so which thread ran a block changes no bit. Dynamic, not a static split
/// of the index range: with sleeping, the awake spheres and their pairs sit together
/// near the cutter, and a static split handed them all to one thread.
template <class Body>
void for_blocks(std::size_t n, std::size_t block, Body&& body) {
  const std::size_t blocks = (n + block - 1) / block;
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, blocks, 1),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t b = r.begin(); b < r.end(); ++b) body(b, b * block, std::min(n, (b + 1) * block));
      },
      tbb::simple_partitioner());
}

/// body(chunk) for every chunk index in `chunks`, `grain` of them per task at the least.
/// With sleeping the passes list only the chunks that have a moving sphere, so the
/// threads share the work there is (for_blocks' fixed blocks hold the awake part of a
/// cut in one or two of them) and resting chunks cost nothing. TBB's auto partitioner
/// first gives each thread a contiguous part of the list (the same spheres from step to
/// step) and splits further only when a thread runs dry (it steals; a static split
/// instead waited for a thread the host had paused). Every body writes only its own
/// chunk's elements and sums, summed in chunk order afterwards, so which thread ran a
/// chunk changes no bit.
template <class Body>
void for_chunks(const std::vector<std::uint32_t>& chunks, std::size_t grain, Body&& body) {
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, chunks.size(), grain),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t k = r.begin(); k < r.end(); ++k) body(std::size_t(chunks[k]));
      },
      tbb::auto_partitioner());
}

// Chunks per task at the least: about 5 µs of work (a pair chunk ~3 µs, a sphere
// chunk's gather or integration ~1–2 µs on one core), well above TBB's cost per task.
constexpr std::size_t kPairChunksPerTask = 2;
constexpr std::size_t kParticleChunksPerTask = 4;
static_assert(kPairBlock % kSleepChunk == 0 && kParticleBlock % kSleepChunk == 0, "a sleep chunk lies in one block");

}  // namespace

void SleepOptions::validate() const {
  if (!enabled) return;
  require_in_range("sleep check every (steps)", double(check_every), 1.0, 1e6);
  require_in_range("sleep calm checks", double(calm_checks), 1.0, 60000.0);
  require_positive("sleep speed (m/s)", sleep_speed);
  require_non_negative("wake speed (m/s)", wake_speed);
  require_non_negative("wake distance (m)", wake_distance);
}

void SimulationOptions::validate() const {
  sleep.validate();
  require_non_negative("time_step (s)", time_step);
  if (!allow_unstable_time_step && std::isfinite(safety_factor) && safety_factor > 1.0)
    throw InputError("safety_factor = " + format_number(safety_factor) +
                     " is not allowed: it must be in (0, 1], since a time step above the critical step diverges "
                     "(allow_unstable_time_step forces it, for stability tests).");
  require_in_range("safety_factor", safety_factor, 0.0, allow_unstable_time_step ? kMaxForcedSafetyFactor : 1.0, false,
                   true);
  for (int k = 0; k < 3; ++k) require_finite("gravity[" + std::to_string(k) + "] (m/s2)", gravity[k]);
  require_in_range("local_damping", local_damping, 0.0, 1.0, true, false);
  require_non_negative("skin (m)", skin);
}

Simulation::Simulation(const std::vector<SphereSpec>& spheres, ContactLawPtr law, const SimulationOptions& options)
    : law_(std::move(law)), options_(options) {
  options_.validate();
  if (!law_) throw InputError("the particle contact law is missing: a Simulation needs one.");
  law_->validate(law_->name() + ".");
  pairs_.rotational = law_->carries_moments();
  pairs_.law_doubles = law_->pair_state_layout().doubles;
  pairs_.law_bytes = law_->pair_state_layout().bytes;
  if (spheres.empty()) throw InputError("the sphere list is empty: a Simulation needs at least one sphere.");
  if (spheres.size() >= (std::size_t(1) << 31))
    throw InputError("the sphere count " + std::to_string(spheres.size()) + " is above the engine's limit of 2^31.");
  const std::size_t n = spheres.size();
  particles_.resize(n);
  double radius_sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const SphereSpec& s = spheres[k];
    validate_sphere(s, k);
    auto& p = particles_;
    p.x[k] = s.position.x();
    p.y[k] = s.position.y();
    p.z[k] = s.position.z();
    p.vx[k] = s.velocity.x();
    p.vy[k] = s.velocity.y();
    p.vz[k] = s.velocity.z();
    p.wx[k] = s.spin.x();
    p.wy[k] = s.spin.y();
    p.wz[k] = s.spin.z();
    p.radius[k] = s.radius;
    const double m = s.density * 4.0 / 3.0 * kPi * s.radius * s.radius * s.radius;
    p.mass[k] = m;
    p.inv_mass[k] = 1.0 / m;
    p.inv_inertia[k] = 1.0 / (0.4 * m * s.radius * s.radius);
    p.x_ref[k] = p.x[k];
    p.y_ref[k] = p.y[k];
    p.z_ref[k] = p.z[k];
    p.id[k] = std::uint32_t(k);
    p.motion[k] = std::uint8_t(s.motion);
    free_spheres_ += s.motion == Motion::Free ? 1 : 0;
    radius_sum += s.radius;
  }
  skin_ = options_.skin > 0.0 ? options_.skin : 0.1 * radius_sum / double(n);
  min_radius_ = *std::min_element(particles_.radius.begin(), particles_.radius.end());
  if (options_.has_domain()) search_.limit_grid_to(options_.domain_lower, options_.domain_upper);
  slot_of_sphere_.resize(n);
  for (std::size_t k = 0; k < n; ++k) slot_of_sphere_[k] = std::uint32_t(k);
}

Simulation::~Simulation() = default;

Boundary& Simulation::add_boundary(std::unique_ptr<Boundary> boundary) {
  if (!boundary) throw InputError("add_boundary was given no boundary.");
  if (boundaries_.size() >= 65535) throw InputError("a Simulation holds at most 65535 boundaries.");
  boundary->law().validate(boundary->name() + ".");
  boundaries_.push_back(std::move(boundary));
  needs_rebuild_ = true;
  return *boundaries_.back();
}

std::size_t Simulation::bond_pairs_within(double range_factor) { return bond_pairs_filtered(range_factor, {}); }

std::size_t Simulation::bond_pairs_filtered(double range_factor,
                                            const std::function<bool(std::uint32_t, std::uint32_t)>& accept) {
  require_in_range("bond range factor", range_factor, 0.5, 2.0);
  if (!law_->can_bond())
    throw InputError("bond range factor = " + format_number(range_factor) + " was given, but the contact law " +
                     law_->name() + " cannot bond: use a bonded law such as elastic-brittle.");
  // A list wide enough to hold every pair within the range, then mark them.
  double r_max = 0.0;
  for (double r : particles_.radius) r_max = std::max(r_max, r);
  const double wide_skin = std::max(skin_, (range_factor - 1.0) * 2.0 * r_max + skin_);
  search_.rebuild_pairs(particles_, pairs_, wide_skin);
  update_pair_constants();
  std::size_t created = 0;
  for (std::size_t q = 0; q < pairs_.size(); ++q) {
    if (pairs_.bonded[q]) continue;
    const std::uint32_t i = pairs_.i[q], j = pairs_.j[q];
    const double dx = particles_.x[j] - particles_.x[i], dy = particles_.y[j] - particles_.y[i],
                 dz = particles_.z[j] - particles_.z[i];
    const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double reach = range_factor * (particles_.radius[i] + particles_.radius[j]);
    if (d < reach && (!accept || accept(particles_.id[i], particles_.id[j]))) {
      pairs_.bonded[q] = 1;
      pairs_.fresh[q] = 1;
      pairs_.rest_length[q] = d;
      pairs_.utx[q] = pairs_.uty[q] = pairs_.utz[q] = 0.0;
      if (pairs_.rotational) pairs_.twist[q] = pairs_.bendx[q] = pairs_.bendy[q] = pairs_.bendz[q] = 0.0;
      if (law_->install_bond(particles_, pairs_, q))
        ++created;
      else
        pairs_.bonded[q] = pairs_.law_bytes > 0 ? kHeld : kUnbonded;  // a joint without a bond
    }
  }
  bonds_.intact += created;
  update_pair_constants();
  needs_rebuild_ = true;  // back to the normal skin at the next step
  return created;
}

void Simulation::update_pair_constants() {
  for_blocks(pairs_.size(), kPairBlock, [&](std::size_t, std::size_t begin, std::size_t end) {
    law_->update_constants(particles_, pairs_, begin, end);
  });
}

void Simulation::rebuild_lists(bool allow_resort) {
  const bool resort = allow_resort && (stats_.rebuilds == 0 ||
                                       (options_.resort_every > 0 && rebuilds_since_resort_ >= options_.resort_every));
  if (resort) {
    search_.resort(particles_, pairs_, boundary_pairs_, skin_, *law_);
    for (std::size_t k = 0; k < particles_.size(); ++k) slot_of_sphere_[particles_.id[k]] = std::uint32_t(k);
    rebuilds_since_resort_ = 0;
    ++stats_.resorts;
  }
  const std::size_t dropped = search_.rebuild_pairs(particles_, pairs_, skin_);
  bonds_.intact -= dropped;
  bonds_.removed_with_spheres += dropped;
  update_pair_constants();
  update_sleep(false);  // the pair chunks changed
  search_.rebuild_boundary_pairs(particles_, boundaries_, boundary_pairs_, skin_);
  auto& p = particles_;
  std::copy(p.x.begin(), p.x.end(), p.x_ref.begin());
  std::copy(p.y.begin(), p.y.end(), p.y_ref.begin());
  std::copy(p.z.begin(), p.z.end(), p.z_ref.begin());
  ++stats_.rebuilds;
  ++rebuilds_since_resort_;
  needs_rebuild_ = false;
  dt_critical_ = estimate_critical_time_step(particles_, pairs_, *law_, boundary_pairs_, boundaries_);
  stats_.min_critical_time_step =
      stats_.rebuilds == 1 ? dt_critical_ : std::min(stats_.min_critical_time_step, dt_critical_);
}

void Simulation::initialize() {
  rebuild_lists(true);
  if (options_.time_step > 0.0) {
    if (options_.time_step > dt_critical_ && !options_.allow_unstable_time_step)
      throw InputError("time_step = " + format_number(options_.time_step) + " s is above the critical time step " +
                       format_number(dt_critical_) + " s estimated from the stiffest sphere: it must be at most " +
                       format_number(dt_critical_) + " s.");
    dt_ = options_.time_step;
  } else {
    if (!std::isfinite(dt_critical_))
      throw InputError("time_step = 0 asks for an automatic step, but no stiffness bounds it: give time_step.");
    dt_ = options_.safety_factor * dt_critical_;
  }
  initialized_ = true;
}

double Simulation::time_step() const {
  if (!initialized_) const_cast<Simulation*>(this)->initialize();
  return dt_;
}

double Simulation::critical_time_step() const {
  if (!initialized_) const_cast<Simulation*>(this)->initialize();
  return dt_critical_;
}

void Simulation::run(std::size_t steps) {
  if (!initialized_) initialize();
  for (std::size_t s = 0; s < steps; ++s) step_once(s + 1 == steps);
}

void Simulation::run(std::size_t steps, tbb::task_arena& arena) {
  arena.execute([&] { run(steps); });
}

void Simulation::run(std::size_t steps, const std::function<void(const Simulation&)>& after_step) {
  if (!initialized_) initialize();
  for (std::size_t s = 0; s < steps; ++s) {
    step_once(s + 1 == steps);
    if (after_step) after_step(*this);
  }
}

void Simulation::step_once(bool measure_energy) {
  auto clock = Clock::now();
  auto& sec = stats_.seconds;
  // 1. neighbour update
  if (needs_rebuild_) {
    rebuild_lists(true);
  } else {
    bool moved = false;
    for (const auto& b : boundaries_) moved = moved || b->moved_since_build() > 0.5 * skin_;
    if (moved) {
      search_.rebuild_boundary_pairs(particles_, boundaries_, boundary_pairs_, skin_);
      ++stats_.boundary_rebuilds;
    }
  }
  sec.neighbour += seconds_since(clock);

  const StepContext context{dt_, measure_energy};
  // 2. pair forces
  const PassSums pair_sums = pair_forces(context);
  sec.pair_forces += seconds_since(clock);
  // 3. boundary forces
  double boundary_power = 0.0;
  const PassSums boundary_sums = boundary_forces(context, boundary_power);
  sec.boundary_forces += seconds_since(clock);
  // 4. gather
  gather();
  sec.gather += seconds_since(clock);
  // 5. deferred bond breakage
  if (pair_sums.breaks > 0) breakage(context);
  sec.breakage += seconds_since(clock);

  energy_.damping_dissipated += pair_sums.damping_energy + boundary_sums.damping_energy;
  energy_.friction_dissipated += pair_sums.slip_energy + boundary_sums.slip_energy;
  energy_.bond_breakage += pair_sums.breakage_energy;
  energy_.boundary_work += boundary_power * dt_;
  if (measure_energy) energy_.elastic = pair_sums.elastic_energy + boundary_sums.elastic_energy;
  stats_.interacting_pair_steps += pair_sums.interacting + boundary_sums.interacting;
  stats_.listed_pair_steps += double(pairs_.size() + boundary_pairs_.size());

  // 6. integrate
  integrate(measure_energy);
  for (auto& b : boundaries_) b->advance(dt_);
  ++step_;
  if (options_.sleep.enabled && step_ % options_.sleep.check_every == 0) update_sleep(true);
  ++stats_.steps;
  time_ += dt_;
  sec.integrate += seconds_since(clock);
}

PassSums Simulation::pair_forces(const StepContext& context) {
  const std::size_t np = pairs_.size();
  block_sums_.assign(pairs_.blocks(), PassSums{});
  const bool skip = options_.sleep.enabled && !dormant_pair_chunk_.empty();
  if (!skip) {
    for_blocks(np, kPairBlock, [&](std::size_t b, std::size_t begin, std::size_t end) {
      block_sums_[b] = law_->particle_pairs(particles_, pairs_, begin, end, context);
    });
  } else {
    // Pairs whose spheres are all at rest keep last step's forces: nothing moved.
    // When the energy is measured their stored energy counts too (read from their
    // state, not recomputed, so where run() calls end never changes a trajectory).
    chunk_sums_.resize(dormant_pair_chunk_.size());
    auto chunk_end = [np](std::size_t c) { return std::min(np, (c + 1) * kSleepChunk); };
    for_chunks(awake_pair_chunks_, kPairChunksPerTask, [&](std::size_t c) {
      chunk_sums_[c] = law_->particle_pairs(particles_, pairs_, c * kSleepChunk, chunk_end(c), context);
    });
    if (context.measure_energy)
      for_chunks(resting_pair_chunks_, kPairChunksPerTask, [&](std::size_t c) {
        chunk_sums_[c] = PassSums{};
        chunk_sums_[c].elastic_energy = law_->stored_energy(particles_, pairs_, c * kSleepChunk, chunk_end(c));
      });
    // Each block's sums over its chunks in chunk order: the same bits as one thread
    // walking the block.
    for (std::size_t c = 0; c < chunk_sums_.size(); ++c) {
      PassSums& sums = block_sums_[c * kSleepChunk / kPairBlock];
      if (!dormant_pair_chunk_[c])
        sums += chunk_sums_[c];
      else if (context.measure_energy)
        sums.elastic_energy += chunk_sums_[c].elastic_energy;
    }
  }
  PassSums total;
  for (const auto& s : block_sums_) total += s;  // fixed order
  return total;
}

PassSums Simulation::boundary_forces(const StepContext& context, double& boundary_power) {
  auto& bp = boundary_pairs_;
  const std::size_t nb = bp.size();
  const std::size_t blocks = (nb + kPairBlock - 1) / kPairBlock;
  std::vector<PassSums> sums(blocks);
  const ParticleArrays& p = particles_;
  for_blocks(nb, kPairBlock, [&](std::size_t blk, std::size_t begin, std::size_t end) {
    PassSums s;
    for (std::size_t q = begin; q < end; ++q) {
      const std::uint32_t i = bp.particle[q];
      const Boundary& boundary = *boundaries_[bp.boundary[q]];
      const Eigen::Vector3d c(p.x[i], p.y[i], p.z[i]);
      const SurfacePoint sp = boundary.closest_point(c);
      const Eigen::Vector3d n = sp.normal;
      const double d = sp.distance;
      const Eigen::Vector3d w(p.wx[i], p.wy[i], p.wz[i]);
      const Eigen::Vector3d v_sphere = Eigen::Vector3d(p.vx[i], p.vy[i], p.vz[i]) + w.cross(d * n);
      const Eigen::Vector3d v_wall = boundary.surface_velocity(sp.point);
      const Eigen::Vector3d rv = v_wall - v_sphere;
      PairInput in{n.x(), n.y(), n.z(), d, p.radius[i], p.radius[i], rv.x(), rv.y(), rv.z(), p.mass[i], 0.0, 0.0, 0.0};
      double ut[3] = {bp.utx[q], bp.uty[q], bp.utz[q]};
      double no_rotation[4] = {0.0, 0.0, 0.0, 0.0};  // boundary contacts never bond
      const PairResponse r = boundary.law().respond(in, false, 0.0, ut, no_rotation, context.dt);
      bp.utx[q] = ut[0];
      bp.uty[q] = ut[1];
      bp.utz[q] = ut[2];
      const Eigen::Vector3d f(r.fx, r.fy, r.fz), ft(r.ftx, r.fty, r.ftz);
      const Eigen::Vector3d t = (d * n).cross(ft);
      bp.fx[q] = f.x();
      bp.fy[q] = f.y();
      bp.fz[q] = f.z();
      bp.tx[q] = t.x();
      bp.ty[q] = t.y();
      bp.tz[q] = t.z();
      bp.cx[q] = sp.point.x();
      bp.cy[q] = sp.point.y();
      bp.cz[q] = sp.point.z();
      bp.power[q] = f.dot(v_wall);
      s.damping_energy += r.damping_power * context.dt;
      s.slip_energy += r.slip_energy;
      s.elastic_energy += r.elastic_energy;
      s.interacting += d < p.radius[i] ? 1u : 0u;
    }
    sums[blk] = s;
  });
  PassSums total;
  for (const auto& s : sums) total += s;
  // Boundary loads and power, summed in pair order.
  for (auto& b : boundaries_) {
    auto& loads = b->mutable_loads();
    loads.force.setZero();
    loads.torque.setZero();
    loads.contacts = 0;
  }
  boundary_power = 0.0;
  for (std::size_t q = 0; q < nb; ++q) {
    Boundary& b = *boundaries_[bp.boundary[q]];
    auto& loads = b.mutable_loads();
    const Eigen::Vector3d f(bp.fx[q], bp.fy[q], bp.fz[q]);
    loads.force -= f;
    loads.torque -= (Eigen::Vector3d(bp.cx[q], bp.cy[q], bp.cz[q]) - b.pivot()).cross(f);
    loads.contacts += f.squaredNorm() > 0.0 ? 1 : 0;
    loads.work += bp.power[q] * context.dt;
    boundary_power += bp.power[q];
  }
  return total;
}

namespace {

/// Bond moments of `count` spheres (from slot row `slot`, K slots a sphere, `used` of
/// them summed): +M on i, −M on j, in slot order, added to their torques.
[[gnu::always_inline]] inline void add_bond_moments(const std::uint32_t* __restrict slot, std::uint32_t K,
                                                    std::uint32_t used, const double* __restrict MX,
                                                    const double* __restrict MY, const double* __restrict MZ,
                                                    std::size_t count, double* __restrict ptx, double* __restrict pty,
                                                    double* __restrict ptz) {
#pragma omp simd
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t* s = slot + i * K;
    double mx = 0.0, my = 0.0, mz = 0.0;
    for (std::uint32_t k = 0; k < used; ++k) {
      const std::uint32_t e = s[k];
      const std::uint32_t q = e >> 1;
      const double sign = 1.0 - 2.0 * double(e & 1u);
      mx += sign * MX[q];
      my += sign * MY[q];
      mz += sign * MZ[q];
    }
    ptx[i] += mx;
    pty[i] += my;
    ptz[i] += mz;
  }
}

/// Boundary contributions, in pair order (few pairs; serial keeps the sum order fixed).
void add_boundary_loads(const BoundaryPairList& bp, ParticleArrays& p) {
  for (std::size_t q = 0; q < bp.size(); ++q) {
    const std::uint32_t i = bp.particle[q];
    p.fx[i] += bp.fx[q];
    p.fy[i] += bp.fy[q];
    p.fz[i] += bp.fz[q];
    p.tx[i] += bp.tx[q];
    p.ty[i] += bp.ty[q];
    p.tz[i] += bp.tz[q];
  }
}

}  // namespace

void Simulation::gather() {
  auto& p = particles_;
  const std::size_t n = p.size();
  const std::uint32_t K = pairs_.slots_per_particle;
  const std::uint32_t* __restrict slot = pairs_.slot.data();
  const std::uint32_t* __restrict group_slots = pairs_.group_slots.data();
  const double* __restrict FX = pairs_.fx.data();
  const double* __restrict FY = pairs_.fy.data();
  const double* __restrict FZ = pairs_.fz.data();
  const double* __restrict SX = pairs_.sx.data();
  const double* __restrict SY = pairs_.sy.data();
  const double* __restrict SZ = pairs_.sz.data();
  const double gx = options_.gravity.x(), gy = options_.gravity.y(), gz = options_.gravity.z();
  const std::uint8_t* __restrict motion = p.motion.data();
  const double* __restrict mass = p.mass.data();
  const double* __restrict radius = p.radius.data();
  double* __restrict pfx = p.fx.data();
  double* __restrict pfy = p.fy.data();
  double* __restrict pfz = p.fz.data();
  double* __restrict ptx = p.tx.data();
  double* __restrict pty = p.ty.data();
  double* __restrict ptz = p.tz.data();
  const bool moments = pairs_.rotational;
  const double* __restrict MX = pairs_.mx.data();
  const double* __restrict MY = pairs_.my.data();
  const double* __restrict MZ = pairs_.mz.data();
  const bool skip = options_.sleep.enabled && !dormant_particle_chunk_.empty();
  static_assert(kSleepChunk % kGatherGroup == 0, "a gather group lies in one sleep chunk");
  auto gather_range = [&](std::size_t range_begin, std::size_t range_end) {
    for (std::size_t g = range_begin; g < range_end; g += kGatherGroup) {
      const std::size_t g_end = std::min(range_end, g + kGatherGroup);
      // Vectorized across the spheres of a group: each lane sums its own slots in slot
      // order, up to the most any sphere of the group uses (the rest are padding).
      const std::uint32_t used = group_slots[g / kGatherGroup];
#pragma omp simd
      for (std::size_t i = g; i < g_end; ++i) {
        const std::uint32_t* s = slot + i * K;
        double fx = 0.0, fy = 0.0, fz = 0.0, sx = 0.0, sy = 0.0, sz = 0.0;
        for (std::uint32_t k = 0; k < used; ++k) {
          const std::uint32_t e = s[k];
          const std::uint32_t q = e >> 1;
          const double sign = 1.0 - 2.0 * double(e & 1u);  // j receives −F
          fx += sign * FX[q];
          fy += sign * FY[q];
          fz += sign * FZ[q];
          sx += SX[q];
          sy += SY[q];
          sz += SZ[q];
        }
        const bool free = motion[i] == std::uint8_t(Motion::Free);
        const double m = free ? mass[i] : 0.0;  // gravity acts on free spheres only
        pfx[i] = fx + m * gx;
        pfy[i] = fy + m * gy;
        pfz[i] = fz + m * gz;
        const double r = radius[i];
        ptx[i] = r * sx;
        pty[i] = r * sy;
        ptz[i] = r * sz;
      }
      if (moments) add_bond_moments(slot + g * K, K, used, MX, MY, MZ, g_end - g, ptx + g, pty + g, ptz + g);
    }
  };
  if (!skip) {
    for_blocks(n, kParticleBlock, [&](std::size_t, std::size_t b, std::size_t e) { gather_range(b, e); });
  } else {
    // Sleeping, fixed and removed spheres are not integrated: their sums can wait (a
    // fixed sphere's reported reaction is then that of its last awake step).
    for_chunks(awake_particle_chunks_, kParticleChunksPerTask,
               [&](std::size_t c) { gather_range(c * kSleepChunk, std::min(n, (c + 1) * kSleepChunk)); });
  }
  add_boundary_loads(boundary_pairs_, p);
}

void Simulation::breakage(const StepContext& context) {
  auto& pr = pairs_;
  const auto& p = particles_;
  const ParticleView view(p);
  for (std::size_t b = 0; b < block_sums_.size(); ++b) {
    if (block_sums_[b].breaks == 0) continue;
    const std::size_t end = std::min(pr.size(), (b + 1) * kPairBlock);
    for (std::size_t q = b * kPairBlock; q < end; ++q) {
      if (pr.broke[q] == 0) continue;
      const std::uint32_t i = pr.i[q], j = pr.j[q];
      energy_.bond_breakage += law_->release_bond(p, pr, q);
      const PairInput in = sphere_pair_input(view, i, j);
      const double ai = in.distance * p.radius[i] / in.radius_sum;
      const Eigen::Vector3d at(p.x[i] + ai * in.nx, p.y[i] + ai * in.ny, p.z[i] + ai * in.nz);
      const auto mode = BreakMode(pr.broke[q]);
      broken_.push_back({at, p.id[i], p.id[j], mode, step_, time_});
      --bonds_.intact;
      (mode == BreakMode::Tension ? bonds_.broken_tension : bonds_.broken_shear) += 1;
      pr.broke[q] = 0;
    }
  }
  (void)context;
}

namespace {

/// What one block of spheres adds up in a step (summed per block, then in block order).
struct IntegrationSums {
  double kinetic = 0, potential = 0, prescribed_power = 0, local_damping = 0, max_disp2 = 0;
  // Σ over free spheres of |v|²: above (r_min/Δt)² only if some sphere may have moved
  // more than its radius in the step; NaN or ∞ if a value was.
  double speed2 = 0;
  std::uint64_t ejected = 0, awake = 0;
  double ejected_kinetic = 0;

  IntegrationSums& operator+=(const IntegrationSums& s) {
    kinetic += s.kinetic;
    potential += s.potential;
    prescribed_power += s.prescribed_power;
    local_damping += s.local_damping;
    max_disp2 = std::max(max_disp2, s.max_disp2);
    ejected += s.ejected;
    ejected_kinetic += s.ejected_kinetic;
    awake += s.awake;
    speed2 += s.speed2;
    return *this;
  }
};

/// The step's constants of the integration.
struct IntegrationStep {
  double dt = 0.0;     ///< s
  double alpha = 0.0;  ///< Cundall local damping
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
  bool limited = false;  ///< spheres outside [lower, upper] are ejected
  Eigen::Vector3d lower = Eigen::Vector3d::Zero(), upper = Eigen::Vector3d::Zero();
  bool measure_energy = false;
};

/// A free sphere: local damping, the velocity and spin half steps (eqs. 9–10), the
/// position step, and ejection when it leaves the domain.
[[gnu::always_inline]] inline void integrate_free_sphere(ParticleArrays& p, std::size_t i, const IntegrationStep& st,
                                                         IntegrationSums& s) {
  const double dt = st.dt, alpha = st.alpha;
  ++s.awake;
  double f[3] = {p.fx[i], p.fy[i], p.fz[i]}, t[3] = {p.tx[i], p.ty[i], p.tz[i]};
  double* v[3] = {&p.vx[i], &p.vy[i], &p.vz[i]};
  double* w[3] = {&p.wx[i], &p.wy[i], &p.wz[i]};
  if (alpha > 0.0) {  // Cundall: oppose the motion with a fraction of the unbalanced force
    for (int k = 0; k < 3; ++k) {
      const double df = alpha * std::abs(f[k]) * (*v[k] > 0.0 ? 1.0 : (*v[k] < 0.0 ? -1.0 : 0.0));
      const double dm = alpha * std::abs(t[k]) * (*w[k] > 0.0 ? 1.0 : (*w[k] < 0.0 ? -1.0 : 0.0));
      f[k] -= df;
      t[k] -= dm;
      s.local_damping += (df * *v[k] + dm * *w[k]) * dt;
    }
  }
  const double m = p.mass[i], inv_m = p.inv_mass[i], inv_I = p.inv_inertia[i];
  double kin = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double v_new = *v[k] + dt * f[k] * inv_m;  // eq. 9's velocity half step
    const double w_new = *w[k] + dt * t[k] * inv_I;  // eq. 10
    kin += m * (*v[k]) * v_new + (*w[k]) * w_new / inv_I;
    *v[k] = v_new;
    *w[k] = w_new;
    s.speed2 += v_new * v_new;
  }
  if (st.measure_energy) {
    const Eigen::Vector3d& g = st.gravity;
    s.kinetic += 0.5 * kin;
    s.potential -= m * (g.x() * p.x[i] + g.y() * p.y[i] + g.z() * p.z[i]);
  }
  p.x[i] += dt * p.vx[i];  // eq. 9
  p.y[i] += dt * p.vy[i];
  p.z[i] += dt * p.vz[i];
  const Eigen::Vector3d &lo = st.lower, &hi = st.upper;
  if (st.limited && (p.x[i] < lo.x() || p.x[i] > hi.x() || p.y[i] < lo.y() || p.y[i] > hi.y() || p.z[i] < lo.z() ||
                     p.z[i] > hi.z())) {
    // Ejected: removed from the scene at the next list rebuild (now); its
    // kinetic energy is booked as gone.
    s.ejected_kinetic += 0.5 * m * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]) +
                         0.5 / inv_I * (p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i]);
    p.motion[i] = std::uint8_t(Motion::Removed);
    p.vx[i] = p.vy[i] = p.vz[i] = p.wx[i] = p.wy[i] = p.wz[i] = 0.0;
    ++s.ejected;
  }
}

/// A sphere at a prescribed velocity: the agent holding it does work −F·v on the rest
/// of the system; it moves on.
[[gnu::always_inline]] inline void move_prescribed_sphere(ParticleArrays& p, std::size_t i, const IntegrationStep& st,
                                                          IntegrationSums& s) {
  const double dt = st.dt;
  s.prescribed_power -= p.fx[i] * p.vx[i] + p.fy[i] * p.vy[i] + p.fz[i] * p.vz[i] + p.tx[i] * p.wx[i] +
                        p.ty[i] * p.wy[i] + p.tz[i] * p.wz[i];
  if (st.measure_energy) {
    const double m = p.mass[i];
    s.kinetic += 0.5 * m * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]) +
                 0.5 / p.inv_inertia[i] * (p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i]);
  }
  p.x[i] += dt * p.vx[i];
  p.y[i] += dt * p.vy[i];
  p.z[i] += dt * p.vz[i];
}

}  // namespace

void Simulation::integrate(bool measure_energy) {
  auto& p = particles_;
  const std::size_t n = p.size();
  const std::size_t blocks = (n + kParticleBlock - 1) / kParticleBlock;
  IntegrationStep st;
  st.dt = dt_;
  st.alpha = options_.local_damping;
  st.gravity = options_.gravity;
  st.limited = options_.has_domain();
  st.lower = options_.domain_lower;
  st.upper = options_.domain_upper;
  st.measure_energy = measure_energy;
  auto integrate_range = [&](std::size_t begin, std::size_t end) {
    IntegrationSums s;
    for (std::size_t i = begin; i < end; ++i) {
      const auto motion = Motion(p.motion[i]);
      if (motion == Motion::Free && p.asleep[i]) continue;  // at rest: not integrated
      if (motion == Motion::Free)
        integrate_free_sphere(p, i, st, s);
      else if (motion == Motion::Prescribed)
        move_prescribed_sphere(p, i, st, s);
      const double dx = p.x[i] - p.x_ref[i], dy = p.y[i] - p.y_ref[i], dz = p.z[i] - p.z_ref[i];
      s.max_disp2 = std::max(s.max_disp2, dx * dx + dy * dy + dz * dz);
    }
    return s;
  };
  // With sleeping only the chunks with a moving sphere: a resting chunk's spheres are
  // asleep (skipped below too), fixed or removed (they do not move, so their
  // displacement since the last rebuild stays what it was, below the rebuild
  // threshold). Its sums, summed per chunk, then in chunk order.
  const bool skip = options_.sleep.enabled && !dormant_particle_chunk_.empty();
  std::vector<IntegrationSums> sums(skip ? dormant_particle_chunk_.size() : blocks);
  if (!skip) {
    for_blocks(n, kParticleBlock,
               [&](std::size_t blk, std::size_t b, std::size_t e) { sums[blk] = integrate_range(b, e); });
  } else {
    for_chunks(awake_particle_chunks_, kParticleChunksPerTask,
               [&](std::size_t c) { sums[c] = integrate_range(c * kSleepChunk, std::min(n, (c + 1) * kSleepChunk)); });
  }
  IntegrationSums total;
  for (const auto& s : sums) total += s;
  const double dt = dt_;
  // Rare: the exact check, sphere by sphere (spins included).
  if (!(total.speed2 * dt_ * dt_ <= min_radius_ * min_radius_)) check_divergence();
  stats_.awake_sphere_steps += double(total.awake);
  stats_.free_sphere_steps += double(free_spheres_);
  energy_.ejected_kinetic += total.ejected_kinetic;
  stats_.ejected += total.ejected;
  energy_.prescribed_work += total.prescribed_power * dt;
  energy_.local_damping_dissipated += total.local_damping;
  if (measure_energy) {
    energy_.kinetic = total.kinetic;
    energy_.gravity_potential = total.potential;
  }
  if (!std::isfinite(total.max_disp2))
    throw SimulationError("a sphere position became non-finite at step " + std::to_string(step_) +
                          ": the time step is too large for the stiffness or a force diverged.");
  needs_rebuild_ = total.max_disp2 > 0.25 * skin_ * skin_ || total.ejected > 0;
}

void Simulation::check_divergence() const {
  // The first sphere (by the user's index) that diverged in this step, if any.
  const auto& p = particles_;
  std::ostringstream what;
  std::size_t sphere = p.size();
  for (std::size_t s = 0; s < p.size() && what.tellp() == 0; ++s) {
    const std::uint32_t i = slot_of_sphere_[s];
    if (p.motion[i] != std::uint8_t(Motion::Free) || p.asleep[i]) continue;
    const double v[6] = {p.vx[i], p.vy[i], p.vz[i], p.wx[i], p.wy[i], p.wz[i]};
    const double r = p.radius[i];
    const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const double turn = r * std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]);
    sphere = s;
    if (!std::isfinite(speed) || !std::isfinite(p.x[i] + p.y[i] + p.z[i]))
      what << "has a non-finite velocity or position";
    else if (!std::isfinite(turn))
      what << "has a non-finite spin";
    else if (dt_ * dt_ * (speed * speed + turn * turn) > r * r)
      what << "moved " << format_number(dt_ * speed) << " m and its surface turned " << format_number(dt_ * turn)
           << " m in one step, more than its radius " << format_number(r) << " m";
  }
  if (what.tellp() == 0) return;  // many spheres moved fast, none by its radius
  const double critical = stats_.min_critical_time_step > 0.0 ? stats_.min_critical_time_step : dt_critical_;
  std::ostringstream m;
  m << "the simulation diverged at step " << step_ + 1 << " (t = " << format_number(time_ + dt_) << " s): sphere "
    << sphere << ' ' << what.str();
  {  // where it is and what it touches, to find the cause
    const std::uint32_t i = slot_of_sphere_[sphere];
    m << " (at " << format_number(p.x[i]) << ", " << format_number(p.y[i]) << ", " << format_number(p.z[i])
      << " m, from " << format_number(p.x[i] - dt_ * p.vx[i]) << ", " << format_number(p.y[i] - dt_ * p.vy[i]) << ", "
      << format_number(p.z[i] - dt_ * p.vz[i]) << " m; force on it "
      << format_number(std::sqrt(p.fx[i] * p.fx[i] + p.fy[i] * p.fy[i] + p.fz[i] * p.fz[i])) << " N";
    for (std::size_t q = 0; q < boundary_pairs_.size(); ++q)
      if (boundary_pairs_.particle[q] == i)
        m << "; near boundary " << boundaries_[boundary_pairs_.boundary[q]]->name() << ", its force "
          << format_number(std::sqrt(boundary_pairs_.fx[q] * boundary_pairs_.fx[q] +
                                     boundary_pairs_.fy[q] * boundary_pairs_.fy[q] +
                                     boundary_pairs_.fz[q] * boundary_pairs_.fz[q]))
          << " N at " << format_number(boundary_pairs_.cx[q]) << ", " << format_number(boundary_pairs_.cy[q]) << ", "
          << format_number(boundary_pairs_.cz[q]) << " m";
    std::size_t touching = 0;
    for (std::size_t q = 0; q < pairs_.size(); ++q) touching += (pairs_.i[q] == i || pairs_.j[q] == i) ? 1 : 0;
    m << "; " << touching << " listed sphere pairs)";
  }
  m << ". Likely cause: ";
  if (dt_ > critical)
    m << "the time step " << format_number(dt_) << " s is above the critical step " << format_number(critical)
      << " s (safety factor " << format_number(dt_ / critical) << "): the safety factor must be at most 1.";
  else
    m << "a force diverged although the time step " << format_number(dt_) << " s is below the critical step "
      << format_number(critical)
      << " s: look for a stiffness far above the rest (a boundary or a contact law), large initial overlaps, "
         "or a boundary driven into the spheres.";
  throw SimulationError(m.str());
}

void Simulation::update_sleep(bool decide) {
  const SleepOptions& so = options_.sleep;
  if (!so.enabled) return;
  auto& p = particles_;
  const std::size_t n = p.size();
  const std::uint8_t free = std::uint8_t(Motion::Free);
  if (decide) {
    const double sleep2 = so.sleep_speed * so.sleep_speed;
    const double wake = so.wake_speed > 0.0 ? so.wake_speed : 10.0 * so.sleep_speed;
    const double wake2 = wake * wake;
    const std::uint32_t K = pairs_.slots_per_particle;
    const std::uint32_t pad = std::uint32_t(pairs_.size());
    auto speed2 = [&](std::size_t i) {
      const double r = p.radius[i];
      return p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i] +
             r * r * (p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i]);
    };
    // Decide from the current states into new ones (no order dependence), then apply.
    std::vector<std::uint8_t> next(n, 0);
    std::vector<double> stopped((n + kParticleBlock - 1) / kParticleBlock, 0.0);
    for_blocks(n, kParticleBlock, [&](std::size_t blk, std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        if (p.motion[i] != free) continue;
        const Eigen::Vector3d c(p.x[i], p.y[i], p.z[i]);
        bool near = false;
        for (const auto& b : boundaries_)
          near = near || (b->wakes_sleepers() && b->may_touch(c, p.radius[i], so.wake_distance));
        if (p.asleep[i]) {
          bool woken = near;
          for (std::uint32_t k = 0; k < K && !woken; ++k) {
            const std::uint32_t e = pairs_.slot[i * K + k], q = e >> 1;
            if (q == pad) continue;
            const std::uint32_t j = (e & 1u) ? pairs_.i[q] : pairs_.j[q];
            woken = p.motion[j] == free && !p.asleep[j] && speed2(j) > wake2;
          }
          next[i] = woken ? 0 : 1;
        } else {
          const bool still = !near && speed2(i) < sleep2;
          const std::uint16_t calm = still ? std::uint16_t(std::min<std::size_t>(p.calm[i] + 1u, 60000u)) : 0;
          next[i] = calm >= so.calm_checks ? 1 : 0;
          p.calm[i] = next[i] ? 0 : calm;
          if (next[i])
            stopped[blk] += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]) +
                            0.5 / p.inv_inertia[i] * (p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i]);
        }
      }
    });
    for (double e : stopped) energy_.sleeping_kinetic += e;
    for (std::size_t i = 0; i < n; ++i) {
      if (next[i] && !p.asleep[i]) p.vx[i] = p.vy[i] = p.vz[i] = p.wx[i] = p.wy[i] = p.wz[i] = 0.0;
      if (!next[i]) p.calm[i] = p.asleep[i] ? 0 : p.calm[i];
      p.asleep[i] = next[i];
    }
  }
  // Chunks at rest: every sphere asleep, fixed or removed (and for pairs, both spheres).
  auto at_rest = [&](std::uint32_t i) {
    return p.motion[i] == free ? p.asleep[i] != 0 : p.motion[i] != std::uint8_t(Motion::Prescribed);
  };
  dormant_particle_chunk_.assign((n + kSleepChunk - 1) / kSleepChunk, 1);
  for (std::size_t i = 0; i < n; ++i)
    if (!at_rest(std::uint32_t(i))) dormant_particle_chunk_[i / kSleepChunk] = 0;
  const std::size_t np = pairs_.size();
  dormant_pair_chunk_.assign((np + kSleepChunk - 1) / kSleepChunk, 1);
  for (std::size_t q = 0; q < np; ++q)
    if (!at_rest(pairs_.i[q]) || !at_rest(pairs_.j[q])) dormant_pair_chunk_[q / kSleepChunk] = 0;
  list_sleep_chunks();
}

void Simulation::list_sleep_chunks() {
  awake_particle_chunks_.clear();
  for (std::size_t c = 0; c < dormant_particle_chunk_.size(); ++c)
    if (!dormant_particle_chunk_[c]) awake_particle_chunks_.push_back(std::uint32_t(c));
  awake_pair_chunks_.clear();
  resting_pair_chunks_.clear();
  for (std::size_t c = 0; c < dormant_pair_chunk_.size(); ++c)
    (dormant_pair_chunk_[c] ? resting_pair_chunks_ : awake_pair_chunks_).push_back(std::uint32_t(c));
}

std::uint32_t Simulation::slot(std::size_t sphere) const {
  if (sphere >= slot_of_sphere_.size())
    throw InputError("sphere index " + std::to_string(sphere) + " is out of range: it must be below " +
                     std::to_string(slot_of_sphere_.size()) + ".");
  return slot_of_sphere_[sphere];
}

Eigen::Vector3d Simulation::position(std::size_t s) const {
  const auto k = slot(s);
  return {particles_.x[k], particles_.y[k], particles_.z[k]};
}
Eigen::Vector3d Simulation::velocity(std::size_t s) const {
  const auto k = slot(s);
  return {particles_.vx[k], particles_.vy[k], particles_.vz[k]};
}
Eigen::Vector3d Simulation::spin(std::size_t s) const {
  const auto k = slot(s);
  return {particles_.wx[k], particles_.wy[k], particles_.wz[k]};
}
Eigen::Vector3d Simulation::force(std::size_t s) const {
  const auto k = slot(s);
  return {particles_.fx[k], particles_.fy[k], particles_.fz[k]};
}
Eigen::Vector3d Simulation::torque(std::size_t s) const {
  const auto k = slot(s);
  return {particles_.tx[k], particles_.ty[k], particles_.tz[k]};
}
double Simulation::radius(std::size_t s) const { return particles_.radius[slot(s)]; }
double Simulation::mass(std::size_t s) const { return particles_.mass[slot(s)]; }
Motion Simulation::motion(std::size_t s) const { return Motion(particles_.motion[slot(s)]); }

void Simulation::set_velocity(std::size_t s, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k)
    require_finite("sphere " + std::to_string(s) + " velocity[" + std::to_string(k) + "] (m/s)", v[k]);
  const auto k = slot(s);
  particles_.vx[k] = v.x();
  particles_.vy[k] = v.y();
  particles_.vz[k] = v.z();
}
void Simulation::set_spin(std::size_t s, const Eigen::Vector3d& w) {
  for (int k = 0; k < 3; ++k)
    require_finite("sphere " + std::to_string(s) + " spin[" + std::to_string(k) + "] (rad/s)", w[k]);
  const auto k = slot(s);
  particles_.wx[k] = w.x();
  particles_.wy[k] = w.y();
  particles_.wz[k] = w.z();
}
void Simulation::set_motion(std::size_t s, Motion m) {
  particles_.motion[slot(s)] = std::uint8_t(m);
  // A sphere set moving must not sit in a resting chunk: the flags follow at once.
  if (!dormant_particle_chunk_.empty()) update_sleep(false);
}

std::size_t Simulation::remove_spheres(const std::vector<std::size_t>& spheres) {
  auto& p = particles_;
  std::size_t removed = 0;
  for (const std::size_t s : spheres) {
    const std::uint32_t i = slot(s);
    if (p.motion[i] != std::uint8_t(Motion::Free)) continue;
    energy_.ejected_kinetic += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]) +
                               0.5 / p.inv_inertia[i] * (p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i]);
    p.motion[i] = std::uint8_t(Motion::Removed);
    p.vx[i] = p.vy[i] = p.vz[i] = p.wx[i] = p.wy[i] = p.wz[i] = 0.0;
    ++removed;
  }
  if (removed > 0) {
    needs_rebuild_ = true;
    if (!dormant_particle_chunk_.empty()) update_sleep(false);
  }
  return removed;
}

BondCounts Simulation::bond_counts() const { return bonds_; }

std::vector<DamageCount> Simulation::law_damage_counts() const { return law_->damage_counts(pairs_); }

std::vector<double> Simulation::partial_damage_per_sphere() const {
  if (!law_->breaks_in_part()) return {};
  std::vector<double> sum(particles_.size(), 0.0), joints(particles_.size(), 0.0);
  const auto& id = particles_.id;
  for (std::size_t q = 0; q < pairs_.size(); ++q) {
    const double d = law_->pair_damage(pairs_, q);
    if (d < 0.0) continue;
    for (const std::uint32_t s : {id[pairs_.i[q]], id[pairs_.j[q]]}) sum[s] += d, joints[s] += 1.0;
  }
  for (std::size_t s = 0; s < sum.size(); ++s) sum[s] = joints[s] > 0.0 ? sum[s] / joints[s] : 0.0;
  return sum;
}

std::vector<std::uint32_t> Simulation::intact_bonds_per_sphere() const {
  std::vector<std::uint32_t> bonds(particles_.size(), 0);
  const auto& id = particles_.id;
  for (std::size_t q = 0; q < pairs_.size(); ++q)
    if (pairs_.bonded[q] == kBonded) ++bonds[id[pairs_.i[q]]], ++bonds[id[pairs_.j[q]]];
  return bonds;
}

std::uint64_t Simulation::state_hash() const {
  std::uint64_t h = kEngineHashBasis;
  auto mix = [&h](const void* data, std::size_t bytes) { h = models::fnv1a_64(data, bytes, h); };
  const auto& p = particles_;
  for (std::size_t s = 0; s < p.size(); ++s) {
    const auto k = slot_of_sphere_[s];
    const double v[9] = {p.x[k], p.y[k], p.z[k], p.vx[k], p.vy[k], p.vz[k], p.wx[k], p.wy[k], p.wz[k]};
    mix(v, sizeof v);
  }
  const std::uint64_t counts[4] = {bonds_.intact, bonds_.broken_tension, bonds_.broken_shear, step_};
  mix(counts, sizeof counts);
  return h;
}

std::size_t Simulation::memory_bytes() const {
  return particles_.bytes() + pairs_.bytes() + boundary_pairs_.bytes() +
         slot_of_sphere_.capacity() * sizeof(std::uint32_t) + broken_.capacity() * sizeof(BrokenBond);
}

}  // namespace tbmdem::dem
