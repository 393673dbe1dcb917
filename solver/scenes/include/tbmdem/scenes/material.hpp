#pragma once
// From a material file (models::DemMaterial) to the engine: its contact law from
// the registry, how its spheres are made, and its lab-test damping.

#include "tbmdem/engine/contact_law.hpp"
#include "tbmdem/models/dem_material.hpp"
#include "tbmdem/scenes/platen_loading.hpp"
#include "tbmdem/scenes/specimen.hpp"

namespace tbmdem::dem {

/// The registered law the material names, with its micro-parameters.
ContactLawPtr make_contact_law(const models::DemMaterial& material);
/// Radii, porosity, bond range and density.
SphereAssembly make_sphere_assembly(const models::DemMaterial& material);
/// Law + assembly + the local damping of quasi-static tests.
LabMaterial make_lab_material(const models::DemMaterial& material);

}  // namespace tbmdem::dem
