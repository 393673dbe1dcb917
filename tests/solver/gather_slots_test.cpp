// The force gather (Simulation step 4): each sphere sums its pairs' forces through
// its gather slots, and a group of kGatherGroup spheres stops at the most slots any
// of them uses. Checked against the plain sum over the pair list in slot order
// (pairs where the sphere is j, by pair index, then those where it is i): the same
// bits, so stopping early at the padding changes nothing.

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "test_scenes.hpp"

namespace gather_slots_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;
using namespace tbmdem::dem::test;

namespace {

/// ~600 bonded spheres (r 1 mm ± 10 %) shaken for 200 steps: bonds and contacts of
/// many different counts per sphere, and at least one neighbour rebuild.
std::unique_ptr<Simulation> shaken_block() {
  std::vector<SphereSpec> spheres = make_spheres(cube_packing(600, 1e-3, 5), kRockDensity);
  randomize_motion(spheres, 0.05);
  SimulationOptions options;
  options.skin = 0.5e-3;
  auto sim = std::make_unique<Simulation>(spheres, unbreakable_bond_law(5e9, 0.3), options);
  EXPECT_GT(sim->bond_pairs_within(1.05), spheres.size());
  sim->run(200);
  return sim;
}

bool is_padding(const PairList& pairs, std::uint32_t entry) { return (entry >> 1) == pairs.size(); }

}  // namespace

TEST(GatherSlots, EachGroupStopsAtTheMostSlotsItsSpheresUse) {
  const auto sim = shaken_block();
  const PairList& pairs = sim->pairs();
  const std::size_t n = sim->size(), K = pairs.slots_per_particle;
  ASSERT_EQ(pairs.group_slots.size(), (n + kGatherGroup - 1) / kGatherGroup);
  std::size_t shorter = 0;  // groups whose spheres all use fewer slots than the widest sphere
  for (std::size_t g = 0; g < pairs.group_slots.size(); ++g) {
    std::uint32_t most = 0;
    for (std::size_t i = g * kGatherGroup; i < std::min(n, (g + 1) * kGatherGroup); ++i) {
      std::uint32_t used = 0;
      while (used < K && !is_padding(pairs, pairs.slot[i * K + used])) ++used;
      for (std::size_t k = used; k < K; ++k) EXPECT_TRUE(is_padding(pairs, pairs.slot[i * K + k])) << i << ' ' << k;
      most = std::max(most, used);
    }
    EXPECT_EQ(pairs.group_slots[g], most) << "group " << g;
    if (most < K) ++shorter;
  }
  // The shortcut is exercised: most groups stop before the widest sphere's count.
  EXPECT_GT(shorter, pairs.group_slots.size() / 2) << "slots per particle " << K;
}

TEST(GatherSlots, TheGatheredForceAndTorqueAreThePairSumsInSlotOrder) {
  const auto sim = shaken_block();
  const PairList& pairs = sim->pairs();
  const ParticleArrays& p = sim->particles();
  const std::size_t n = sim->size();
  std::vector<double> fx(n, 0.0), fy(n, 0.0), fz(n, 0.0), sx(n, 0.0), sy(n, 0.0), sz(n, 0.0);
  auto add = [&](std::uint32_t i, std::size_t q, double sign) {  // ±1 × F is exact: no rounding to differ in
    fx[i] += sign * pairs.fx[q];
    fy[i] += sign * pairs.fy[q];
    fz[i] += sign * pairs.fz[q];
    sx[i] += pairs.sx[q];
    sy[i] += pairs.sy[q];
    sz[i] += pairs.sz[q];
  };
  for (std::size_t q = 0; q < pairs.size(); ++q) add(pairs.j[q], q, -1.0);  // j receives −F
  for (std::size_t q = 0; q < pairs.size(); ++q) add(pairs.i[q], q, 1.0);
  double largest = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(p.fx[i], fx[i]) << "sphere slot " << i;
    ASSERT_EQ(p.fy[i], fy[i]) << "sphere slot " << i;
    ASSERT_EQ(p.fz[i], fz[i]) << "sphere slot " << i;
    ASSERT_EQ(p.tx[i], p.radius[i] * sx[i]) << "sphere slot " << i;
    ASSERT_EQ(p.ty[i], p.radius[i] * sy[i]) << "sphere slot " << i;
    ASSERT_EQ(p.tz[i], p.radius[i] * sz[i]) << "sphere slot " << i;
    largest = std::max(largest, std::abs(fx[i]) + std::abs(fy[i]) + std::abs(fz[i]));
  }
  EXPECT_GT(largest, 0.0);  // the block is loaded: the comparison is not between zeros
}

}  // namespace gather_slots_test
