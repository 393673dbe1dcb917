#include "tbmdem/scenes/material.hpp"

#include "tbmdem/laws/contact_laws.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

namespace {

/// A material file's law parameter: its law-table key, its member, and whether a law
/// without that key refuses a value other than `neutral` (the optional keys of one
/// law or two) or simply does not use it (the keys every bonded law has).
struct MaterialLawField {
  const char* key;
  double models::DemMaterial::*member;
  bool refused_when_unused;
  double neutral;
};

constexpr MaterialLawField kMaterialLawFields[] = {
    {"youngs_modulus_Pa", &models::DemMaterial::bond_youngs_modulus, false, 0.0},
    {"stiffness_ratio", &models::DemMaterial::stiffness_ratio, false, 0.0},
    {"friction", &models::DemMaterial::friction, false, 0.0},
    {"damping_ratio", &models::DemMaterial::damping_ratio, false, 0.0},
    {"tensile_strength_Pa", &models::DemMaterial::bond_tensile_strength, false, 0.0},
    {"shear_strength_Pa", &models::DemMaterial::bond_shear_strength, false, 0.0},
    {"bond_friction_coefficient", &models::DemMaterial::bond_friction_coefficient, true, 0.0},
    {"bond_radius_factor", &models::DemMaterial::bond_radius_factor, true, 1.0},
    {"bond_moment_factor", &models::DemMaterial::bond_moment_factor, true, 1.0},
    {"rolling_friction", &models::DemMaterial::rolling_friction, true, 0.0},
    {"joint_elements_radial", &models::DemMaterial::joint_elements_radial, true, 1.0},
    {"joint_elements_around", &models::DemMaterial::joint_elements_around, true, 4.0},
    {"bonded_fraction", &models::DemMaterial::bonded_fraction, true, 1.0},
};

}  // namespace

ContactLawPtr make_contact_law(const models::DemMaterial& m) {
  m.validate(m.name.empty() ? "material" : m.name);
  const std::string name = m.name.empty() ? std::string("material") : m.name;
  const LawDescriptor* found = nullptr;
  try {
    found = &contact_law(m.law);
  } catch (const InputError& e) {
    models::rethrow_with_context(name, e);
  }
  const LawDescriptor& law = *found;
  LawParameters parameters;
  for (const auto& f : kMaterialLawFields) {
    const double value = m.*f.member;
    if (law.parameter(f.key))
      parameters[f.key] = value;
    else if (f.refused_when_unused && value != f.neutral)
      throw InputError(name + ": " + f.key + " = " + format_number(value) + " is not allowed with law " + m.law +
                       ": it must be " + format_number(f.neutral) + " unless the law is " + laws_with_parameter(f.key) +
                       ".");
  }
  return tbmdem::dem::make_contact_law(m.law, parameters);
}

SphereAssembly make_sphere_assembly(const models::DemMaterial& m) {
  SphereAssembly a;
  a.radii = {m.radius_mean, m.radius_spread};
  a.porosity = m.porosity;
  a.bond_range = m.bond_range;
  a.density = m.density;
  a.validate();
  return a;
}

LabMaterial make_lab_material(const models::DemMaterial& m) {
  LabMaterial lab;
  lab.law = make_contact_law(m);
  lab.assembly = make_sphere_assembly(m);
  lab.local_damping = m.local_damping;
  lab.validate();
  return lab;
}

}  // namespace tbmdem::dem
