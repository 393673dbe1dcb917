// Rock, DiscCutter, Machine: every field is refused outside its range with a
// sentence naming the field (its key carries the unit), the value and the range.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "model_fixtures.hpp"

using namespace tbmdem::models;
using namespace tbmdem::models::testing;

namespace {

/// Values just outside a field's range (or NaN), in the key's unit.
template <class T>
std::vector<double> bad_values(const QuantityField<T>& f) {
  const double span = f.max - f.min;
  return {f.min_inclusive ? f.min - 0.01 * span : f.min, f.max_inclusive ? f.max + 0.01 * span : f.max,
          std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()};
}

template <class T>
void expect_every_field_refused(const T& valid, std::span<const QuantityField<T>> fields, const char* context) {
  ASSERT_NO_THROW(valid.validate(context));
  for (const auto& f : fields) {
    for (double bad : bad_values(f)) {
      T object = valid;
      object.*f.member = f.to_si(bad);
      const std::string message = input_error([&] { object.validate(context); });
      SCOPED_TRACE(message);
      EXPECT_EQ(message.rfind(std::string(context) + ": ", 0), 0u) << "starts with the context";
      EXPECT_NE(message.find(std::string(f.key)), std::string::npos) << "names the key (with its unit)";
      EXPECT_NE(message.find(std::string(f.meaning)), std::string::npos) << "says what the field is";
      EXPECT_NE(message.find(" = " + tbmdem::format_number(f.from_si(f.to_si(bad)))), std::string::npos)
          << "gives the value";
      EXPECT_NE(message.find(tbmdem::format_number(f.max)), std::string::npos) << "gives the range";
      EXPECT_TRUE(one_sentence(message));
    }
  }
}

}  // namespace

TEST(RockValidation, EveryFieldIsRefusedOutsideItsRange) {
  expect_every_field_refused<Rock>(granite(), rock_fields(), "granite.toml");
}

TEST(DiscCutterValidation, EveryFieldIsRefusedOutsideItsRange) {
  expect_every_field_refused<DiscCutter>(cutter_17in(), disc_cutter_fields(), "cutter");
}

TEST(MachineValidation, EveryFieldIsRefusedOutsideItsRange) {
  expect_every_field_refused<Machine>(machine_8m(), machine_fields(), "machine");
}

TEST(RockValidation, MessageReadsAsOneSentence) {
  Rock r = granite();
  r.ucs = units::from_MPa(-5.0);
  EXPECT_EQ(input_error([&] { r.validate("granite.toml"); }),
            "granite.toml: ucs_MPa (uniaxial compressive strength) = -5 is not allowed: it must be in [1, 1000].");
}

TEST(RockValidation, PoissonRatioMustLieStrictlyBetweenZeroAndHalf) {
  Rock r = granite();
  r.poisson_ratio = 0.5;
  EXPECT_EQ(input_error([&] { r.validate(); }),
            "rock: poisson_ratio (Poisson's ratio) = 0.5 is not allowed: it must be in (0, 0.5).");
  r.poisson_ratio = 0.0;
  EXPECT_NE(input_error([&] { r.validate(); }).find("poisson_ratio (Poisson's ratio) = 0 "), std::string::npos);
}

TEST(RockValidation, TensileStrengthMustBeBelowCompressiveStrength) {
  Rock r = granite();
  r.bts = units::from_MPa(50.0);
  r.ucs = units::from_MPa(40.0);
  EXPECT_EQ(input_error([&] { r.validate("rock"); }),
            "rock: bts_MPa (Brazilian tensile strength) = 50 is not allowed: it must be less than ucs_MPa = 40.");
  r.bts = r.ucs;  // equal is refused too
  EXPECT_THROW(r.validate(), tbmdem::InputError);
}

TEST(DiscCutterValidation, FilletMustFitOnTheTip) {
  DiscCutter c = cutter_17in();
  c.tip_fillet_radius = units::from_mm(10.0);  // 2 × 10 mm > 19 mm
  EXPECT_EQ(input_error([&] { c.validate("cutter"); }),
            "cutter: tip_fillet_radius_mm (tip fillet radius) = 10 is not allowed: it must be at most half the tip "
            "width, 9.5.");
  c.tip_fillet_radius = units::from_mm(9.5);  // exactly T/2: a fully rounded tip
  EXPECT_NO_THROW(c.validate());
}

TEST(ValueTypes, RangesInTheKeysUnitsMatchTheSiMembers) {
  // The table converts with the key's unit: 432 mm is 0.432 m, 147.3 MPa is 147.3e6 Pa.
  const DiscCutter c = cutter_17in();
  EXPECT_EQ(find_field(disc_cutter_fields(), "diameter_mm")->in_key_unit(c), 432.0);
  EXPECT_DOUBLE_EQ(find_field(disc_cutter_fields(), "max_rim_speed_m_min")->in_key_unit(c), 165.0);
  EXPECT_DOUBLE_EQ(find_field(rock_fields(), "ucs_MPa")->in_key_unit(granite()), 147.3);
  EXPECT_DOUBLE_EQ(find_field(machine_fields(), "max_rpm")->in_key_unit(machine_8m()), 7.0);
  EXPECT_EQ(find_field(rock_fields(), "no_such_key"), nullptr);
}
