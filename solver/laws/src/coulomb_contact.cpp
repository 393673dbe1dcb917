#include "tbmdem/laws/coulomb_contact.hpp"

#include "tbmdem/laws/law_parameters.hpp"

namespace tbmdem::dem {

void CoulombContact::validate(const std::string& prefix) const {
  law_rows::contact_youngs_modulus().check(prefix, youngs_modulus);
  law_rows::contact_stiffness_ratio().check(prefix, stiffness_ratio);
  law_rows::contact_friction().check(prefix, friction);
  law_rows::rolling_friction().check(prefix, rolling_friction);
}

void CoulombContact::describe(RunIdentity& id) const {
  id.add("contact_youngs_modulus_Pa", youngs_modulus);
  id.add("contact_stiffness_ratio", stiffness_ratio);
  id.add("friction", friction);
  id.add("rolling_friction", rolling_friction);
}

}  // namespace tbmdem::dem
