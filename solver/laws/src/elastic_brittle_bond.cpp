#include "tbmdem/laws/elastic_brittle_bond.hpp"

#include "tbmdem/laws/law_factory.hpp"
#include "tbmdem/laws/law_parameters.hpp"

namespace tbmdem::dem {

void ElasticBrittleBond::validate(const std::string& prefix) const { law_rows::check_bond_fields(*this, prefix); }

void ElasticBrittleBond::describe(RunIdentity& id) const { law_rows::describe_bond_fields(*this, id); }

ContactLawPtr make_elastic_brittle_law(const ElasticBrittleBond& bond, const CoulombContact& contact,
                                       const NormalViscousDamping& damping) {
  return make_validated_law("elastic-brittle", ElasticBrittleKernel{bond, contact, damping});
}

const LawDescriptor& elastic_brittle_law() {
  static const LawDescriptor law{
      "elastic-brittle",
      "the paper's bond (eqs. 12–15): breaks in tension at σ_b or in shear at τ_b, then a Coulomb contact",
      true,
      {law_rows::bond_youngs_modulus(), law_rows::bond_stiffness_ratio(), law_rows::bond_tensile_strength(),
       law_rows::bond_shear_strength(), law_rows::contact_youngs_modulus(), law_rows::contact_stiffness_ratio(),
       law_rows::contact_friction(), law_rows::damping_ratio()},
      [](const LawParameters& p) {
        const ElasticBrittleBond bond{p.at("youngs_modulus_Pa"), p.at("stiffness_ratio"), p.at("tensile_strength_Pa"),
                                      p.at("shear_strength_Pa")};
        const CoulombContact contact{p.at("contact_youngs_modulus_Pa"), p.at("contact_stiffness_ratio"),
                                     p.at("friction")};
        return make_elastic_brittle_law(bond, contact, NormalViscousDamping{p.at("damping_ratio")});
      }};
  return law;
}

}  // namespace tbmdem::dem
