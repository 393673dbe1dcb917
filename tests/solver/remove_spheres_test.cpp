// Taking spheres out of a running scene (Simulation::remove_spheres: the cut clears its
// debris between passes): the sphere leaves every pair, its intact bonds are counted as
// removed with it, its kinetic energy is booked as gone, and only free spheres go.
#include <gtest/gtest.h>

#include "test_scenes.hpp"

namespace remove_spheres_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;
using namespace tbmdem::dem::test;

// A chain of three bonded spheres, the last one moving: removing it drops its bond (the
// middle sphere keeps the other), books ½mv² as ejected, and leaves the removed sphere
// where it was, at rest; a fixed sphere is not removed.
TEST(RemoveSpheres, ASphereLeavesItsPairsAndItsEnergyIsBooked) {
  constexpr double r = 1e-3;
  std::vector<SphereSpec> spheres = {make_sphere({0, 0, 0}, r, kRockDensity, Motion::Fixed),
                                     make_sphere({2 * r, 0, 0}, r), make_sphere({4 * r, 0, 0}, r)};
  spheres[2].velocity = {0, 0.3, 0};
  Simulation sim(spheres, unbreakable_bond_law(50e9, 0.3), SimulationOptions{});
  ASSERT_EQ(sim.bond_pairs_within(1.01), 2u);
  sim.run(10);
  const Eigen::Vector3d where = sim.position(2);
  const double kinetic =
      0.5 * sim.mass(2) * sim.velocity(2).squaredNorm() + 0.5 * 0.4 * sim.mass(2) * r * r * sim.spin(2).squaredNorm();
  const double booked = sim.energy().ejected_kinetic;
  EXPECT_EQ(sim.remove_spheres({0, 2}), 1u);  // the fixed sphere 0 stays
  EXPECT_NEAR(sim.energy().ejected_kinetic - booked, kinetic, 1e-12 * kinetic + 1e-300);
  EXPECT_EQ(sim.motion(2), Motion::Removed);
  EXPECT_EQ(sim.motion(0), Motion::Fixed);
  sim.run(10);
  EXPECT_EQ(sim.bond_counts().intact, 1u);
  EXPECT_EQ(sim.bond_counts().removed_with_spheres, 1u);
  EXPECT_EQ((sim.position(2) - where).norm(), 0.0);
  EXPECT_EQ(sim.velocity(2).norm(), 0.0);
  for (std::size_t q = 0; q < sim.pairs().size(); ++q) {
    const auto id_i = sim.particles().id[sim.pairs().i[q]], id_j = sim.particles().id[sim.pairs().j[q]];
    EXPECT_TRUE(id_i != 2 && id_j != 2) << "a pair still holds the removed sphere";
  }
}

}  // namespace remove_spheres_test
