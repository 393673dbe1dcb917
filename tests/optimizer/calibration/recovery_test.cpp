// The calibration recovers known micro-parameters: targets are the lab properties
// that the known parameters produce (6 spheres across, seed 1), the fit starts from
// a perturbed guess (E_c +30 %, σ_b −25 %, k_t/k_n −20 %) and must come back within
// a few per cent. τ_b/σ_b is held (UCS and BTS hardly depend on it: tension governs).
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>

#include "lab_material.hpp"
#include "tbmdem/calibration/calibration.hpp"
#include "tbmdem/scenes/material.hpp"

using namespace tbmdem;
using namespace tbmdem::calibration;

TEST(Calibration, RecoversKnownMicroParameters) {
  const models::DemMaterial known = test::small_granite_like();
  dem::LabPropertiesOptions lab;
  lab.particles_across = 6;
  lab.seed = 1;
  tbb::task_arena arena(2);
  dem::LabProperties produced;
  arena.execute([&] { produced = dem::measure_lab_properties(dem::make_lab_material(known), lab); });

  CalibrationTargets targets;
  targets.target = produced;
  targets.relative_tolerance = 0.015;  // the objective's jitter at 6 across is ~1 %
  targets.poisson_tolerance = 0.003;
  models::DemMaterial guess = known;
  guess.bond_youngs_modulus *= 1.3;
  guess.bond_tensile_strength *= 0.75;
  guess.bond_shear_strength *= 0.75;
  guess.stiffness_ratio *= 0.8;
  const MicroParameters parameters(guess, {{Unknown::BondModulus, 1e9, 1000e9},
                                           {Unknown::StiffnessRatio, 0.05, 1.0},
                                           {Unknown::TensileStrength, 1e6, 1000e6}});
  CalibrationOptions options;
  options.lab = lab;
  options.max_iterations = 10;
  const CalibrationResult r = calibrate(parameters, targets, options, arena, [](const CalibrationProgress& p) {
    std::printf("iteration %d cost %.3g errors %+.4f %+.4f %+.4f %+.4f (%zu simulations)\n", p.iteration, p.cost,
                p.relative_errors[0], p.relative_errors[1], p.relative_errors[2], p.relative_errors[3], p.simulations);
  });
  std::printf("recovered after %d iterations, %zu simulations: E_c %.4g GPa, xi %.4g, sigma_b %.4g MPa\n%s\n",
              r.iterations, r.simulations, r.material.bond_youngs_modulus / 1e9, r.material.stiffness_ratio,
              r.material.bond_tensile_strength / 1e6, r.ceres_brief_report.c_str());
  // How close is close: at 6 spheres across one packing's strengths are chaotic in
  // the last bits of the engine — the same start point measured UCS +7.1 % off the
  // target on one build and +10.1 % on another that differs only in how the pair
  // pass rounds (FMA contraction of the energy path), and the fit then ends at E_c
  // +0.2 % / ξ +0.2 % or at E_c +3.9 % / ξ −9.4 % (ν is weakly sensitive to ξ). The
  // bounds below hold for both; the fit must still undo the +30 % / −25 % / −20 % start.
  EXPECT_NEAR(r.material.bond_youngs_modulus / known.bond_youngs_modulus, 1.0, 0.05);
  EXPECT_NEAR(r.material.stiffness_ratio / known.stiffness_ratio, 1.0, 0.10);
  EXPECT_NEAR(r.material.bond_tensile_strength / known.bond_tensile_strength, 1.0, 0.05);
  for (int i = 0; i < kPropertyCount; ++i) EXPECT_NEAR(r.relative_error[i], 0.0, 0.035) << property_keys()[i];
  EXPECT_NE(r.ceres_full_report.find("Solver Summary"), std::string::npos);
  EXPECT_LE(r.simulations, 16u);
}
