// A contact law added from outside the library, the way every law is added: its bond
// (stiffness fields, failure test, validate), its parameter table and factory, and one
// register_contact_law call. Then the registry lists it, make_contact_law builds it by
// name and checks its parameters from its table, a material file names it, and the
// engine runs it — nothing in the library changed.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tbmdem/laws/contact_laws.hpp"
#include "tbmdem/laws/law_factory.hpp"
#include "tbmdem/laws/law_parameters.hpp"
#include "tbmdem/models/dem_material.hpp"
#include "tbmdem/models/validation.hpp"
#include "tbmdem/scenes/material.hpp"
#include "test_scenes.hpp"

namespace registered_law_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;
using namespace tbmdem::dem::test;

namespace {

/// A bond that breaks in tension at σ_b·A and never in shear.
struct TensionCutoffBond {
  double youngs_modulus = 0.0;    ///< E_c, Pa
  double stiffness_ratio = 0.0;   ///< k_t/k_n
  double tensile_strength = 0.0;  ///< σ_b, Pa

  void validate(const std::string& prefix) const {
    law_rows::bond_youngs_modulus().check(prefix, youngs_modulus);
    law_rows::bond_stiffness_ratio().check(prefix, stiffness_ratio);
    law_rows::bond_tensile_strength().check(prefix, tensile_strength);
  }
  void describe(RunIdentity& id) const {
    id.add("youngs_modulus_Pa", youngs_modulus);
    id.add("stiffness_ratio", stiffness_ratio);
    id.add("tensile_strength_Pa", tensile_strength);
  }
  std::uint8_t failure(double normal_force, double, double area) const {
    return normal_force >= tensile_strength * area ? std::uint8_t(BreakMode::Tension) : std::uint8_t(0);
  }
};

LawDescriptor tension_cutoff_law() {
  return {
      "tension-cutoff",
      "a bond that breaks in tension only (a test law)",
      true,
      {law_rows::bond_youngs_modulus(), law_rows::bond_stiffness_ratio(), law_rows::bond_tensile_strength(),
       law_rows::contact_youngs_modulus(), law_rows::contact_stiffness_ratio(), law_rows::contact_friction(),
       law_rows::damping_ratio()},
      [](const LawParameters& p) {
        const TensionCutoffBond bond{p.at("youngs_modulus_Pa"), p.at("stiffness_ratio"), p.at("tensile_strength_Pa")};
        const CoulombContact contact{p.at("contact_youngs_modulus_Pa"), p.at("contact_stiffness_ratio"),
                                     p.at("friction")};
        return make_validated_law("tension-cutoff", ContactKernel<TensionCutoffBond>{
                                                        bond, contact, NormalViscousDamping{p.at("damping_ratio")}});
      }};
}

/// Registers the law once for every test of this suite (the registry lives as long as the process).
void register_tension_cutoff() {
  static const bool registered = [] {
    register_contact_law(tension_cutoff_law());
    return true;
  }();
  (void)registered;
}

constexpr double kRadius = 1e-3, kEc = 50e9, kStrength = 10e6, kSpeed = 1.0;

LawParameters parameters() {
  return {{"youngs_modulus_Pa", kEc}, {"stiffness_ratio", 0.3}, {"tensile_strength_Pa", kStrength}, {"friction", 0.5}};
}

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const tbmdem::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RegisteredLaw, IsListedAfterTheBuiltInLawsAndBuiltByName) {
  register_tension_cutoff();
  const auto names = contact_law_names();
  ASSERT_GE(names.size(), 5u);
  EXPECT_EQ(names[0], "elastic-brittle");
  EXPECT_EQ(names.back(), "tension-cutoff");
  const ContactLawPtr law = make_contact_law("tension-cutoff", parameters());
  EXPECT_EQ(law->name(), "tension-cutoff");
  EXPECT_TRUE(law->can_bond());
  EXPECT_FALSE(law->carries_moments());
  // Defaults from the table: the contact's modulus is the bond's, damping 0.
  const PairStiffness k = law->stiffness(kRadius, 2 * kRadius, false);
  EXPECT_DOUBLE_EQ(k.normal, kEc * kPi * kRadius * kRadius / (2 * kRadius));
  EXPECT_EQ(law->damping_ratio(), 0.0);
  EXPECT_NE(laws_with_parameter("tensile_strength_Pa").find("tension-cutoff"), std::string::npos);
}

TEST(RegisteredLaw, ItsTableRefusesMissingUnknownAndOutOfRangeParameters) {
  register_tension_cutoff();
  LawParameters missing = parameters();
  missing.erase("tensile_strength_Pa");
  EXPECT_EQ(refusal([&] { make_contact_law("tension-cutoff", missing); }),
            "contact law tension-cutoff needs the parameter tensile_strength_Pa, which is missing.");
  LawParameters unknown = parameters();
  unknown["shear_strength_Pa"] = 20e6;
  EXPECT_EQ(refusal([&] { make_contact_law("tension-cutoff", unknown); }),
            "contact law tension-cutoff has no parameter shear_strength_Pa (value 2e+07).");
  LawParameters out_of_range = parameters();
  out_of_range["stiffness_ratio"] = 1.5;
  EXPECT_NE(
      refusal([&] { make_contact_law("tension-cutoff", out_of_range); }).find("tension-cutoff.bond.stiffness_ratio"),
      std::string::npos);
  EXPECT_NE(refusal([] { register_contact_law(tension_cutoff_law()); }).find("registered already"), std::string::npos);
}

// Closed form, as for the built-in bonds (bond_breakage_test.cpp): spheres separating
// at ±V stretch the bond by 2V·nΔt after n steps; it breaks at the first step with
// k_n·2VnΔt ≥ σ_b A, n_b = ⌈σ_b A/(2 k_n V Δt)⌉ = 3001 here. Sliding sideways by far more
// than any shear strength would allow, it never breaks.
TEST(RegisteredLaw, BreaksExactlyAtItsTensileStrengthAndNeverInShear) {
  register_tension_cutoff();
  const ContactLawPtr law = make_contact_law("tension-cutoff", parameters());
  const double kn = normal_stiffness(kEc, kRadius, 2 * kRadius);
  const double rn = kStrength * kPi * kRadius * kRadius;
  const double dt = rn / (2.0 * kn * kSpeed * 3000.5);
  SimulationOptions options;
  options.time_step = dt;

  Simulation pulled({make_sphere({0, 0, 0}, kRadius, kRockDensity, Motion::Prescribed, {-kSpeed, 0, 0}),
                     make_sphere({2 * kRadius, 0, 0}, kRadius, kRockDensity, Motion::Prescribed, {kSpeed, 0, 0})},
                    law, options);
  ASSERT_EQ(pulled.bond_pairs_within(1.01), 1u);
  pulled.run(3001);
  EXPECT_TRUE(pulled.broken_bonds().empty());
  pulled.run(1);
  ASSERT_EQ(pulled.broken_bonds().size(), 1u);
  EXPECT_EQ(pulled.broken_bonds()[0].step, 3001u);
  EXPECT_EQ(pulled.broken_bonds()[0].mode, BreakMode::Tension);

  // Shear: a relative tangential displacement u = 20 µm loads the bond with k_t·u = 15 σ_b A
  // (any shear strength up to 15 σ_b would have broken it) while it stretches by only
  // u²/4r = 0.1 µm (k_n·0.1 µm = σ_b A/4); the bond holds.
  Simulation sheared({make_sphere({0, 0, 0}, kRadius, kRockDensity, Motion::Prescribed, {0, -kSpeed, 0}),
                      make_sphere({2 * kRadius, 0, 0}, kRadius, kRockDensity, Motion::Prescribed, {0, kSpeed, 0})},
                     law, options);
  ASSERT_EQ(sheared.bond_pairs_within(1.01), 1u);
  const auto steps = std::size_t(20e-6 / (2 * kSpeed * dt));
  sheared.run(steps);
  EXPECT_TRUE(sheared.broken_bonds().empty());
  EXPECT_GT(std::abs(sheared.force(1).y()), 10.0 * rn);
}

// A material file names the law like a built-in one; the parameters it does not have
// are refused by name when set, as for the built-in laws.
TEST(RegisteredLaw, AMaterialFileNamesIt) {
  register_tension_cutoff();
  tbmdem::models::DemMaterial m;
  m.name = "test-rock";
  m.law = "tension-cutoff";
  m.bond_youngs_modulus = kEc;
  m.stiffness_ratio = 0.3;
  m.bond_tensile_strength = kStrength;
  m.bond_shear_strength = 2 * kStrength;  // a key every bonded law's file has: not used here
  m.friction = 0.5;
  m.density = 2650;
  m.radius_mean = 1e-3;
  m.radius_spread = 0.1;
  m.porosity = 0.4;
  m.bond_range = 1.05;
  EXPECT_EQ(make_contact_law(m)->name(), "tension-cutoff");
  m.bond_radius_factor = 1.5;
  EXPECT_EQ(refusal([&] { make_contact_law(m); }),
            "test-rock: bond_radius_factor = 1.5 is not allowed with law tension-cutoff: it must be 1 unless the law "
            "is parallel-bond or flat-joint.");
}

}  // namespace registered_law_test
