// The calibrated granites shipped in data/materials load with the project's loader,
// at their preset's sphere radius, with the lab-test damping of granite-initial and
// the provenance of the run that made them.
#include "common/shipped_materials.hpp"

#include <gtest/gtest.h>

#include "tbmdem/models/preset_files.hpp"

using namespace tbmdem;

TEST(ShippedMaterials, CalibratedGranitesLoadWithTheirProvenance) {
  for (const auto& [name, radius_mm] : test::kShippedMaterials) {
    const auto m = models::load_dem_material(test::shipped_material_file(name));
    EXPECT_EQ(m.name, name);
    EXPECT_NEAR(m.radius_mean * 1e3, radius_mm, 1e-12) << name;
    EXPECT_EQ(m.local_damping, 0.7) << name;
    EXPECT_EQ(m.damping_ratio, 0.05) << name;
    EXPECT_EQ(m.friction, 0.879) << name;
    for (const auto* key : {"target_bts_MPa", "achieved_ucs_MPa", "held_out_mean_poisson_ratio",
                            "held_out_spread_bts_MPa", "iterations", "wall_seconds", "date", "law"})
      EXPECT_NE(m.provenance.find(key), std::string::npos) << name << ": " << key;
  }
}
