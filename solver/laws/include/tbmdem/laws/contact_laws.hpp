#pragma once
// Built-in contact laws by name. Each law is one kernel (contact_kernel.hpp) and
// one line in the registry (contact_laws.cpp); the step loop never names a law.

#include <map>
#include <string>
#include <vector>

#include "tbmdem/engine/contact_law.hpp"
#include "tbmdem/laws/contact_kernel.hpp"

namespace tbmdem::dem {

/// The paper's law (eqs. 12–17) with contact damping. Validated on construction.
ContactLawPtr make_elastic_brittle_law(const ElasticBrittleBond& bond, const CoulombContact& contact,
                                       const NormalViscousDamping& damping);
/// Unbonded frictional contact (walls, platens, the cutter, granular beds).
ContactLawPtr make_frictional_contact_law(const CoulombContact& contact, const NormalViscousDamping& damping);

/// Law parameters by SI-suffixed key, e.g. {"youngs_modulus_Pa", 5e10}.
using LawParameters = std::map<std::string, double>;
/// Builds a registered law; throws InputError for an unknown name or a missing,
/// unknown or out-of-range parameter.
ContactLawPtr make_contact_law(const std::string& name, const LawParameters& parameters);
/// Registered names.
std::vector<std::string> contact_law_names();

}  // namespace tbmdem::dem
