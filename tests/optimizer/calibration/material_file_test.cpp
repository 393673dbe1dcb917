// A written material file loads with the project's loader, every value and the
// [provenance] table intact; the optional tan φ_b key only where the law has it.
#include "tbmdem/calibration/material_file.hpp"

#include <gtest/gtest.h>

#include "lab_material.hpp"
#include "tbmdem/models/preset_files.hpp"

using namespace tbmdem;

TEST(MaterialFile, RoundTripsThroughTheLoader) {
  models::DemMaterial m = test::small_granite_like();  // then values without a short decimal form
  m.name = "granite-test";
  m.source = "a \"quoted\" source";
  m.law = "mohr-coulomb";
  m.bond_youngs_modulus = 76.512345678e9;
  m.stiffness_ratio = 0.1934567;
  m.bond_tensile_strength = 33.3333e6;
  m.bond_shear_strength = 133.3332e6;
  m.bond_friction_coefficient = 0.7;
  m.radius_mean = 2.7e-3;
  m.bond_range = 1.41;
  const std::string text =
      calibration::format_material_file(m, "line one\nline two", "law = \"mohr-coulomb\"\nseeds = [1, 2]\n");
  EXPECT_EQ(text.rfind("# line one\n# line two\n", 0), 0u);
  const models::DemMaterial r = models::parse_dem_material(text, "written");
  EXPECT_EQ(r.name, m.name);
  EXPECT_EQ(r.source, m.source);
  EXPECT_EQ(r.law, m.law);
  for (const auto& field : models::dem_material_fields())
    EXPECT_DOUBLE_EQ(field.in_key_unit(r), field.in_key_unit(m)) << field.key;
  EXPECT_NE(r.provenance.find("seeds = [ 1, 2 ]"), std::string::npos) << r.provenance;

  m.law = "elastic-brittle";
  m.bond_friction_coefficient = 0.0;
  const std::string plain = calibration::format_material_file(m, "", "");
  EXPECT_EQ(plain.find("bond_friction_coefficient"), std::string::npos);
  EXPECT_EQ(plain.find("[provenance]"), std::string::npos);
  EXPECT_EQ(models::parse_dem_material(plain, "plain").bond_friction_coefficient, 0.0);
}
