// The smallest UCS and Brazilian runs the laboratory accepts, here so that the
// sanitizer build covers the lab code (tests/lab holds the physics, Release only).
#include <gtest/gtest.h>

#include "tbmdem/laws/contact_laws.hpp"
#include "tbmdem/scenes/brazilian_disc.hpp"
#include "tbmdem/scenes/uniaxial_compression.hpp"

namespace lab_smoke_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;

TEST(LabSmoke, SmallestUcsAndBrazilianRunsGivePlausibleProperties) {
  LabMaterial m;
  m.law = make_elastic_brittle_law({60e9, 0.3, 30e6, 60e6}, {60e9, 0.3, 0.5}, {0.05});
  UniaxialTestOptions u;
  u.shape.particles_across = 6;
  u.loading.strain_rate = 2.0;
  const auto ucs = run_uniaxial_compression_test(m, u);
  EXPECT_GT(ucs.ucs, 10e6);
  EXPECT_LT(ucs.ucs, 300e6);
  EXPECT_GT(ucs.youngs_modulus, 10e9);
  EXPECT_LT(ucs.youngs_modulus, 60e9);  // below E_c: a random packing is softer than its bonds
  EXPECT_GT(ucs.poisson_ratio, 0.0);
  EXPECT_LT(ucs.poisson_ratio, 0.5);
  EXPECT_GT(ucs.broken_tension + ucs.broken_shear, 0u);
  BrazilianTestOptions b;
  b.shape.particles_across = 6;
  b.loading.strain_rate = 2.0;
  const auto bts = run_brazilian_test(m, b);
  EXPECT_GT(bts.bts, 1e6);
  EXPECT_LT(bts.bts, ucs.ucs);
  EXPECT_GT(bts.broken_tension, 0u);
}

}  // namespace lab_smoke_test
