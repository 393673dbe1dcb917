// Bad input is refused before any work starts, with one clear sentence that names
// the field and the value (tbmdem::InputError), never a crash.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>

#include "tbmdem/engine/boundary.hpp"
#include "tbmdem/models/validation.hpp"
#include "test_scenes.hpp"

namespace input_validation_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;
using namespace tbmdem::dem::test;
using tbmdem::InputError;

namespace {
constexpr double kRadius = 1e-3, kEc = 50e9;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<SphereSpec> two_spheres() {
  return {make_sphere({0, 0, 0}, kRadius), make_sphere({2 * kRadius, 0, 0}, kRadius)};
}

/// Runs `action`, expects an InputError, and returns its message.
std::string refusal(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected tbmdem::InputError, got another exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected tbmdem::InputError, nothing was thrown";
  return {};
}

/// One sentence: not empty, one line, ends with a full stop, and no full stop
/// followed by a space and a capital (a second sentence).
void expect_one_sentence(const std::string& m) {
  ASSERT_FALSE(m.empty());
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  EXPECT_EQ(m.back(), '.') << m;
  for (std::size_t k = 0; k + 2 < m.size(); ++k)
    if (m[k] == '.' && m[k + 1] == ' ' && std::isupper(static_cast<unsigned char>(m[k + 2])))
      ADD_FAILURE() << "more than one sentence: " << m;
}

void expect_names(const std::string& message, const std::string& field, const std::string& value) {
  expect_one_sentence(message);
  EXPECT_NE(message.find(field), std::string::npos) << "field '" << field << "' missing from: " << message;
  EXPECT_NE(message.find(value), std::string::npos) << "value '" << value << "' missing from: " << message;
}

ContactLawPtr good_law() { return unbreakable_bond_law(kEc, 0.3); }
}  // namespace

TEST(InputValidation, NegativeRadiusIsRefusedNamingSphereFieldAndValue) {
  auto spheres = two_spheres();
  spheres[1].radius = -1e-3;
  const std::string m = refusal([&] { Simulation sim(spheres, good_law()); });
  expect_names(m, "radius", "-0.001");
  EXPECT_NE(m.find("sphere 1"), std::string::npos) << m;
}

TEST(InputValidation, ZeroDensityIsRefusedNamingFieldAndValue) {
  auto spheres = two_spheres();
  spheres[0].density = 0.0;
  const std::string m = refusal([&] { Simulation sim(spheres, good_law()); });
  expect_names(m, "density", "= 0");
  EXPECT_NE(m.find("sphere 0"), std::string::npos) << m;
}

TEST(InputValidation, NanPositionIsRefusedNamingFieldAndValue) {
  auto spheres = two_spheres();
  spheres[1].position.y() = kNaN;
  const std::string m = refusal([&] { Simulation sim(spheres, good_law()); });
  expect_names(m, "position[1]", "NaN");
  EXPECT_NE(m.find("sphere 1"), std::string::npos) << m;
}

TEST(InputValidation, NanVelocityIsRefusedAtConstructionAndInSetVelocity) {
  auto spheres = two_spheres();
  spheres[0].velocity.z() = kNaN;
  expect_names(refusal([&] { Simulation sim(spheres, good_law()); }), "velocity[2]", "NaN");
  Simulation sim(two_spheres(), good_law());
  expect_names(refusal([&] { sim.set_velocity(1, {kNaN, 0, 0}); }), "velocity[0]", "NaN");
  expect_names(refusal([&] {
                 sim.set_spin(1, {0, std::numeric_limits<double>::infinity(), 0});
               }),
               "spin[1]", "infinity");
  EXPECT_EQ(sim.velocity(1), Eigen::Vector3d::Zero());  // the refused value was not stored
}

// The critical step of this pair is Δt_crit (read from the engine); a Δt of ten
// times that is refused at the first run, and the sentence names both numbers.
TEST(InputValidation, TimeStepAboveCriticalIsRefusedNamingBothNumbers) {
  double critical = 0.0;
  {
    Simulation probe(two_spheres(), good_law());
    probe.bond_pairs_within(1.01);
    critical = probe.critical_time_step();
  }
  ASSERT_GT(critical, 0.0);
  SimulationOptions options;
  options.time_step = 10.0 * critical;
  Simulation sim(two_spheres(), good_law(), options);
  sim.bond_pairs_within(1.01);
  const std::string m = refusal([&] { sim.run(1); });
  expect_names(m, "time_step", tbmdem::format_number(options.time_step));
  EXPECT_NE(m.find(tbmdem::format_number(critical)), std::string::npos) << m;
  EXPECT_EQ(sim.step(), 0u);  // nothing ran
  // At the critical step itself it is accepted.
  options.time_step = critical;
  Simulation ok(two_spheres(), good_law(), options);
  ok.bond_pairs_within(1.01);
  EXPECT_NO_THROW(ok.run(1));
}

TEST(InputValidation, BadLawParametersAreRefusedNamingFieldAndValue) {
  expect_names(refusal([] {
                 make_elastic_brittle_law({kEc, 2.0, 1e6, 1e6}, {kEc, 0.3, 0.5}, {0.0});
               }),
               "stiffness_ratio", "= 2 ");
  expect_names(refusal([] { make_frictional_contact_law({kEc, 0.3, -0.5}, {0.0}); }), "friction", "-0.5");
  expect_names(refusal([] {
                 make_elastic_brittle_law({-kEc, 0.3, 1e6, 1e6}, {kEc, 0.3, 0.5}, {0.0});
               }),
               "youngs_modulus", tbmdem::format_number(-kEc));
  expect_names(refusal([] { make_frictional_contact_law({kEc, 0.3, 0.5}, {1.5}); }), "damping", "1.5");
  expect_names(refusal([] {
                 make_contact_law("frictional", {{"youngs_modulus_Pa", kEc}, {"stiffness_ratio", 0.3}});
               }),
               "friction", "missing");
}

TEST(InputValidation, ZeroLengthWallNormalIsRefusedNamingTheWall) {
  const auto law = make_frictional_contact_law({kEc, 0.3, 0.5}, {0.0});
  const std::string m =
      refusal([&] { PlanarWall wall("floor", law, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()); });
  expect_names(m, "normal", "0");
  EXPECT_NE(m.find("floor"), std::string::npos) << m;
  expect_names(refusal([&] { PlanarWall w("roof", law, Eigen::Vector3d::Zero(), {0, kNaN, 1}); }), "roof", "NaN");
}

TEST(InputValidation, BadOptionsAndEmptyScenesAreRefused) {
  SimulationOptions options;
  options.safety_factor = 1.5;
  expect_names(refusal([&] { Simulation sim(two_spheres(), good_law(), options); }), "safety_factor", "1.5");
  options = {};
  options.gravity.z() = kNaN;
  expect_names(refusal([&] { Simulation sim(two_spheres(), good_law(), options); }), "gravity[2]", "NaN");
  expect_one_sentence(refusal([] { Simulation sim({}, good_law()); }));
  expect_one_sentence(refusal([] { Simulation sim(two_spheres(), nullptr); }));
  Simulation sim(two_spheres(), good_law());
  expect_names(refusal([&] { sim.bond_pairs_within(5.0); }), "bond range factor", "5");
  expect_names(refusal([&] { sim.position(7); }), "sphere index 7", "2");
}

}  // namespace input_validation_test
