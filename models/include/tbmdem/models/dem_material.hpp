#pragma once
// DemMaterial: a DEM rock's micro-parameters (DESIGN.md "Physics") and how its
// spheres are made — what a material file in data/materials holds. SI inside;
// files use the keys of dem_material_fields() (bond_youngs_modulus_GPa, ...).
// A file may also carry a [provenance] table (targets, achieved values, how it was
// calibrated): kept as text, never read as parameters.

#include <span>
#include <string>
#include <string_view>

#include "tbmdem/models/field_spec.hpp"

namespace tbmdem::models {

struct DemMaterial {
  std::string name;                     ///< e.g. "granite-initial"
  std::string source;                   ///< where the numbers come from
  std::string law = "elastic-brittle";  ///< contact law name (the engine's registry)
  double bond_youngs_modulus = 0.0;     ///< E_c, Pa: k_n = E_c·A/L
  double stiffness_ratio = 0.0;         ///< k_t/k_n
  double bond_tensile_strength = 0.0;   ///< σ_b, Pa: R_n = σ_b·A (eq. 14)
  double bond_shear_strength = 0.0;     ///< τ_b, Pa: R_t = τ_b·A (eq. 15)
  double bond_friction_coefficient =
      0.0;                          ///< tan φ_b of a mohr-coulomb or parallel-bond bond (optional key, 0 otherwise)
  double bond_radius_factor = 1.0;  ///< λ of a parallel-bond bond: bond radius λ·r_min (optional key, 1 otherwise)
  double bond_moment_factor = 1.0;  ///< β of a parallel-bond bond: share of its moments in the strength (optional, 1)
  double joint_elements_radial = 1.0;  ///< N_r of a flat joint: rings of elements (flat-joint law; optional, 1)
  double joint_elements_around = 4.0;  ///< N_α of a flat joint: elements around each ring (flat-joint law; optional, 4)
  double bonded_fraction = 1.0;        ///< φ_B of a flat joint: share of joints installed bonded (optional, 1)
  double friction = 0.0;            ///< μ of unbonded contacts (eq. 17)
  double rolling_friction = 0.0;    ///< μ_r of unbonded contacts: rolling resistance (parallel-bond law; optional, 0)
  double density = 0.0;             ///< sphere density, kg/m³
  double damping_ratio = 0.0;       ///< contact damping, fraction of critical
  double local_damping = 0.0;       ///< Cundall α of the quasi-static lab tests
  double radius_mean = 0.0;         ///< mean sphere radius, m
  double radius_spread = 0.0;       ///< radii uniform in mean·[1 − s, 1 + s]
  double porosity = 0.0;            ///< packing target
  double bond_range = 0.0;          ///< pairs closer than this × (r_i + r_j) are bonded
  std::string provenance;           ///< the file's [provenance] table as TOML text (may be empty)

  void validate(std::string_view context = "material") const;
};

std::span<const QuantityField<DemMaterial>> dem_material_fields();
std::span<const TextField<DemMaterial>> dem_material_text_fields();

}  // namespace tbmdem::models
