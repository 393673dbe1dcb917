#include "tbmdem/models/dem_material.hpp"

#include <array>

#include "tbmdem/models/units.hpp"

namespace tbmdem::models {

namespace {
constexpr double from_GPa(double GPa) { return GPa * 1e9; }
constexpr double to_GPa(double Pa) { return Pa / 1e9; }

// Ranges: wide enough for any rock model, narrow enough to catch a wrong unit.
const std::array<QuantityField<DemMaterial>, 19> kFields{{
    {"bond_youngs_modulus_GPa", "bond modulus E_c", &DemMaterial::bond_youngs_modulus, from_GPa, to_GPa, 0.01, 2000.0,
     true, true},
    {"stiffness_ratio", "bond stiffness ratio k_t/k_n", &DemMaterial::stiffness_ratio, units::identity, units::identity,
     0.0, 1.0, true, true},
    {"bond_tensile_strength_MPa", "bond tensile strength σ_b", &DemMaterial::bond_tensile_strength, units::from_MPa,
     units::to_MPa, 0.001, 100000.0, true, true},
    {"bond_shear_strength_MPa", "bond shear strength τ_b", &DemMaterial::bond_shear_strength, units::from_MPa,
     units::to_MPa, 0.001, 100000.0, true, true},
    {"bond_friction_coefficient", "bond friction coefficient tan φ_b (mohr-coulomb and parallel-bond laws)",
     &DemMaterial::bond_friction_coefficient, units::identity, units::identity, 0.0, 10.0, true, true, true, 0.0},
    {"bond_radius_factor", "bond radius over the smaller sphere's radius λ (parallel-bond law)",
     &DemMaterial::bond_radius_factor, units::identity, units::identity, 0.1, 2.0, true, true, true, 1.0},
    {"bond_moment_factor", "share of the bond moments in the bond strength β (parallel-bond law)",
     &DemMaterial::bond_moment_factor, units::identity, units::identity, 0.0, 1.0, true, true, true, 1.0},
    {"joint_elements_radial", "rings of elements of a flat joint N_r (flat-joint law)",
     &DemMaterial::joint_elements_radial, units::identity, units::identity, 1.0, 3.0, true, true, true, 1.0},
    {"joint_elements_around", "elements around each ring of a flat joint N_α (flat-joint law)",
     &DemMaterial::joint_elements_around, units::identity, units::identity, 3.0, 8.0, true, true, true, 4.0},
    {"bonded_fraction", "share of the flat joints installed bonded φ_B (flat-joint law)",
     &DemMaterial::bonded_fraction, units::identity, units::identity, 0.0, 1.0, true, true, true, 1.0},
    {"friction", "contact friction coefficient μ", &DemMaterial::friction, units::identity, units::identity, 0.0, 10.0,
     true, true},
    {"rolling_friction", "rolling-resistance coefficient μ_r of unbonded contacts (parallel-bond law)",
     &DemMaterial::rolling_friction, units::identity, units::identity, 0.0, 1.0, true, true, true, 0.0},
    {"density_kg_m3", "sphere density", &DemMaterial::density, units::identity, units::identity, 100.0, 30000.0, true,
     true},
    {"damping_ratio", "contact damping (fraction of critical)", &DemMaterial::damping_ratio, units::identity,
     units::identity, 0.0, 1.0, true, false},
    {"local_damping", "local damping of the lab tests", &DemMaterial::local_damping, units::identity, units::identity,
     0.0, 1.0, true, false},
    {"radius_mm", "mean sphere radius", &DemMaterial::radius_mean, units::from_mm, units::to_mm, 0.001, 1000.0, true,
     true},
    {"radius_spread", "relative spread of the radii", &DemMaterial::radius_spread, units::identity, units::identity,
     0.0, 0.9, true, true},
    {"porosity", "packing porosity", &DemMaterial::porosity, units::identity, units::identity, 0.3, 0.9, true, true},
    {"bond_range", "bond range (multiple of r_i + r_j)", &DemMaterial::bond_range, units::identity, units::identity,
     1.0, 2.0, true, true},
}};

const std::array<TextField<DemMaterial>, 3> kTextFields{{
    {"name", "the material's name", &DemMaterial::name, true},
    {"source", "where the values come from", &DemMaterial::source, false},
    {"law", "the contact law", &DemMaterial::law, true},
}};
}  // namespace

std::span<const QuantityField<DemMaterial>> dem_material_fields() { return kFields; }
std::span<const TextField<DemMaterial>> dem_material_text_fields() { return kTextFields; }

void DemMaterial::validate(std::string_view context) const { check_fields<DemMaterial>(*this, kFields, context); }

}  // namespace tbmdem::models
