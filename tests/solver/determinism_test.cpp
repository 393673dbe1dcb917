// Determinism: results do not depend on the thread count (bitwise) nor on the
// Verlet skin (to round-off), so pair state must survive every list rebuild.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "tbmdem/engine/boundary.hpp"
#include "tbmdem/scenes/benchmark_scene.hpp"
#include "test_scenes.hpp"

namespace determinism_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;
using namespace tbmdem::dem::test;

namespace {
struct BreakingRun {
  std::uint64_t hash = 0;
  BondCounts bonds;
  std::size_t bonds_created = 0;
  std::uint64_t rebuilds = 0;
};

/// The benchmark scene (bonded granite block, fixed base, top layer pressed down
/// at 1 m/s) with ~1,500 spheres, built and run for 2,000 steps in an arena of T threads.
BreakingRun run_breaking_scene(int threads, const ContactLawPtr& law = nullptr) {
  tbb::task_arena arena(threads);
  BreakingRun r;
  BenchmarkScene scene;
  arena.execute([&] {
    BenchmarkSceneOptions options;
    options.particles = 1500;
    options.platen_speed = 1.0;
    options.law = law;
    scene = build_benchmark_scene(options);
  });
  scene.simulation->run(2000, arena);
  r.hash = scene.simulation->state_hash();
  r.bonds = scene.simulation->bond_counts();
  r.bonds_created = scene.bonds;
  r.rebuilds = scene.simulation->statistics().rebuilds;
  return r;
}
}  // namespace

// Exact property (DESIGN.md "Solver design"): no atomics on doubles and sums in a
// fixed block order, so the state after 2,000 steps of a breaking scene is
// bitwise the same on 1, 2 and 4 threads: the 64-bit state hash (positions,
// velocities, spins, bond counts, step) is identical. The scene must really break
// bonds (in both modes) and rebuild its lists, or the test would prove little.
TEST(Determinism, BreakingSceneStateHashIsIdenticalOnOneTwoAndFourThreads) {
  const BreakingRun one = run_breaking_scene(1);
  ASSERT_GT(one.bonds.broken(), 0u);
  EXPECT_GT(one.bonds.broken_tension, 0u);
  EXPECT_GT(one.bonds.broken_shear, 0u);
  EXPECT_LT(one.bonds.broken(), one.bonds_created);
  EXPECT_GT(one.rebuilds, 5u);
  for (int threads : {2, 4}) {
    const BreakingRun other = run_breaking_scene(threads);
    EXPECT_EQ(other.hash, one.hash) << threads << " threads";
    EXPECT_EQ(other.bonds.broken_tension, one.bonds.broken_tension) << threads << " threads";
    EXPECT_EQ(other.bonds.broken_shear, one.bonds.broken_shear) << threads << " threads";
  }
  std::printf("breaking scene: %zu bonds, %zu broken (%zu tension, %zu shear), %llu rebuilds, hash %016llx\n",
              one.bonds_created, one.bonds.broken(), one.bonds.broken_tension, one.bonds.broken_shear,
              static_cast<unsigned long long>(one.rebuilds), static_cast<unsigned long long>(one.hash));
}

// The same with moment-carrying bonds (their rotation state, moments and the
// second gather pass): bitwise the same on 1 and 2 threads, bonds breaking in both
// modes under bending as well.
TEST(Determinism, ParallelBondSceneStateHashIsIdenticalOnOneAndTwoThreads) {
  const BreakingRun one = run_breaking_scene(1, benchmark_parallel_bond_law());
  ASSERT_GT(one.bonds.broken(), 0u);
  EXPECT_GT(one.bonds.broken_tension, 0u);
  EXPECT_GT(one.bonds.broken_shear, 0u);
  EXPECT_GT(one.rebuilds, 5u);
  const BreakingRun two = run_breaking_scene(2, benchmark_parallel_bond_law());
  EXPECT_EQ(two.hash, one.hash);
  EXPECT_EQ(two.bonds.broken_tension, one.bonds.broken_tension);
  EXPECT_EQ(two.bonds.broken_shear, one.bonds.broken_shear);
  std::printf("parallel-bond breaking scene: %zu broken (%zu tension, %zu shear), hash %016llx\n", one.bonds.broken(),
              one.bonds.broken_tension, one.bonds.broken_shear, static_cast<unsigned long long>(one.hash));
}

// The same with flat joints (their elements' state, partial damage, held joints), a
// fifth of them installed unbonded: bitwise the same on 1 and 2 threads.
TEST(Determinism, FlatJointSceneStateHashIsIdenticalOnOneAndTwoThreads) {
  const BreakingRun one = run_breaking_scene(1, benchmark_flat_joint_law(0.8));
  ASSERT_GT(one.bonds.broken(), 0u);
  EXPECT_GE(one.rebuilds, 3u);  // the lists were rebuilt (5 in the sanitizer build, more in Release)
  const BreakingRun two = run_breaking_scene(2, benchmark_flat_joint_law(0.8));
  EXPECT_EQ(two.hash, one.hash);
  EXPECT_EQ(two.bonds.broken_tension, one.bonds.broken_tension);
  EXPECT_EQ(two.bonds.broken_shear, one.bonds.broken_shear);
  std::printf("flat-joint breaking scene: %zu joints lost their bond (%zu tension, %zu shear), hash %016llx\n",
              one.bonds.broken(), one.bonds.broken_tension, one.bonds.broken_shear,
              static_cast<unsigned long long>(one.hash));
}

namespace {
constexpr double kMeanRadius = 0.5e-3;  // m
constexpr double kEc = 1e8;             // Pa: soft, so that the cluster travels far in few steps

/// A bonded cluster of ~250 spheres flying at the floor, translating and spinning as
/// a body while every sphere's own spin is zero (so bonds' tangential springs load
/// from the first step); it hits a frictional floor and bounces. Elastic: bonds never break.
std::unique_ptr<Simulation> flying_cluster(double skin_in_radii, double time_step, const ContactLawPtr& law) {
  const Packing packing = cube_packing(250, kMeanRadius, 3);
  std::vector<SphereSpec> spheres = make_spheres(packing, kRockDensity);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double z_min = INFINITY;
  for (const auto& s : spheres) {
    centre += s.position / double(spheres.size());
    z_min = std::min(z_min, s.position.z() - s.radius);
  }
  const Eigen::Vector3d velocity(1.0, 0.3, -2.0), body_spin(150.0, 300.0, 80.0);  // m/s, rad/s
  for (auto& s : spheres) {
    s.position.z() -= z_min - 0.5e-3;  // lowest point 0.5 mm above the floor
    s.velocity = velocity + body_spin.cross(s.position - centre);
  }
  SimulationOptions options;
  options.skin = skin_in_radii * kMeanRadius;
  options.time_step = time_step;
  auto sim = std::make_unique<Simulation>(spheres, law, options);
  EXPECT_GT(sim->bond_pairs_within(1.05), spheres.size());
  const auto wall = make_frictional_contact_law({kEc, 0.3, 0.5}, {0.05});
  sim->add_boundary(std::make_unique<PlanarWall>("floor", wall, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()));
  return sim;
}
}  // namespace

// Exact property: the Verlet skin only decides which pairs are *listed*; a pair
// that is listed but not touching contributes exactly zero, and the state of a
// pair (bonded, L0, u_t) survives every rebuild. So two runs with skins of 0.05 and
// 0.5 mean radii follow the same trajectory; only the summation order of a sphere's
// forces may differ (the particles are re-sorted at different rebuilds), i.e.
// round-off, 1e-16 per step. Over 4,000 steps of a cluster that hits the floor
// (tangential springs loaded in bonds, in new contacts and at the wall) the
// positions must agree to 1e-10 of the cluster size. Both runs must rebuild often
// (a lost u_t would show at once) and the wall friction and the tangential springs
// must carry load. Δt is fixed, below both runs' critical estimates.
namespace {
void expect_skin_independent(const ContactLawPtr& law) {
  double dt = INFINITY;
  for (double skin : {0.05, 0.5}) dt = std::min(dt, flying_cluster(skin, 0.0, law)->critical_time_step());
  dt *= 0.4;
  auto thin = flying_cluster(0.05, dt, law);
  auto thick = flying_cluster(0.5, dt, law);
  double wall_friction = 0.0, torque_max = 0.0;
  for (int chunk = 0; chunk < 40; ++chunk) {
    thin->run(100);
    thick->run(100);
    const Eigen::Vector3d f = thin->boundary(0).loads().force;
    wall_friction = std::max(wall_friction, std::hypot(f.x(), f.y()));
    for (std::size_t k = 0; k < thin->size(); ++k) torque_max = std::max(torque_max, thin->torque(k).norm());
  }
  double size = 0.0, worst = 0.0, worst_spin = 0.0, spin_scale = 0.0;
  const Eigen::Vector3d c0 = thin->position(0);
  for (std::size_t k = 0; k < thin->size(); ++k) size = std::max(size, (thin->position(k) - c0).norm());
  for (std::size_t k = 0; k < thin->size(); ++k) {
    worst = std::max(worst, (thin->position(k) - thick->position(k)).norm() / size);
    worst_spin = std::max(worst_spin, (thin->spin(k) - thick->spin(k)).norm());
    spin_scale = std::max(spin_scale, thin->spin(k).norm());
  }
  EXPECT_LT(worst, 1e-10);
  EXPECT_LT(worst_spin, 1e-8 * spin_scale);
  EXPECT_GT(thin->statistics().rebuilds, 20u);
  EXPECT_GT(thick->statistics().rebuilds, 5u);
  EXPECT_GT(thin->statistics().rebuilds, thick->statistics().rebuilds);
  EXPECT_GT(wall_friction, 0.0);
  EXPECT_GT(torque_max, 0.0);
  EXPECT_EQ(thin->bond_counts().broken(), 0u);
  std::printf(
      "skin 0.05 vs 0.5 r: %llu vs %llu rebuilds, max position difference %.2e of the cluster size, "
      "spin %.2e relative; wall friction up to %.3g N\n",
      static_cast<unsigned long long>(thin->statistics().rebuilds),
      static_cast<unsigned long long>(thick->statistics().rebuilds), worst, worst_spin / spin_scale, wall_friction);
}
}  // namespace

TEST(Determinism, VerletSkinDoesNotChangeTheTrajectoryOfAnElasticScene) {
  expect_skin_independent(unbreakable_bond_law(kEc, 0.3, 0.5, 0.05));
}

// Flat joints: their elements' state survives every rebuild and re-sort (where the
// pair's sides swap and the elements mirror) too.
TEST(Determinism, VerletSkinDoesNotChangeTheTrajectoryOfAFlatJointScene) {
  expect_skin_independent(make_contact_law("flat-joint", {{"youngs_modulus_Pa", kEc},
                                                          {"stiffness_ratio", 0.3},
                                                          {"tensile_strength_Pa", kUnbreakable},
                                                          {"shear_strength_Pa", kUnbreakable},
                                                          {"joint_elements_radial", 2},
                                                          {"joint_elements_around", 3},
                                                          {"friction", 0.5},
                                                          {"damping_ratio", 0.05}}));
}

// The same with moment-carrying bonds: their rotation state (twist, bending) survives
// every rebuild and re-sort too.
TEST(Determinism, VerletSkinDoesNotChangeTheTrajectoryOfAParallelBondScene) {
  expect_skin_independent(make_contact_law("parallel-bond", {{"youngs_modulus_Pa", kEc},
                                                             {"stiffness_ratio", 0.3},
                                                             {"tensile_strength_Pa", kUnbreakable},
                                                             {"shear_strength_Pa", kUnbreakable},
                                                             {"friction", 0.5},
                                                             {"damping_ratio", 0.05}}));
}

}  // namespace determinism_test
