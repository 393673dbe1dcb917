// Unit conversions: exact round trips and the factors the reports rely on.
#include "tbmdem/models/units.hpp"

#include <gtest/gtest.h>

using namespace tbmdem::models;

TEST(Units, RoundTripsReturnTheValueTyped) {
  for (double v : {0.0, 1.0, 6.0, 19.0, 80.0, 147.3, 10.2, 432.0, 483.0, 0.24, 165.0, 8.47, 1e-9, 12345.678}) {
    EXPECT_DOUBLE_EQ(units::to_MPa(units::from_MPa(v)), v);
    EXPECT_DOUBLE_EQ(units::to_kN(units::from_kN(v)), v);
    EXPECT_DOUBLE_EQ(units::to_kNm(units::from_kNm(v)), v);
    EXPECT_DOUBLE_EQ(units::to_mm(units::from_mm(v)), v);
    EXPECT_DOUBLE_EQ(units::to_kW(units::from_kW(v)), v);
    EXPECT_DOUBLE_EQ(units::to_kWh_per_m3(units::from_kWh_per_m3(v)), v);
    EXPECT_DOUBLE_EQ(units::to_m_per_min(units::from_m_per_min(v)), v);
    EXPECT_DOUBLE_EQ(units::to_m_per_h(units::from_m_per_h(v)), v);
    EXPECT_DOUBLE_EQ(units::to_rpm(units::from_rpm(v)), v);
    EXPECT_DOUBLE_EQ(units::to_deg(units::from_deg(v)), v);
  }
}

TEST(Units, MillimetresConvertExactly) {
  // Division by the exact 1000 is correctly rounded: from_mm(432) is the double
  // nearest 0.432, and back again gives 432 with no 431.99999999999994.
  EXPECT_EQ(units::from_mm(432.0), 0.432);
  EXPECT_EQ(units::to_mm(0.432), 432.0);
  EXPECT_EQ(units::to_mm(units::from_mm(19.0)), 19.0);
}

TEST(Units, FactorsAreTheDefinitions) {
  EXPECT_EQ(units::from_MPa(147.3), 147.3e6);
  EXPECT_EQ(units::from_kN(250.0), 250000.0);
  // 1 kWh = 1000 W × 3600 s = 3.6e6 J.
  EXPECT_EQ(units::from_kWh_per_m3(1.0), 3.6e6);
  // 165 m/min = 165/60 = 2.75 m/s.
  EXPECT_DOUBLE_EQ(units::from_m_per_min(165.0), 2.75);
  // 60 rpm = one revolution per second = 2π rad/s.
  EXPECT_DOUBLE_EQ(units::from_rpm(60.0), 2.0 * units::kPi);
  // 1 m/h = 1/3600 m/s.
  EXPECT_DOUBLE_EQ(units::from_m_per_h(3600.0), 1.0);
  EXPECT_DOUBLE_EQ(units::from_deg(180.0), units::kPi);
}
