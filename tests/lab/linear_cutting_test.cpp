// The linear cutting test on small coarse scenes (seconds each): the forces, their
// directions and the contact point in the frame of DESIGN.md, the rise with p,
// bonded rock against an unbonded bed.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cstdio>

#include "tbmdem/dem/contact_laws.hpp"
#include "tbmdem/dem/linear_cutting_test.hpp"
#include "tbmdem/models/units.hpp"

using namespace tbmdem::dem;

namespace {

/// A small disc (100 mm, 10 mm tip) so that a 3 mm-sphere block of a few hundred
/// spheres holds a whole cut.
tbmdem::models::DiscCutter small_cutter() {
  tbmdem::models::DiscCutter c;
  c.name = "test disc";
  c.diameter = 0.100;
  c.tip_width = 0.010;
  c.tip_fillet_radius = 0.002;
  c.flank_half_angle = 20.0 * kPi / 180.0;
  c.rated_load = 100e3;
  c.max_rim_speed = 165.0 / 60.0;
  return c;
}

LabMaterial rock(bool bonded) {
  LabMaterial m;
  if (bonded)
    m.law = make_elastic_brittle_law({76.5e9, 0.19, 33e6, 66e6}, {76.5e9, 0.19, 0.879}, {0.05});  // granite-initial
  else
    m.law = make_frictional_contact_law({76.5e9, 0.19, 0.879}, {0.05});
  m.assembly.radii = {3e-3, 0.1};
  m.local_damping = 0.7;
  return m;
}

LinearCuttingOptions scene(double penetration) {
  LinearCuttingOptions o;
  o.spacing = 0.03;
  o.penetration = penetration;
  o.speed = 10.0;
  o.margins.steady_length = 0.03;
  o.margins.side = 0.02;
  o.margins.below = 0.03;  // a fixed base closer than ~10 sphere diameters props the cut up (see the issue 5 note)
  return o;
}

LinearCuttingResult cut(const LabMaterial& m, const LinearCuttingOptions& o) {
  tbb::task_arena arena(2);
  return run_linear_cutting_test(m, small_cutter(), o, &arena);
}

}  // namespace

// F_N pushes the cutter up, F_R resists the cut, and F_R < F_N (paper Fig. 3, DESIGN.md
// "Frame and units"); the cutter touches the rock ahead of its lowest point and
// between the surface and the cut's depth.
TEST(LinearCutting, ForcesPointAsTheFrameSaysAndTheContactIsAheadOfTheLowestPoint) {
  const LinearCuttingOptions o = scene(0.004);
  const auto r = cut(rock(true), o);
  for (const PassResult* p : {&r.pass1, &r.pass2}) {
    std::printf("F_N %.2f kN, F_R %.2f kN, F_S %.2f kN over %zu steady samples\n", p->normal.mean / 1e3,
                p->rolling.mean / 1e3, p->side.mean / 1e3, p->steady_samples);
    EXPECT_GT(p->steady_samples, 20u);
    EXPECT_GT(p->normal.mean, 0.0);
    EXPECT_GT(p->rolling.mean, 0.0);
    EXPECT_LT(p->rolling.mean, p->normal.mean);
    EXPECT_GE(p->normal.maximum, p->normal.percentile95);
    EXPECT_GE(p->normal.percentile95, p->normal.mean);
    EXPECT_GT(p->specific_energy, 0.0);
    EXPECT_GT(p->broken_bonds_tension + p->broken_bonds_shear, 0u);
  }
  double dx = 0.0, z = 0.0, w = 0.0;
  for (const auto& s : r.history)
    if (s.pass == 1 && s.cutter_x >= r.pass1.steady_from && s.cutter_x <= r.pass1.steady_to && s.contacts > 0)
      dx += s.normal * s.contact_dx, z += s.normal * s.contact_z, w += s.normal;
  ASSERT_GT(w, 0.0);
  dx /= w;
  z /= w;
  std::printf("mean contact point: %.2f mm ahead of the lowest point, at z = %.2f mm\n", dx * 1e3, z * 1e3);
  EXPECT_GT(dx, 0.0);                    // ahead: the rock in front is what the cutter breaks
  EXPECT_LT(dx, 0.025);                  // within the contact chord √(2Rp) = 20 mm (plus a sphere)
  EXPECT_LT(z, 0.003);                   // below the top (plus a protruding sphere)
  EXPECT_GT(z, -o.penetration - 0.001);  // not below the tip
}

// Deeper cuts need more force (paper Figs. 17–18).
TEST(LinearCutting, MeanForcesRiseWithPenetration) {
  LinearCuttingOptions shallow = scene(0.002), deep = scene(0.005);
  shallow.second_pass = deep.second_pass = false;
  const auto a = cut(rock(true), shallow);
  const auto b = cut(rock(true), deep);
  std::printf("p = 2 mm: F_N %.2f F_R %.2f kN; p = 5 mm: F_N %.2f F_R %.2f kN\n", a.pass1.normal.mean / 1e3,
              a.pass1.rolling.mean / 1e3, b.pass1.normal.mean / 1e3, b.pass1.rolling.mean / 1e3);
  EXPECT_GT(b.pass1.normal.mean, 1.2 * a.pass1.normal.mean);
  EXPECT_GT(b.pass1.rolling.mean, 1.2 * a.pass1.rolling.mean);
}

// A bed of the same spheres without bonds (sand) is far easier to cut than rock.
TEST(LinearCutting, UnbondedBedNeedsMuchLessForceThanBondedRock) {
  LinearCuttingOptions o = scene(0.004);
  o.second_pass = false;
  const auto bonded = cut(rock(true), o);
  const auto loose = cut(rock(false), o);
  std::printf("bonded F_N %.2f kN, F_R %.2f kN; unbonded F_N %.2f kN, F_R %.2f kN\n", bonded.pass1.normal.mean / 1e3,
              bonded.pass1.rolling.mean / 1e3, loose.pass1.normal.mean / 1e3, loose.pass1.rolling.mean / 1e3);
  EXPECT_EQ(loose.bonds, 0u);
  EXPECT_LT(loose.pass1.normal.mean, 0.3 * bonded.pass1.normal.mean);
  EXPECT_LT(loose.pass1.rolling.mean, 0.3 * bonded.pass1.rolling.mean);
}
