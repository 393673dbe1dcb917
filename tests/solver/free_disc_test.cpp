// A disc cutter that turns freely on its bearing (DiscCutterTool::set_free_spin):
// driven by the rock's friction, it rolls without slip at the prescribed translation,
// and in steady rolling the rock's moment on it balances the bearing's torque.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "tbmdem/laws/contact_laws.hpp"
#include "tbmdem/tools/disc_cutter_tool.hpp"
#include "test_scenes.hpp"

namespace free_disc_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;
using namespace tbmdem::dem::test;

namespace {
constexpr double kBedRadius = 5e-3;    // m, the bed's spheres
constexpr double kDiscRadius = 0.216;  // m, a 17-inch disc
constexpr double kTip = 0.019;         // m
constexpr double kOverlap = 0.1e-3;    // m, the disc's tip below the bed's top
constexpr double kSpeed = 0.5;         // m/s
constexpr double kFriction = 0.5;
constexpr double kInertia = 0.05;  // kg·m², light, so that the spin settles within the run
constexpr double kModulus = 1e9;   // Pa, soft contacts: a long time step

/// What a run of the free disc over the bed measured over its second half.
struct Rolling {
  double mean_spin = 0.0;           ///< rad/s
  double mean_moment = 0.0;         ///< the rock's T_y on the disc, N·m
  double mean_bearing = 0.0;        ///< c_b |F| R, N·m
  double mean_normal = 0.0;         ///< F_z on the disc, N
  double largest_slip_speed = 0.0;  ///< |ω R − v| at the end, m/s
};

/// A flat bed: fixed spheres on a square lattice, tops at z = 0, five rows across the
/// tip. The disc starts above x = 0 with no spin and translates at kSpeed along +x.
Rolling roll_over_bed(double bearing_coefficient, double start_spin) {
  std::vector<SphereSpec> bed;
  for (int i = -5; i < 25; ++i)
    for (int j = -2; j <= 2; ++j)
      bed.push_back(make_sphere({2.0 * kBedRadius * i, 2.0 * kBedRadius * j, -kBedRadius}, kBedRadius, kRockDensity,
                                Motion::Fixed));
  Simulation sim(bed, make_frictional_contact_law(CoulombContact{kModulus, 0.3, kFriction}, NormalViscousDamping{0.2}),
                 SimulationOptions{});
  const auto disc_law =
      make_frictional_contact_law(CoulombContact{kModulus, 0.3, kFriction}, NormalViscousDamping{0.2});
  const DiscCutterProfile profile(kDiscRadius, kTip, 3e-3, 20.0 * kPi / 180.0, 0.06);
  auto& disc = static_cast<DiscCutterTool&>(sim.add_boundary(
      std::make_unique<DiscCutterTool>("disc", disc_law, Eigen::Vector3d(0.0, 0.0, kDiscRadius - kOverlap), profile)));
  disc.set_rolling(Eigen::Vector3d(kSpeed, 0, 0));
  disc.set_angular_velocity(Eigen::Vector3d(0, start_spin, 0));
  disc.set_free_spin(kInertia, bearing_coefficient);
  const double travel = 0.1;  // m: 0.2 s
  const auto steps = std::size_t(travel / kSpeed / sim.time_step());
  Rolling r;
  double samples = 0.0;
  sim.run(steps, [&](const Simulation& s) {
    if (s.step() < steps / 2) return;
    r.mean_spin += disc.angular_velocity().y();
    r.mean_moment += disc.loads().torque.y();
    r.mean_bearing += disc.bearing_torque();
    r.mean_normal += disc.loads().force.z();
    samples += 1.0;
  });
  r.mean_spin /= samples;
  r.mean_moment /= samples;
  r.mean_bearing /= samples;
  r.mean_normal /= samples;
  r.largest_slip_speed = std::abs(disc.angular_velocity().y() * kDiscRadius - kSpeed);
  return r;
}
}  // namespace

// No bearing drag, no spin at the start: friction spins the disc up (dω/dt = μ F_N R / I
// while it slips) until its lowest point is at rest, ω = v/R; from then on it rolls.
// The bed is a lattice of spheres, so the contact jumps from sphere to sphere, and the
// effective rolling radius is R less the overlap (0.1 mm, 5e-4 R): the mean spin over the
// run's second half is v/R within 0.3 %.
TEST(FreeDisc, RollsWithoutSlipAtThePrescribedTranslation) {
  const Rolling r = roll_over_bed(0.0, 0.0);
  const double rolling = kSpeed / kDiscRadius;
  std::printf("free disc, no bearing drag: mean spin %.6f rad/s, v/R %.6f rad/s, F_N %.1f N, moment %.4f N m\n",
              r.mean_spin, rolling, r.mean_normal, r.mean_moment);
  EXPECT_GT(r.mean_normal, 1000.0);  // it does press on the bed
  EXPECT_NEAR(r.mean_spin / rolling, 1.0, 3e-3);
  EXPECT_LT(r.largest_slip_speed, 0.01 * kSpeed);
  // Spinning without drag, the rock holds no steady moment on it.
  EXPECT_LT(std::abs(r.mean_moment), 0.02 * kFriction * r.mean_normal * kDiscRadius);
}

// With the bearing's drag c_b |F| R, steady rolling needs the rock to push the rim
// forward by exactly that moment: the mean of T_y equals the mean bearing torque (the
// disc's spin neither grows nor decays), and the disc still rolls without slip as long
// as the drag is below what friction can give (c_b < μ).
TEST(FreeDisc, RockMomentBalancesTheBearingTorque) {
  constexpr double kBearing = 0.01;
  const Rolling r = roll_over_bed(kBearing, kSpeed / kDiscRadius);
  std::printf("free disc, c_b %.3f: moment %.4f N m, bearing %.4f N m, spin/(v/R) %.6f\n", kBearing, r.mean_moment,
              r.mean_bearing, r.mean_spin * kDiscRadius / kSpeed);
  ASSERT_GT(r.mean_bearing, 0.0);
  EXPECT_NEAR(r.mean_moment / r.mean_bearing, 1.0, 0.02);
  EXPECT_NEAR(r.mean_bearing, kBearing * r.mean_normal * kDiscRadius, 0.02 * r.mean_bearing);
  EXPECT_NEAR(r.mean_spin * kDiscRadius / kSpeed, 1.0, 3e-3);
}

// A drag beyond friction: the bearing holds the disc and it slides (a seized cutter).
// The bearing never reverses the spin: it stops at zero and stays there.
TEST(FreeDisc, ASeizedBearingStopsTheSpinWithoutReversingIt) {
  const Rolling r = roll_over_bed(2.0 * kFriction, kSpeed / kDiscRadius);  // c_b = 1 > μ
  std::printf("free disc, seized: mean spin %.6f rad/s\n", r.mean_spin);
  EXPECT_GE(r.mean_spin, 0.0);
  EXPECT_LT(r.mean_spin, 0.01 * kSpeed / kDiscRadius);
}

// The ring's inertia from its profile against the closed form of a flat annulus: with
// straight sides (no flank angle, no fillet) the profile is a ring of width T from the
// hub R − H to R, I = ρ π T (R⁴ − (R − H)⁴)/2.
TEST(FreeDisc, RingInertiaOfAStraightRingIsTheAnnulusClosedForm) {
  const DiscCutterProfile straight(kDiscRadius, kTip, 0.0, 0.0, 0.06);
  const double inner = kDiscRadius - 0.06;
  const double exact = 7850.0 * kPi * kTip * (std::pow(kDiscRadius, 4) - std::pow(inner, 4)) / 2.0;
  EXPECT_NEAR(DiscCutterTool::ring_inertia(straight) / exact, 1.0, 1e-5);
  // A 17-inch ring with 20° flanks: heavier towards the hub.
  const DiscCutterProfile ring(kDiscRadius, kTip, 3e-3, 20.0 * kPi / 180.0, 0.06);
  EXPECT_GT(DiscCutterTool::ring_inertia(ring), DiscCutterTool::ring_inertia(straight));
}

}  // namespace free_disc_test
