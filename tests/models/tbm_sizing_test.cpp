// TBM sizing (paper eqs. 2–6) against a hand calculation, and which limit binds.
#include "tbmdem/models/tbm_sizing.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "model_fixtures.hpp"

using namespace tbmdem::models;
using namespace tbmdem::models::testing;

namespace {
const CuttingGeometry kGeometry{units::from_mm(80.0), units::from_mm(6.0)};
const CutterLoads kLoads{units::from_kN(200.0), units::from_kN(25.0), 0.0};
}  // namespace

TEST(TbmSizing, EightMetreMachineByHand) {
  // Layout (cutterhead_layout_test): N_c = 55, Σ r = 0.08·(1 + ... + 47) + Σ gauge
  //   = 90.24 + 31.42706 = 121.66706 m.
  // F_N = 200 kN, F_R = 25 kN, f_L = 1.2, D = 8 m:
  //   F_T    = 55 · 200 · 1.2            = 13 200 kN          (eq. 2)
  //   T      = 25 · 121.66706            = 3 041.677 kN·m     (eq. 3)
  //   T_eq4  = 55 · 25 · 8 · 1.2 / 4     = 3 300 kN·m         (eq. 4)
  //   T_drive = 1.2 · 3 041.677          = 3 650.012 kN·m
  //   speed: rim 2.75 m/s / 4 m = 0.6875 rad/s = 6.56514 rpm; machine 7 rpm;
  //          power 3 500 kW / 3 650.012 kN·m = 0.958901 rad/s -> the rim speed binds
  //   P      = 0.6875 · 3 650.012        = 2 509.383 kW       (eq. 5)
  //   SE     = 25e3 / (0.006 · 0.080)    = 5.208333e7 J/m³ = 14.46759 kWh/m³ (eq. 1)
  //   PR     = 0.006 m · 6.56514 rpm · 60 = 2.363451 m/h
  //   PR_eq6 = 4 · 0.8 · 3.5e6 / (5.208333e7 · π · 64) = 1.069521e-3 m/s = 3.850276 m/h (eq. 6)
  //   η_implied = PR·SE·πD²/(4 P_inst) = n F_R D²/(8 S P_inst)
  //             = 0.6875 · 25e3 · 64 / (8 · 0.08 · 3.5e6) = 1.1e6/2.24e6 = 0.4910714
  //   AR     = 2.363451 · 0.4 · 24       = 22.68913 m/day
  const TbmSizing s = size_tbm(machine_8m(), cutter_17in(), kGeometry, kLoads);
  EXPECT_EQ(s.cutters(), 55u);
  EXPECT_NEAR(s.layout.sum_of_radii(), 121.66706, 1e-5);
  EXPECT_NEAR(units::to_kN(s.thrust), 13200.0, 1e-9);
  EXPECT_NEAR(units::to_kNm(s.torque), 3041.677, 1e-3);
  EXPECT_NEAR(units::to_kNm(s.torque_eq4), 3300.0, 1e-9);
  EXPECT_NEAR(units::to_kNm(s.drive_torque), 3650.012, 1e-3);
  EXPECT_NEAR(s.rotational_speed, 0.6875, 1e-12);
  EXPECT_NEAR(units::to_rpm(s.rotational_speed), 6.56514, 1e-5);
  EXPECT_NEAR(s.power_limited_rotational_speed, 0.958901, 1e-6);
  EXPECT_NEAR(units::to_kW(s.power), 2509.383, 1e-3);
  EXPECT_NEAR(units::to_kWh_per_m3(s.specific_energy), 14.46759, 1e-5);
  EXPECT_NEAR(units::to_m_per_h(s.penetration_rate), 2.363451, 1e-6);
  EXPECT_NEAR(units::to_m_per_h(s.penetration_rate_eq6), 3.850276, 1e-6);
  EXPECT_NEAR(s.implied_efficiency, 0.4910714, 1e-7);
  EXPECT_NEAR(s.advance_rate * 86400.0, 22.68913, 1e-5);
  EXPECT_TRUE(s.feasible);
  EXPECT_EQ(s.binding_limit, SizingLimit::RimSpeed);
  // The ratios: 200/250, 13 200/21 000, 3 650/9 000, 2 509/3 500, rim 1, 6.565/7.
  EXPECT_NEAR(s.check(SizingLimit::CutterLoad).ratio(), 0.8, 1e-12);
  EXPECT_NEAR(s.check(SizingLimit::Thrust).ratio(), 13200.0 / 21000.0, 1e-12);
  EXPECT_NEAR(s.check(SizingLimit::Torque).ratio(), 0.4055569, 1e-7);
  EXPECT_NEAR(s.check(SizingLimit::InstalledPower).ratio(), 0.7169666, 1e-7);
  EXPECT_NEAR(s.check(SizingLimit::RimSpeed).ratio(), 1.0, 1e-12);
  EXPECT_NEAR(s.check(SizingLimit::MachineSpeed).ratio(), 6.565141 / 7.0, 1e-7);
}

TEST(TbmSizing, EquationSixWithImpliedEfficiencyReproducesTheRate) {
  // By definition of η_implied, eq. 6 with it gives p·RPM back.
  const TbmSizing s = size_tbm(machine_8m(), cutter_17in(), kGeometry, kLoads);
  EXPECT_NEAR(s.penetration_rate_eq6 * s.implied_efficiency / machine_8m().energy_transfer_efficiency,
              s.penetration_rate, 1e-15);
}

TEST(TbmSizing, PowerBindsWhenTheDriveIsSmall) {
  // 2 000 kW / 3 650.012 kN·m = 0.547943 rad/s = 5.23247 rpm < 6.565 rpm (rim).
  Machine m = machine_8m();
  m.installed_power = units::from_kW(2000.0);
  const TbmSizing s = size_tbm(m, cutter_17in(), kGeometry, kLoads);
  EXPECT_TRUE(s.feasible);
  EXPECT_EQ(s.binding_limit, SizingLimit::InstalledPower);
  EXPECT_NEAR(units::to_rpm(s.rotational_speed), 5.23247, 1e-5);
  EXPECT_NEAR(units::to_kW(s.power), 2000.0, 1e-9);
  EXPECT_TRUE(s.check(SizingLimit::InstalledPower).satisfied());
}

TEST(TbmSizing, MachineSpeedBindsWhenItIsBelowTheRimLimit) {
  Machine m = machine_8m();
  m.max_rotational_speed = units::from_rpm(5.0);
  const TbmSizing s = size_tbm(m, cutter_17in(), kGeometry, kLoads);
  EXPECT_TRUE(s.feasible);
  EXPECT_EQ(s.binding_limit, SizingLimit::MachineSpeed);
  EXPECT_NEAR(units::to_rpm(s.rotational_speed), 5.0, 1e-12);
  // PR = 0.006 · 5 · 60 = 1.8 m/h.
  EXPECT_NEAR(units::to_m_per_h(s.penetration_rate), 1.8, 1e-12);
}

TEST(TbmSizing, OverloadedCutterMakesTheDesignInfeasible) {
  // F_N = 300 kN against a 250 kN rating: ratio 1.2; the thrust 55·300·1.2 = 19 800 kN still fits.
  CutterLoads loads = kLoads;
  loads.normal = units::from_kN(300.0);
  const TbmSizing s = size_tbm(machine_8m(), cutter_17in(), kGeometry, loads);
  EXPECT_FALSE(s.feasible);
  EXPECT_EQ(s.binding_limit, SizingLimit::CutterLoad);
  EXPECT_NEAR(s.check(SizingLimit::CutterLoad).ratio(), 1.2, 1e-12);
  EXPECT_TRUE(s.check(SizingLimit::Thrust).satisfied());
}

TEST(TbmSizing, TheWorstViolationBinds) {
  // Thrust 13 200/12 000 = 1.1 and torque 3 650/3 000 = 1.217: the torque binds.
  Machine m = machine_8m();
  m.max_thrust = units::from_kN(12000.0);
  m.max_torque = units::from_kNm(3000.0);
  const TbmSizing s = size_tbm(m, cutter_17in(), kGeometry, kLoads);
  EXPECT_FALSE(s.feasible);
  EXPECT_EQ(s.binding_limit, SizingLimit::Torque);
  EXPECT_FALSE(s.check(SizingLimit::Thrust).satisfied());
  m.max_torque = units::from_kNm(9000.0);
  EXPECT_EQ(size_tbm(m, cutter_17in(), kGeometry, kLoads).binding_limit, SizingLimit::Thrust);
}

TEST(TbmSizing, EquationFourApproximatesEquationThreeTimesTheLosses) {
  // Tracks spread evenly over the radius average D/4, so eq. 4 ≈ f_L·eq. 3; the
  // gauge cutters crowd the rim, so the layout's torque is a little larger.
  for (const double S : {0.065, 0.080, 0.100}) {
    const TbmSizing s = size_tbm(machine_8m(), cutter_17in(), {S, 0.006}, kLoads);
    EXPECT_NEAR(s.drive_torque / s.torque_eq4, 1.0, 0.15) << S;
  }
}

TEST(TbmSizing, RefusesBadLoads) {
  CutterLoads loads = kLoads;
  loads.rolling = 0.0;
  EXPECT_EQ(input_error([&] { size_tbm(machine_8m(), cutter_17in(), kGeometry, loads); }),
            "--rolling-kN (rolling force per cutter) = 0 is not allowed: it must be in [0.001, 10000].");
  loads = kLoads;
  loads.normal = NAN;
  const std::string m = input_error([&] { size_tbm(machine_8m(), cutter_17in(), kGeometry, loads); });
  EXPECT_NE(m.find("--normal-kN (normal force per cutter) = NaN"), std::string::npos) << m;
  loads = kLoads;
  loads.side = units::from_kN(-20000.0);
  EXPECT_NE(input_error([&] {
              size_tbm(machine_8m(), cutter_17in(), kGeometry, loads);
            }).find("--side-kN (side force per cutter) = -20000"),
            std::string::npos);
}

TEST(TbmSizing, LimitKeysAreStable) {
  EXPECT_EQ(sizing_limit_key(SizingLimit::CutterLoad), "cutter_load");
  EXPECT_EQ(sizing_limit_key(SizingLimit::Thrust), "thrust");
  EXPECT_EQ(sizing_limit_key(SizingLimit::Torque), "torque");
  EXPECT_EQ(sizing_limit_key(SizingLimit::InstalledPower), "installed_power");
  EXPECT_EQ(sizing_limit_key(SizingLimit::RimSpeed), "rim_speed");
  EXPECT_EQ(sizing_limit_key(SizingLimit::MachineSpeed), "machine_rpm");
}
