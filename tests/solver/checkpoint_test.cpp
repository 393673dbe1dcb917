// Checkpoints ("--resume continues a killed run to bitwise the same
// result"): a Simulation saved at step n and restored into a freshly built,
// identical one continues to exactly the state of the uninterrupted run — every
// particle, pair and boundary array bit for bit, the same broken bonds, energy
// budget, bond counts and boundary loads — whatever the step it was saved at and
// the thread count it resumes on. And every file that is not such a checkpoint is
// refused with one sentence, leaving the Simulation as it was.
#include "tbmdem/engine/checkpoint.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "tbmdem/engine/boundary.hpp"
#include "tbmdem/scenes/benchmark_scene.hpp"
#include "tbmdem/tools/disc_cutter_tool.hpp"
#include "test_scenes.hpp"

namespace checkpoint_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;
using namespace tbmdem::dem::test;
using ::testing::HasSubstr;

namespace {

using SceneFactory = std::function<std::unique_ptr<Simulation>()>;
/// How a scene advances a Simulation by some steps (a scene may change boundaries
/// between run() calls). The default: one run() call.
using Driver = std::function<void(Simulation&, std::size_t)>;
void run_plain(Simulation& sim, std::size_t steps) { sim.run(steps); }

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) /
         ("tbmdem_checkpoint_" + std::to_string(::getpid()) + "_" + name + ".ckpt");
}

std::string bytes_of(const Simulation& sim, std::string_view tag = {}) {
  std::ostringstream out;
  sim.save_state(out, tag);
  return out.str();
}

void restore_from(Simulation& sim, const std::string& bytes, std::string_view tag = {}) {
  std::istringstream in(bytes);
  sim.restore_state(in, tag);
}

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}
bool same_bits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return std::memcmp(a.data(), b.data(), 24) == 0; }
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// Everything a Simulation shows, bit for bit, except the stage timings: every
/// particle, pair and boundary-pair array (slot order, so the re-sorts agree too),
/// the derived per-pair constants and gather slots, each boundary's motion and
/// loads, step, time, Δt, energy budget, bond counts, broken bonds, statistics.
void expect_identical(const Simulation& a, const Simulation& b, const std::string& label) {
  SCOPED_TRACE(label);
  EXPECT_EQ(a.state_hash(), b.state_hash());
  EXPECT_EQ(a.step(), b.step());
  EXPECT_TRUE(same_bits(a.time(), b.time()));
  EXPECT_TRUE(same_bits(a.time_step(), b.time_step()));
  EXPECT_TRUE(same_bits(a.critical_time_step(), b.critical_time_step()));
  EXPECT_TRUE(same_bits(a.skin(), b.skin()));
  const ParticleArrays &p = a.particles(), &q = b.particles();
#define TBMDEM_SAME(x, y, field) EXPECT_TRUE(same_bits(x.field, y.field)) << #field
  for (auto field :
       {&ParticleArrays::x,     &ParticleArrays::y,        &ParticleArrays::z,           &ParticleArrays::vx,
        &ParticleArrays::vy,    &ParticleArrays::vz,       &ParticleArrays::wx,          &ParticleArrays::wy,
        &ParticleArrays::wz,    &ParticleArrays::fx,       &ParticleArrays::fy,          &ParticleArrays::fz,
        &ParticleArrays::tx,    &ParticleArrays::ty,       &ParticleArrays::tz,          &ParticleArrays::radius,
        &ParticleArrays::mass,  &ParticleArrays::inv_mass, &ParticleArrays::inv_inertia, &ParticleArrays::x_ref,
        &ParticleArrays::y_ref, &ParticleArrays::z_ref})
    EXPECT_TRUE(same_bits(p.*field, q.*field)) << "a particle array";
  TBMDEM_SAME(p, q, id);
  TBMDEM_SAME(p, q, motion);
  TBMDEM_SAME(p, q, asleep);
  TBMDEM_SAME(p, q, calm);
  for (std::size_t s = 0; s < a.size(); ++s) {
    ASSERT_TRUE(same_bits(a.position(s), b.position(s))) << "sphere " << s;
    ASSERT_TRUE(same_bits(a.force(s), b.force(s))) << "sphere " << s;
    ASSERT_TRUE(same_bits(a.torque(s), b.torque(s))) << "sphere " << s;
  }
  const PairList &r = a.pairs(), &t = b.pairs();
  TBMDEM_SAME(r, t, i);
  TBMDEM_SAME(r, t, j);
  TBMDEM_SAME(r, t, bonded);
  TBMDEM_SAME(r, t, fresh);
  TBMDEM_SAME(r, t, broke);
  TBMDEM_SAME(r, t, rest_length);
  TBMDEM_SAME(r, t, utx);
  TBMDEM_SAME(r, t, uty);
  TBMDEM_SAME(r, t, utz);
  TBMDEM_SAME(r, t, stiffness);
  TBMDEM_SAME(r, t, damping);
  TBMDEM_SAME(r, t, fx);
  TBMDEM_SAME(r, t, fy);
  TBMDEM_SAME(r, t, fz);
  TBMDEM_SAME(r, t, sx);
  TBMDEM_SAME(r, t, sy);
  TBMDEM_SAME(r, t, sz);
  TBMDEM_SAME(r, t, slot);
  TBMDEM_SAME(r, t, group_slots);
  EXPECT_EQ(r.slots_per_particle, t.slots_per_particle);
  EXPECT_EQ(r.rotational, t.rotational);
  TBMDEM_SAME(r, t, twist);
  TBMDEM_SAME(r, t, bendx);
  TBMDEM_SAME(r, t, bendy);
  TBMDEM_SAME(r, t, bendz);
  EXPECT_EQ(r.law_doubles, t.law_doubles);
  EXPECT_EQ(r.law_bytes, t.law_bytes);
  TBMDEM_SAME(r, t, law_state);
  TBMDEM_SAME(r, t, law_flags);
  TBMDEM_SAME(r, t, mx);
  TBMDEM_SAME(r, t, my);
  TBMDEM_SAME(r, t, mz);
  const BoundaryPairList &u = a.boundary_pairs(), &v = b.boundary_pairs();
  TBMDEM_SAME(u, v, particle);
  TBMDEM_SAME(u, v, boundary);
  for (auto field : {&BoundaryPairList::utx, &BoundaryPairList::uty, &BoundaryPairList::utz, &BoundaryPairList::fx,
                     &BoundaryPairList::fy, &BoundaryPairList::fz, &BoundaryPairList::tx, &BoundaryPairList::ty,
                     &BoundaryPairList::tz, &BoundaryPairList::cx, &BoundaryPairList::cy, &BoundaryPairList::cz,
                     &BoundaryPairList::power})
    EXPECT_TRUE(same_bits(u.*field, v.*field)) << "a boundary-pair array";
#undef TBMDEM_SAME
  ASSERT_EQ(a.boundary_count(), b.boundary_count());
  for (std::size_t k = 0; k < a.boundary_count(); ++k) {
    const BoundaryState x = a.boundary(k).state(), y = b.boundary(k).state();
    EXPECT_TRUE(same_bits(x.pivot, y.pivot)) << "boundary " << k;
    EXPECT_TRUE(same_bits(x.pivot_at_build, y.pivot_at_build)) << "boundary " << k;
    EXPECT_TRUE(same_bits(x.velocity, y.velocity)) << "boundary " << k;
    EXPECT_TRUE(same_bits(x.angular_velocity, y.angular_velocity)) << "boundary " << k;
    EXPECT_TRUE(same_bits(x.loads.force, y.loads.force)) << "boundary " << k;
    EXPECT_TRUE(same_bits(x.loads.torque, y.loads.torque)) << "boundary " << k;
    EXPECT_EQ(x.loads.contacts, y.loads.contacts) << "boundary " << k;
    EXPECT_TRUE(same_bits(x.loads.work, y.loads.work)) << "boundary " << k;
    EXPECT_EQ(x.wakes_sleepers, y.wakes_sleepers) << "boundary " << k;
  }
  const EnergyBudget &e = a.energy(), &f = b.energy();
  for (auto field :
       {&EnergyBudget::kinetic, &EnergyBudget::elastic, &EnergyBudget::gravity_potential,
        &EnergyBudget::damping_dissipated, &EnergyBudget::friction_dissipated, &EnergyBudget::local_damping_dissipated,
        &EnergyBudget::bond_breakage, &EnergyBudget::ejected_kinetic, &EnergyBudget::sleeping_kinetic,
        &EnergyBudget::boundary_work, &EnergyBudget::prescribed_work})
    EXPECT_TRUE(same_bits(e.*field, f.*field)) << "an energy term";
  EXPECT_EQ(a.bond_counts().intact, b.bond_counts().intact);
  EXPECT_EQ(a.bond_counts().broken_tension, b.bond_counts().broken_tension);
  EXPECT_EQ(a.bond_counts().broken_shear, b.bond_counts().broken_shear);
  EXPECT_EQ(a.bond_counts().removed_with_spheres, b.bond_counts().removed_with_spheres);
  const auto &g = a.broken_bonds(), &h = b.broken_bonds();
  ASSERT_EQ(g.size(), h.size());
  for (std::size_t k = 0; k < g.size(); ++k) {
    EXPECT_TRUE(same_bits(g[k].position, h[k].position)) << "broken bond " << k;
    EXPECT_EQ(g[k].sphere_a, h[k].sphere_a) << "broken bond " << k;
    EXPECT_EQ(g[k].sphere_b, h[k].sphere_b) << "broken bond " << k;
    EXPECT_EQ(g[k].mode, h[k].mode) << "broken bond " << k;
    EXPECT_EQ(g[k].step, h[k].step) << "broken bond " << k;
    EXPECT_TRUE(same_bits(g[k].time, h[k].time)) << "broken bond " << k;
  }
  const RunStatistics &m = a.statistics(), &n = b.statistics();
  EXPECT_EQ(m.steps, n.steps);
  EXPECT_EQ(m.rebuilds, n.rebuilds);
  EXPECT_EQ(m.boundary_rebuilds, n.boundary_rebuilds);
  EXPECT_EQ(m.resorts, n.resorts);
  EXPECT_EQ(m.ejected, n.ejected);
  EXPECT_TRUE(same_bits(m.interacting_pair_steps, n.interacting_pair_steps));
  EXPECT_TRUE(same_bits(m.listed_pair_steps, n.listed_pair_steps));
  EXPECT_TRUE(same_bits(m.min_critical_time_step, n.min_critical_time_step));
  EXPECT_TRUE(same_bits(m.awake_sphere_steps, n.awake_sphere_steps));
  EXPECT_TRUE(same_bits(m.free_sphere_steps, n.free_sphere_steps));
}

// ---- scenes --------------------------------------------------------------

/// The breaking benchmark scene of determinism_test.cpp (~1,500 bonded granite
/// spheres, fixed base, top layer pressed down at 1 m/s), its packing generated once
/// per process and read back from a file (the same packing for every build). Re-sorts
/// every 3 rebuilds, so checkpoints also fall just before and after re-sorts.
const std::string& benchmark_packing_file() {
  struct File {  // removed when the test program ends
    std::string path;
    ~File() {
      std::error_code ec;
      std::filesystem::remove(path, ec);
    }
  };
  static const File file{temp_file("benchmark_packing").string() + ".txt"};
  static const bool written = [] {
    BenchmarkSceneOptions o;
    o.particles = 1500;
    write_packing(build_benchmark_scene(o).packing, file.path);
    return true;
  }();
  (void)written;
  return file.path;
}

std::unique_ptr<Simulation> breaking_scene() {
  BenchmarkSceneOptions o;
  o.packing_file = benchmark_packing_file();
  o.platen_speed = 1.0;
  o.simulation.resort_every = 3;
  return std::move(build_benchmark_scene(o).simulation);
}

constexpr char kBreakingTag[] = "benchmark 1500 spheres, platen 1 m/s";

std::unique_ptr<Simulation> parallel_bond_breaking_scene() {
  BenchmarkSceneOptions o;
  o.packing_file = benchmark_packing_file();
  o.platen_speed = 1.0;
  o.simulation.resort_every = 3;
  o.law = benchmark_parallel_bond_law();
  return std::move(build_benchmark_scene(o).simulation);
}

/// A bonded granite cube (~700 spheres of 0.5 mm) on a fixed floor, under gravity
/// and local damping, pressed from the side by a moving wall while a small disc
/// cutter rolls over its top and sinks in: three boundaries, two of them moving,
/// so boundary-only list rebuilds, wall friction and cutter loads all carry across
/// a checkpoint; and a domain that ends 0.02 mm above the highest centre, so spheres
/// the cutter throws up are removed from the scene.
/// `cutter_gap`: the cutter's lowest point above the cube's top face (side) if > 0,
/// else at the highest sphere's centre plus the mean radius.
std::unique_ptr<Simulation> boundary_scene_with(const SleepOptions& sleep, double press_speed,
                                                const Eigen::Vector3d& cutter_velocity, double cutter_gap) {
  static const Packing packing = cube_packing(700, 0.5e-3, 5);
  double side = 0.0, top = 0.0;  // the cube's edge; the highest centre
  for (std::size_t k = 0; k < packing.size(); ++k) {
    side = std::max(side, packing.centres[k].x() + packing.radii[k]);
    top = std::max(top, packing.centres[k].z());
  }
  SimulationOptions o;
  o.gravity = Eigen::Vector3d(0, 0, -9.81);
  o.local_damping = 0.05;
  o.resort_every = 3;
  o.domain_lower = Eigen::Vector3d::Constant(-1e-3);
  o.domain_upper = Eigen::Vector3d(side + 1e-3, side + 1e-3, top + 0.02e-3);
  o.sleep = sleep;
  auto sim = std::make_unique<Simulation>(make_spheres(packing, kRockDensity), benchmark_granite_law(), o);
  EXPECT_GT(sim->bond_pairs_within(kDefaultBondRange), packing.size());
  const auto wall_law = make_frictional_contact_law({60e9, 0.3, 0.5}, {0.05});
  sim->add_boundary(std::make_unique<PlanarWall>("floor", wall_law, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()))
      .set_wakes_sleepers(!sleep.enabled);
  Boundary& press = sim->add_boundary(std::make_unique<PlanarWall>(
      "press", wall_law, Eigen::Vector3d(side + 0.02e-3, 0, 0), -Eigen::Vector3d::UnitX()));
  press.set_velocity(Eigen::Vector3d(-press_speed, 0, 0));
  const DiscCutterProfile profile(0.02, 0.003, 0.0008, 0.2, 0.008);
  auto cutter = std::make_unique<DiscCutterTool>(
      "cutter", wall_law,
      Eigen::Vector3d(0.25 * side, 0.5 * side, 0.02 + (cutter_gap > 0.0 ? side + cutter_gap : top + 0.5e-3)), profile);
  cutter->set_rolling(cutter_velocity);
  sim->add_boundary(std::move(cutter));
  return sim;
}

std::unique_ptr<Simulation> boundary_scene() {
  return boundary_scene_with(SleepOptions{}, 5.0, Eigen::Vector3d(10.0, 0, -10.0), 0.02e-3);
}

constexpr char kBoundaryTag[] = "cube 700 spheres, floor, press, cutter";

/// The same, gentler (the press still, the cutter slower), with sleeping: decisions
/// every 20 steps, asleep after 3 calm checks, so most of the cube sleeps at once and
/// the cutter's waves wake part of it. The floor does not wake sleepers; the press
/// does until drive_sleeping switches that off.
SleepOptions scene_sleep_options() {
  SleepOptions sleep;
  sleep.enabled = true;
  sleep.check_every = 20;
  sleep.calm_checks = 3;
  sleep.sleep_speed = 0.2;
  sleep.wake_speed = 3.0;
  sleep.wake_distance = 0.5e-3;
  return sleep;
}

std::unique_ptr<Simulation> sleeping_scene() {
  return boundary_scene_with(scene_sleep_options(), 0.0, Eigen::Vector3d(3.0, 0, -3.0), 0.02e-3);
}

constexpr char kSleepingTag[] = "cube 700 spheres, floor, press, cutter, sleeping";

/// The sleeping scene's driver: at step 680 the press stops waking sleepers (a boundary
/// setting changed mid-run, which a checkpoint must carry), so the resting spheres
/// beside it start counting calm checks at the decision of step 700.
void drive_sleeping(Simulation& sim, std::size_t steps) {
  constexpr std::uint64_t kToggle = 680;
  const std::uint64_t from = sim.step();
  if (from < kToggle && from + steps >= kToggle) {
    sim.run(kToggle - from);
    sim.boundary(1).set_wakes_sleepers(false);
    if (from + steps > kToggle) sim.run(from + steps - kToggle);
  } else {
    sim.run(steps);
  }
}

struct ResumeResult {
  std::unique_ptr<Simulation> straight, resumed;
  BondCounts bonds_at_checkpoint;
  RunStatistics statistics_at_checkpoint;
  std::size_t asleep_at_checkpoint = 0, calming_at_checkpoint = 0;  // awake, calm counter > 0
};

struct ResumeOptions {
  bool run_straight = true;     ///< also run the straight reference
  bool split_straight = false;  ///< ... as two drives, to `at` and on (see the sleeping test)
  tbb::task_arena* save_arena = nullptr;
  tbb::task_arena* resume_arena = nullptr;
  Driver drive = run_plain;
};

/// Runs `total` steps straight (one drive), and the same scene to `at`, checkpointed
/// to a file, restored into a fresh build and run to `total`; checks on the way that
/// the restored Simulation holds exactly the checkpointed state.
ResumeResult straight_and_resumed(const SceneFactory& make, const char* tag, std::size_t at, std::size_t total,
                                  const ResumeOptions& o = {}) {
  ResumeResult r;
  if (o.run_straight) {
    r.straight = make();
    if (o.split_straight) {
      o.drive(*r.straight, at);
      o.drive(*r.straight, total - at);
    } else {
      o.drive(*r.straight, total);
    }
  }
  const auto path = temp_file("resume_" + std::to_string(at));
  std::unique_ptr<Simulation> first;
  auto build_and_run = [&] {
    first = make();
    o.drive(*first, at);
    write_checkpoint(*first, path, tag);
    r.bonds_at_checkpoint = first->bond_counts();
    r.statistics_at_checkpoint = first->statistics();
    const ParticleArrays& p = first->particles();
    for (std::size_t k = 0; k < p.size(); ++k) {
      r.asleep_at_checkpoint += p.asleep[k];
      r.calming_at_checkpoint += !p.asleep[k] && p.calm[k] > 0;
    }
  };
  o.save_arena ? o.save_arena->execute(build_and_run) : build_and_run();
  auto resume = [&] {
    r.resumed = make();
    read_checkpoint(*r.resumed, path, tag);
    // Restored = checkpointed: every serialized byte (the file holds the same tag),
    // and what is derived or only shown — the last step's forces, Δt_crit, pair
    // constants, gather slots — equals the saving Simulation's too.
    EXPECT_EQ(bytes_of(*r.resumed, tag), read_bytes(path));
    expect_identical(*first, *r.resumed, "restored at step " + std::to_string(at));
    first.reset();  // nothing of the run that saved is used from here on
    o.drive(*r.resumed, total - at);
  };
  o.resume_arena ? o.resume_arena->execute(resume) : resume();
  std::filesystem::remove(path);
  return r;
}

}  // namespace

// (1) The breaking scene checkpointed at step 1,000 of 2,000 and resumed in a fresh
// build: the resumed run ends bitwise where the straight one ends — hash, every
// array, the broken-bond list (positions, modes, steps), energy budget and bond
// counts. Bonds must break after the checkpoint and the lists must be rebuilt, or
// the resume would prove little.
TEST(Checkpoint, BreakingSceneResumedAtStep1000EqualsTheStraightRun) {
  ResumeResult r = straight_and_resumed(breaking_scene, kBreakingTag, 1000, 2000);
  const BondCounts& half = r.bonds_at_checkpoint;
  ASSERT_GT(half.broken(), 0u);
  EXPECT_GT(r.straight->bond_counts().broken(), half.broken()) << "bonds break after the checkpoint";
  EXPECT_GT(r.straight->bond_counts().broken_tension, half.broken_tension);
  EXPECT_GT(r.straight->bond_counts().broken_shear, half.broken_shear);
  EXPECT_GT(r.straight->statistics().rebuilds, r.statistics_at_checkpoint.rebuilds + 2);
  EXPECT_GT(r.straight->statistics().resorts, r.statistics_at_checkpoint.resorts);
  expect_identical(*r.straight, *r.resumed, "resumed at 1000");
  EXPECT_EQ(r.straight->broken_bonds().size(), r.resumed->broken_bonds().size());
  std::printf("breaking scene: %zu bonds broken (%zu after the checkpoint), %llu rebuilds, hash %016llx\n",
              r.straight->bond_counts().broken(), r.straight->bond_counts().broken() - half.broken(),
              static_cast<unsigned long long>(r.straight->statistics().rebuilds),
              static_cast<unsigned long long>(r.straight->state_hash()));
}

namespace {
void expect_refused(Simulation& target, const std::string& bytes, std::string_view tag, const std::string& expected);
}  // namespace

// (1b) The same with moment-carrying bonds: their rotation state (twist, bending)
// and last moments survive the checkpoint, the rebuilds and the re-sorts, and the
// resumed run ends bitwise where the straight one does. The bonds must carry
// moments and break after the checkpoint. A checkpoint of it is refused by the
// same scene built with the paper's law (its pairs have no rotation state).
TEST(Checkpoint, ParallelBondSceneResumedAtStep1000EqualsTheStraightRun) {
  ResumeResult r = straight_and_resumed(parallel_bond_breaking_scene, kBreakingTag, 1000, 2000);
  const BondCounts& half = r.bonds_at_checkpoint;
  ASSERT_GT(half.broken(), 0u);
  EXPECT_GT(r.straight->bond_counts().broken(), half.broken()) << "bonds break after the checkpoint";
  EXPECT_GT(r.straight->statistics().resorts, r.statistics_at_checkpoint.resorts);
  const PairList& pairs = r.straight->pairs();
  ASSERT_TRUE(pairs.rotational);
  double bending = 0.0;
  for (std::size_t q = 0; q < pairs.size(); ++q)
    bending = std::max(bending, std::hypot(pairs.mx[q], pairs.my[q], pairs.mz[q]));
  EXPECT_GT(bending, 0.0);
  expect_identical(*r.straight, *r.resumed, "resumed at 1000");

  auto paper = breaking_scene();
  expect_refused(*paper, bytes_of(*r.straight, kBreakingTag), kBreakingTag,
                 "the checkpoint's pairs carry bond moments but the simulation's law elastic-brittle has none");
}

// Flat joints: the elements' state (bonded, broken, slipping, their shears and the
// interface frame) is in the checkpoint; the run resumed at step 1000 equals the
// straight one, with joints breaking element by element after the checkpoint.
TEST(Checkpoint, FlatJointSceneResumedAtStep1000EqualsTheStraightRun) {
  auto scene = [] {
    BenchmarkSceneOptions o;
    o.packing_file = benchmark_packing_file();
    o.platen_speed = 1.0;
    o.simulation.resort_every = 3;
    o.law = benchmark_flat_joint_law(0.8);
    return std::move(build_benchmark_scene(o).simulation);
  };
  ResumeResult r = straight_and_resumed(scene, kBreakingTag, 1000, 2000);
  auto broken_elements = [](const Simulation& sim) {
    std::uint64_t n = 0;
    for (const DamageCount& c : sim.law_damage_counts())
      if (c.name.find("broken") != std::string::npos) n += c.count;
    return n;
  };
  const std::uint64_t after = broken_elements(*r.straight);
  EXPECT_GT(after, 0u);
  EXPECT_GT(r.straight->statistics().resorts, r.statistics_at_checkpoint.resorts);
  expect_identical(*r.straight, *r.resumed, "resumed at 1000");
  EXPECT_EQ(broken_elements(*r.resumed), after);

  auto pb = parallel_bond_breaking_scene();
  expect_refused(*pb, bytes_of(*r.straight, kBreakingTag), kBreakingTag,
                 "the checkpoint's pairs keep 20 numbers and 8 flags of law state each, but the simulation's law "
                 "parallel-bond keeps 0 and 0");
}

// (2) Moving boundaries: the floor–press–cutter scene resumed at step 700 of 1,400
// ends with the same boundary loads (force, torque, contacts, work), pivots and
// sphere–boundary springs as the straight run. The press and the cutter must touch
// spheres and the boundary lists must be rebuilt after the checkpoint.
TEST(Checkpoint, MovingBoundarySceneResumedEqualsTheStraightRunWithTheSameLoads) {
  ResumeResult r = straight_and_resumed(boundary_scene, kBoundaryTag, 700, 1400);
  const RunStatistics& half = r.statistics_at_checkpoint;
  const Simulation& s = *r.straight;
  EXPECT_GT(s.boundary(1).loads().contacts, 0u) << "the press touches the block";
  EXPECT_GT(s.boundary(2).loads().contacts, 0u) << "the cutter touches the block";
  EXPECT_GT(s.boundary(2).loads().force.z(), 0.0);
  EXPECT_GT(s.boundary(2).loads().work, 0.0);
  EXPECT_GT(s.statistics().boundary_rebuilds + s.statistics().rebuilds, half.boundary_rebuilds + half.rebuilds + 2);
  EXPECT_GT(s.bond_counts().broken(), r.bonds_at_checkpoint.broken()) << "bonds break after the checkpoint";
  EXPECT_GT(s.statistics().ejected, half.ejected) << "spheres leave the domain after the checkpoint";
  expect_identical(s, *r.resumed, "resumed at 700");
  for (std::size_t k = 0; k < s.boundary_count(); ++k) {
    EXPECT_TRUE(same_bits(s.boundary(k).loads().force, r.resumed->boundary(k).loads().force)) << k;
    EXPECT_TRUE(same_bits(s.boundary(k).pivot(), r.resumed->boundary(k).pivot())) << k;
  }
  const Eigen::Vector3d f = s.boundary(2).loads().force;
  std::printf(
      "boundary scene: cutter F = (%.3g, %.3g, %.3g) N on %zu spheres, press %zu, %zu bonds broken, "
      "%llu spheres ejected (%llu after the checkpoint), %llu + %llu boundary-only rebuilds\n",
      f.x(), f.y(), f.z(), s.boundary(2).loads().contacts, s.boundary(1).loads().contacts, s.bond_counts().broken(),
      static_cast<unsigned long long>(s.statistics().ejected),
      static_cast<unsigned long long>(s.statistics().ejected - half.ejected),
      static_cast<unsigned long long>(s.statistics().rebuilds),
      static_cast<unsigned long long>(s.statistics().boundary_rebuilds));
}

namespace {
/// A run of `steps`, one step at a time, and its rebuild counters after each step.
struct Timeline {
  std::vector<std::uint64_t> rebuilds, resorts, boundary_rebuilds;  // [s]: after s steps
  std::unique_ptr<Simulation> end;                                  // the Simulation after `steps`
};
Timeline timeline(const SceneFactory& make, std::size_t steps) {
  Timeline t;
  t.end = make();
  for (std::size_t s = 0; s <= steps; ++s) {
    if (s > 0) t.end->run(1);
    t.rebuilds.push_back(t.end->statistics().rebuilds);
    t.resorts.push_back(t.end->statistics().resorts);
    t.boundary_rebuilds.push_back(t.end->statistics().boundary_rebuilds);
  }
  return t;
}
/// First step s >= from such that the counter grows during step s + 1.
std::size_t first_before(const std::vector<std::uint64_t>& counter, std::size_t from) {
  for (std::size_t s = from; s + 1 < counter.size(); ++s)
    if (counter[s + 1] > counter[s]) return s;
  ADD_FAILURE() << "no such step after " << from;
  return from;
}

/// A chain of runs of `every` steps, each in a new Simulation restored from the
/// previous one's checkpoint (in memory), alternating between two objects so that
/// restores go into fresh and into already-run Simulations alike.
std::unique_ptr<Simulation> chained(const SceneFactory& make, const char* tag, std::size_t every, std::size_t total,
                                    const Driver& drive = run_plain) {
  std::unique_ptr<Simulation> sims[2] = {make(), make()};
  std::size_t done = 0, k = 0;
  while (done < total) {
    const std::size_t steps = std::min(every, total - done);
    drive(*sims[k], steps);
    done += steps;
    if (done == total) break;
    const std::string bytes = bytes_of(*sims[k], tag);
    k ^= 1;
    restore_from(*sims[k], bytes, tag);
  }
  return std::move(sims[k]);
}
}  // namespace

// (3) Checkpoints at every kind of step: a chain of 137-step runs, each restored
// from the previous one's checkpoint, equals the straight run of 1,644 steps (in one
// run() call); and single checkpoints taken right before a full rebuild is due
// (needs_rebuild set), right after one, right before a re-sort and, in the boundary
// scene, right before a boundary-only rebuild, each resumed to step 700, equal a run
// of 700 single steps (which, by the chain's result, is the straight run too).
TEST(Checkpoint, CheckpointsEvery137StepsAndAroundRebuildsEqualTheStraightRun) {
  constexpr std::size_t kTotal = 12 * 137, kProbe = 700;
  auto straight = breaking_scene();
  straight->run(kTotal);
  expect_identical(*straight, *chained(breaking_scene, kBreakingTag, 137, kTotal), "chain of 137-step runs");

  const Timeline t = timeline(breaking_scene, kProbe);
  const std::size_t before_rebuild = first_before(t.rebuilds, 400);
  const std::size_t before_resort = first_before(t.resorts, before_rebuild + 2);
  ASSERT_GT(t.rebuilds[before_rebuild + 1], t.rebuilds[before_rebuild]);
  ASSERT_GT(t.resorts[before_resort + 1], t.resorts[before_resort]);
  for (const auto& [at, label] :
       {std::pair{before_rebuild, "right before a rebuild"}, std::pair{before_rebuild + 1, "right after a rebuild"},
        std::pair{before_resort, "right before a re-sort"}}) {
    const ResumeResult r = straight_and_resumed(breaking_scene, kBreakingTag, at, kProbe, {.run_straight = false});
    expect_identical(*t.end, *r.resumed, std::string(label) + " (step " + std::to_string(at) + ")");
  }

  const Timeline b = timeline(boundary_scene, kProbe);
  // (boundary_rebuilds counts the boundary-only rebuilds: steps without a full one)
  const std::size_t before_boundary = first_before(b.boundary_rebuilds, 1);
  ASSERT_EQ(b.rebuilds[before_boundary + 1], b.rebuilds[before_boundary]);
  const ResumeResult r =
      straight_and_resumed(boundary_scene, kBoundaryTag, before_boundary, kProbe, {.run_straight = false});
  expect_identical(*b.end, *r.resumed,
                   "right before a boundary-only rebuild (step " + std::to_string(before_boundary) + ")");
  expect_identical(*b.end, *chained(boundary_scene, kBoundaryTag, 137, kProbe), "boundary scene, 137-step chain");
  std::printf(
      "checkpoints at steps %zu (before a rebuild), %zu (after), %zu (before a re-sort), %zu (before a "
      "boundary-only rebuild) and every 137 steps resume exactly\n",
      before_rebuild, before_rebuild + 1, before_resort, before_boundary);
}

// (3b) Sleeping: the boundary scene with sleeping on, checkpointed between two sleep
// decisions (step 710; decisions every 20 steps) and every 137 steps, resumes to the
// uninterrupted run's bits — asleep flags, calm counters, the chunks skipped at rest
// and the forces their pairs keep, and a boundary's wakes_sleepers set mid-run (the
// fresh build has the old setting). Spheres must be asleep and others counting calm
// checks at the checkpoint, and spheres must wake and sleep after it.
// With sleeping on, the step that ends a run() call (it measures the energy) also
// computes the pairs at rest, so the pair statistics (interacting pair-steps) depend
// on where run() calls end: the uninterrupted runs here end their run() calls at the
// same steps as the checkpointed ones (as a scene that checkpoints between its
// sampling runs does).
TEST(Checkpoint, SleepingSceneResumedBetweenDecisionsEqualsTheStraightRun) {
  ResumeResult r =
      straight_and_resumed(sleeping_scene, kSleepingTag, 710, 1400, {.split_straight = true, .drive = drive_sleeping});
  const RunStatistics& half = r.statistics_at_checkpoint;
  const RunStatistics& end = r.straight->statistics();
  ASSERT_LT(half.awake_sphere_steps, 0.9 * half.free_sphere_steps) << "spheres sleep before the checkpoint";
  EXPECT_GT(r.asleep_at_checkpoint, 0u);
  EXPECT_GT(r.calming_at_checkpoint, 0u) << "awake spheres count calm checks across the checkpoint";
  const double awake_after = end.awake_sphere_steps - half.awake_sphere_steps;
  const double free_after = end.free_sphere_steps - half.free_sphere_steps;
  EXPECT_LT(awake_after, free_after) << "spheres sleep after the checkpoint";
  EXPECT_GT(awake_after, 0.0) << "spheres are awake after the checkpoint";
  std::size_t asleep = 0;
  for (auto a : r.straight->particles().asleep) asleep += a;
  EXPECT_GT(asleep, 0u);
  EXPECT_FALSE(r.resumed->boundary(1).wakes_sleepers()) << "the press's mid-run setting came with the checkpoint";
  expect_identical(*r.straight, *r.resumed, "sleeping, resumed at 710");

  auto split = sleeping_scene();
  for (std::size_t done = 0; done < 1400; done += 137) drive_sleeping(*split, std::min<std::size_t>(137, 1400 - done));
  expect_identical(*split, *chained(sleeping_scene, kSleepingTag, 137, 1400, drive_sleeping),
                   "sleeping, 137-step chain");
  std::printf(
      "sleeping scene: %.0f %% of free sphere-steps integrated before the checkpoint, %.0f %% after; "
      "%zu spheres asleep and %zu counting calm checks at the checkpoint, %zu asleep at the end; the "
      "137-step split %s the trajectory\n",
      100.0 * half.awake_sphere_steps / half.free_sphere_steps, 100.0 * awake_after / free_after,
      r.asleep_at_checkpoint, r.calming_at_checkpoint, asleep,
      split->state_hash() == r.straight->state_hash() ? "does not change" : "changes");
}

// (3c) Sleeping shares only the chunks with moving spheres among the threads (the
// rest are skipped): the sleeping scene on 1, 2 and 4 threads gives the same bits,
// energies included (each chunk's sums are added in chunk order).
TEST(Checkpoint, SleepingSceneGivesTheSameBitsOnOneTwoAndFourThreads) {
  std::unique_ptr<Simulation> runs[3];
  const int threads[3] = {1, 2, 4};
  for (int k = 0; k < 3; ++k) {
    tbb::task_arena arena(threads[k]);
    arena.execute([&] {
      runs[k] = sleeping_scene();
      for (std::size_t done = 0; done < 1400; done += 100) drive_sleeping(*runs[k], 100);
    });
  }
  std::size_t asleep = 0;
  for (auto a : runs[0]->particles().asleep) asleep += a;
  ASSERT_GT(asleep, 0u) << "spheres must sleep for the test to mean anything";
  ASSERT_LT(asleep, runs[0]->size()) << "and others must move";
  for (int k = 1; k < 3; ++k) {
    expect_identical(*runs[0], *runs[k], std::to_string(threads[k]) + " threads against 1");
    const EnergyBudget &a = runs[0]->energy(), &b = runs[k]->energy();
    for (auto field :
         {&EnergyBudget::kinetic, &EnergyBudget::elastic, &EnergyBudget::damping_dissipated,
          &EnergyBudget::local_damping_dissipated, &EnergyBudget::friction_dissipated, &EnergyBudget::boundary_work})
      EXPECT_TRUE(same_bits(a.*field, b.*field)) << threads[k] << " threads: an energy differs";
  }
}

// (3d) A sphere set moving (Prescribed) in a chunk whose spheres all sleep moves at
// the next step: set_motion updates the resting chunks at once, so the skipped
// chunks never hold a moving sphere.
TEST(Checkpoint, SphereSetMovingInARestingChunkMovesAtTheNextStep) {
  // The sleeping scene with the cutter and the press still: the cube settles and sleeps.
  auto sim = boundary_scene_with(scene_sleep_options(), 0.0, Eigen::Vector3d::Zero(), 0.02e-3);
  sim->boundary(1).set_wakes_sleepers(false);
  const ParticleArrays& p = sim->particles();
  constexpr std::size_t kChunk = 128;  // the engine's sleep chunk
  // The first free sphere of a chunk whose spheres all rest, p.size() if none.
  auto resting_chunk_sphere = [&] {
    for (std::size_t c = 0; c * kChunk < p.size(); ++c) {
      const std::size_t end = std::min(p.size(), (c + 1) * kChunk);
      bool resting = true;
      for (std::size_t i = c * kChunk; i < end; ++i)
        resting =
            resting && (p.motion[i] == std::uint8_t(Motion::Free) ? p.asleep[i] != 0
                                                                  : p.motion[i] != std::uint8_t(Motion::Prescribed));
      if (resting)
        for (std::size_t i = c * kChunk; i < end; ++i)
          if (p.motion[i] == std::uint8_t(Motion::Free)) return i;
    }
    return p.size();
  };
  std::size_t chosen = p.size();
  for (std::size_t done = 0; done < 4000 && chosen == p.size(); done += 20) {
    sim->run(20);
    chosen = resting_chunk_sphere();
  }
  ASSERT_LT(chosen, p.size()) << "the scene must come to have a chunk of sleeping spheres";
  std::printf("a chunk rests at step %llu\n", static_cast<unsigned long long>(sim->step()));
  const std::uint32_t user = p.id[chosen];
  const Eigen::Vector3d before = sim->position(user);
  const Eigen::Vector3d v(0.0, 0.0, 0.5);  // m/s
  sim->set_motion(user, Motion::Prescribed);
  sim->set_velocity(user, v);
  sim->run(1);
  EXPECT_DOUBLE_EQ(sim->position(user).z(), before.z() + sim->time_step() * v.z());
  EXPECT_DOUBLE_EQ(sim->position(user).x(), before.x());
}

// (4) Saved on one thread, resumed on two (and the other way round): the same bits
// as the straight run on one thread.
TEST(Checkpoint, ResumeOnAnotherThreadCountGivesTheSameBits) {
  tbb::task_arena one(1), two(2);
  std::unique_ptr<Simulation> straight;
  one.execute([&] {
    straight = breaking_scene();
    straight->run(1200);
  });
  const ResumeResult a = straight_and_resumed(breaking_scene, kBreakingTag, 600, 1200,
                                              {.run_straight = false, .save_arena = &one, .resume_arena = &two});
  expect_identical(*straight, *a.resumed, "saved on 1 thread, resumed on 2");
  const ResumeResult b = straight_and_resumed(breaking_scene, kBreakingTag, 600, 1200,
                                              {.run_straight = false, .save_arena = &two, .resume_arena = &one});
  expect_identical(*straight, *b.resumed, "saved on 2 threads, resumed on 1");
}

namespace {
/// A small bonded cube, quick to build: the target of the refusal tests.
std::unique_ptr<Simulation> small_scene(std::size_t drop_spheres = 0, bool extra_wall = false,
                                        double scale_first_radius = 1.0) {
  static const Packing packing = cube_packing(150, 0.5e-3, 9);
  std::vector<SphereSpec> spheres = make_spheres(packing, kRockDensity);
  spheres.resize(spheres.size() - drop_spheres);
  spheres[0].radius *= scale_first_radius;
  auto sim = std::make_unique<Simulation>(spheres, benchmark_granite_law());
  sim->bond_pairs_within(kDefaultBondRange);
  const auto wall_law = make_frictional_contact_law({60e9, 0.3, 0.5}, {0.05});
  sim->add_boundary(std::make_unique<PlanarWall>("floor", wall_law, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()));
  if (extra_wall)
    sim->add_boundary(
        std::make_unique<PlanarWall>("roof", wall_law, Eigen::Vector3d(0, 0, 0.1), -Eigen::Vector3d::UnitZ()));
  return sim;
}

/// Restoring `bytes` into `target` is refused with a message containing `expected`,
/// and leaves `target` exactly as it was (its own checkpoint bytes do not change).
void expect_refused(Simulation& target, const std::string& bytes, std::string_view tag, const std::string& expected) {
  const std::string before = bytes_of(target);
  try {
    restore_from(target, bytes, tag);
    ADD_FAILURE() << "accepted; expected a refusal containing: " << expected;
  } catch (const tbmdem::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(expected));
  }
  EXPECT_EQ(bytes_of(target), before) << "a refused restore changed the simulation";
}

void set_u32(std::string& bytes, std::size_t at, std::uint32_t v) { std::memcpy(bytes.data() + at, &v, 4); }
/// Rewrites the trailing FNV-1a checksum to match the (edited) rest.
void reseal(std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t k = 0; k + 8 < bytes.size(); ++k) {
    h ^= static_cast<unsigned char>(bytes[k]);
    h *= 1099511628211ull;
  }
  std::memcpy(bytes.data() + bytes.size() - 8, &h, 8);
}
}  // namespace

// (5) Every refusal: another sphere count, another boundary count, other spheres of
// the same count (a radius), another tag, a truncated file (at every kind of place),
// a flipped byte (the checksum; and a flipped byte anywhere is refused), another
// format version, a file that is not a checkpoint or does not exist, and a payload
// crafted with a valid checksum but an out-of-range pair index. Each is one
// InputError sentence and leaves the target as it was — it then runs exactly as an
// untouched twin does.
TEST(Checkpoint, RefusesCheckpointsOfOtherScenesAndDamagedFiles) {
  auto source = small_scene();
  source->run(300);
  const std::string tag = "scene-a";
  const std::string good = bytes_of(*source, tag);

  {
    auto fewer = small_scene(1);
    expect_refused(*fewer, good, tag,
                   "the checkpoint holds " + std::to_string(source->size()) + " spheres but the simulation has " +
                       std::to_string(fewer->size()) + ": it belongs to another scene.");
    auto more_walls = small_scene(0, true);
    expect_refused(*more_walls, good, tag,
                   "the checkpoint holds 1 boundary but the simulation has 2: it belongs to another scene.");
  }
  auto target = small_scene();
  expect_refused(*target, good, "scene-b", "the checkpoint's scene tag is \"scene-a\" but this scene's is \"scene-b\"");
  expect_refused(*target, good, {}, "this scene's is \"\"");
  {
    auto other = small_scene(0, false, 1.01);
    expect_refused(*other, good, tag, "has radius");
    expect_refused(*other, good, tag, "belongs to another scene.");
  }
  // Truncated: inside the magic, inside the header, inside the payload, the checksum.
  for (std::size_t length : {std::size_t(5), std::size_t(20), std::size_t(40), good.size() / 2, good.size() - 1})
    expect_refused(*target, good.substr(0, length), tag, "the checkpoint is truncated");
  expect_refused(*target, "", tag, "not a tbmdem checkpoint");
  // A flipped byte in the payload.
  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x10;
  expect_refused(*target, flipped, tag, "the checkpoint's checksum does not match its contents: the file is damaged.");
  // Any flipped bit anywhere (header, tag, payload, checksum) is refused, never accepted or a crash.
  const std::size_t stride = std::max<std::size_t>(1, good.size() / 1000);
  std::size_t tried = 0;
  for (std::size_t at = 0; at < good.size(); at += at < 128 ? 1 : stride, ++tried) {
    std::string damaged = good;
    damaged[at] ^= char(1u << (at % 8));
    std::istringstream in(damaged);
    EXPECT_THROW(target->restore_state(in, tag), tbmdem::InputError) << "byte " << at;
  }
  EXPECT_GT(tried, 800u);
  // Another format version (the header is checked before the checksum).
  std::string version = good;
  set_u32(version, 8, kCheckpointFormatVersion + 1);
  expect_refused(*target, version, tag,
                 "format version " + std::to_string(kCheckpointFormatVersion + 1) + " but this build reads version " +
                     std::to_string(kCheckpointFormatVersion) + ": it must be written again by this build.");
  // Crafted, checksum rewritten to match: another pair count in the header; pair 0's
  // first sphere out of range. Both are refused after the payload was read into the
  // target, which is then put back.
  const std::size_t payload_at = 28 + tag.size() + 24;
  std::string crafted = good;
  set_u32(crafted, payload_at - 16, std::uint32_t(source->pairs().size() + 1));
  reseal(crafted);
  expect_refused(*target, crafted, tag, "pairs but its header says");
  // The payload's layout up to the pairs: 5 eight-byte scalars, 2 flags, a u32, then per
  // sphere 22 doubles, id (u32), motion, asleep (u8), calm (u16); the pair count. Update
  // kSphereBytes when ParticleArrays gains a stored array.
  constexpr std::size_t kSphereBytes = 22 * 8 + 4 + 1 + 1 + 2;
  const std::size_t count_at = payload_at + 5 * 8 + 2 + 4 + source->size() * kSphereBytes;
  std::uint64_t listed = 0;
  std::memcpy(&listed, good.data() + count_at, 8);
  ASSERT_EQ(listed, source->pairs().size()) << "the payload layout changed: update kSphereBytes in this test";
  crafted = good;
  set_u32(crafted, count_at + 8, 0xffffffffu);
  reseal(crafted);
  expect_refused(*target, crafted, tag, "it was not written by tbmdem's checkpoint writer.");
  // Files: not a checkpoint, missing, and the path named in the message.
  const auto text = temp_file("not_a_checkpoint");
  write_bytes(text, "# x y z r\n0 0 0 0.001\n");
  try {
    read_checkpoint(*target, text, tag);
    ADD_FAILURE() << "a text file was accepted";
  } catch (const tbmdem::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(text.string() + ": the data is not a tbmdem checkpoint"));
  }
  std::filesystem::remove(text);
  EXPECT_THROW(read_checkpoint(*target, temp_file("missing"), tag), tbmdem::InputError);
  EXPECT_THROW(write_checkpoint(*source, temp_file("tag"), std::string(70000, 't')), tbmdem::InputError);

  // After all those refusals the target is the untouched twin of a fresh build, and
  // the good checkpoint still restores into it.
  auto twin = small_scene();
  target->run(50);
  twin->run(50);
  expect_identical(*twin, *target, "refused target against its untouched twin");
  restore_from(*target, good, tag);
  EXPECT_EQ(bytes_of(*target, tag), good);
  EXPECT_EQ(target->state_hash(), source->state_hash());
}

// The file functions: write_checkpoint is atomic (no partial file is left beside
// it) and overwrites an older checkpoint; read_checkpoint restores what it wrote.
TEST(Checkpoint, FileRoundTripOverwritesAtomically) {
  auto sim = small_scene();
  const auto path = temp_file("round_trip");
  sim->run(100);
  write_checkpoint(*sim, path, "t");
  sim->run(100);
  write_checkpoint(*sim, path, "t");
  for (const auto& entry : std::filesystem::directory_iterator(path.parent_path()))
    EXPECT_EQ(entry.path().string().find(path.filename().string() + ".partial"), std::string::npos);
  auto restored = small_scene();
  read_checkpoint(*restored, path, "t");
  expect_identical(*sim, *restored, "file round trip at step 200");
  EXPECT_EQ(restored->step(), 200u);
  std::filesystem::remove(path);
}

}  // namespace checkpoint_test
