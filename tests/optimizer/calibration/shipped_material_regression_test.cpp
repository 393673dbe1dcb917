// Regression of the calibrated materials shipped in data/materials: measuring a
// material's first held-out seed again (10 spheres across, the file's strain rate)
// gives the UCS, BTS, E and ν its [provenance] records for that seed. A change to the
// engine, the lab tests or the material loader that moves a shipped rock shows here.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <string>

// The provenance table is TOML text; the test reads it with toml++ header-only, as
// models/src/preset_files.cpp does (the library itself exports no toml++).
#define TOML_HEADER_ONLY 1
#if __has_include(<toml++/toml.hpp>)
#include <toml++/toml.hpp>
#else
#include <toml++/toml.h>
#endif

#include "common/shipped_materials.hpp"
#include "tbmdem/models/preset_files.hpp"
#include "tbmdem/scenes/lab_properties.hpp"
#include "tbmdem/scenes/material.hpp"

using namespace tbmdem;

namespace {

double recorded(const toml::table& provenance, const std::string& key, std::size_t index) {
  const auto* array = provenance[key].as_array();
  if (!array || index >= array->size())
    throw std::runtime_error("provenance has no " + key + "[" + std::to_string(index) + "]");
  return (*array)[index].value<double>().value();
}

}  // namespace

// Tolerances: one packing's strengths at 10 across are chaotic in the engine's last bits
// (a build that rounds one multiply-add differently moves UCS by a few per cent; see
// recovery_test.cpp), so UCS, BTS and E must agree within 3.5 % and ν within 0.01.
class ShippedMaterial : public testing::TestWithParam<test::ShippedMaterialFile> {};

// One test per material, so that ctest runs them side by side and names the one that moved.
TEST_P(ShippedMaterial, FirstHeldOutSeedReproducesItsRecordedProperties) {
  const char* name = GetParam().name;
  const auto m = models::load_dem_material(test::shipped_material_file(name));
  const toml::table provenance = toml::parse(m.provenance);
  dem::LabPropertiesOptions lab;
  lab.particles_across = provenance["particles_across"].value<double>().value();
  lab.strain_rate = provenance["strain_rate_per_s"].value<double>().value();
  lab.seed = std::uint64_t(recorded(provenance, "seeds", 1));
  tbb::task_arena arena(2);
  const dem::LabProperties p = dem::measure_lab_properties(dem::make_lab_material(m), lab, &arena);
  std::printf(
      "%s seed %llu: UCS %.2f (recorded %.2f) MPa, BTS %.3f (%.3f) MPa, E %.2f (%.2f) GPa, nu %.4f (%.4f), %.1f s\n",
      name, (unsigned long long)lab.seed, p.ucs / 1e6, recorded(provenance, "achieved_ucs_MPa", 1), p.bts / 1e6,
      recorded(provenance, "achieved_bts_MPa", 1), p.youngs_modulus / 1e9,
      recorded(provenance, "achieved_youngs_modulus_GPa", 1), p.poisson_ratio,
      recorded(provenance, "achieved_poisson_ratio", 1), p.wall_seconds);
  EXPECT_NEAR(p.ucs / 1e6 / recorded(provenance, "achieved_ucs_MPa", 1), 1.0, 0.035);
  EXPECT_NEAR(p.bts / 1e6 / recorded(provenance, "achieved_bts_MPa", 1), 1.0, 0.035);
  EXPECT_NEAR(p.youngs_modulus / 1e9 / recorded(provenance, "achieved_youngs_modulus_GPa", 1), 1.0, 0.035);
  EXPECT_NEAR(p.poisson_ratio, recorded(provenance, "achieved_poisson_ratio", 1), 0.01);
}

INSTANTIATE_TEST_SUITE_P(ShippedMaterials, ShippedMaterial, testing::ValuesIn(test::kShippedMaterials),
                         [](const testing::TestParamInfo<test::ShippedMaterialFile>& material) {
                           std::string name = material.param.name;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });
