#include "tbmdem/scenes/material.hpp"

#include "tbmdem/laws/contact_laws.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

ContactLawPtr make_contact_law(const models::DemMaterial& m) {
  m.validate(m.name.empty() ? "material" : m.name);
  const std::string name = m.name.empty() ? std::string("material") : m.name;
  const bool parallel = m.law == "parallel-bond";
  if (m.law != "mohr-coulomb" && !parallel && m.bond_friction_coefficient != 0.0)
    throw InputError(name + ": bond_friction_coefficient = " + format_number(m.bond_friction_coefficient) +
                     " is not allowed with law " + m.law +
                     ": it must be 0 unless the law is mohr-coulomb or parallel-bond.");
  if (!parallel && m.bond_radius_factor != 1.0)
    throw InputError(name + ": bond_radius_factor = " + format_number(m.bond_radius_factor) +
                     " is not allowed with law " + m.law + ": it must be 1 unless the law is parallel-bond.");
  if (!parallel && m.bond_moment_factor != 1.0)
    throw InputError(name + ": bond_moment_factor = " + format_number(m.bond_moment_factor) +
                     " is not allowed with law " + m.law + ": it must be 1 unless the law is parallel-bond.");
  if (!parallel && m.rolling_friction != 0.0)
    throw InputError(name + ": rolling_friction = " + format_number(m.rolling_friction) + " is not allowed with law " +
                     m.law + ": it must be 0 unless the law is parallel-bond (whose pairs keep a rotation state).");
  LawParameters parameters{{"youngs_modulus_Pa", m.bond_youngs_modulus},
                           {"stiffness_ratio", m.stiffness_ratio},
                           {"friction", m.friction},
                           {"damping_ratio", m.damping_ratio}};
  if (m.law != "frictional") {
    parameters["tensile_strength_Pa"] = m.bond_tensile_strength;
    parameters["shear_strength_Pa"] = m.bond_shear_strength;
  }
  if (m.law == "mohr-coulomb" || parallel) parameters["bond_friction_coefficient"] = m.bond_friction_coefficient;
  if (parallel) {
    parameters["bond_radius_factor"] = m.bond_radius_factor;
    parameters["bond_moment_factor"] = m.bond_moment_factor;
    parameters["rolling_friction"] = m.rolling_friction;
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
