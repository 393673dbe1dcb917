#include "tbmdem/laws/frictional_contact.hpp"

#include "tbmdem/laws/law_factory.hpp"
#include "tbmdem/laws/law_parameters.hpp"

namespace tbmdem::dem {

ContactLawPtr make_frictional_contact_law(const CoulombContact& contact, const NormalViscousDamping& damping) {
  return make_validated_law("frictional", FrictionalContactKernel{NoBond{}, contact, damping});
}

const LawDescriptor& frictional_law() {
  static const LawDescriptor law{
      "frictional",
      "unbonded Coulomb contacts only (eqs. 16–17): walls, platens, the cutter, sand",
      false,
      {[] {
         LawParameterSpec s = law_rows::bond_youngs_modulus();
         s.meaning = "contact modulus E_c: k_n = E_c·A/(r_i + r_j)";
         return s;
       }(),
       law_rows::bond_stiffness_ratio(), law_rows::contact_friction(), law_rows::damping_ratio()},
      [](const LawParameters& p) {
        const CoulombContact contact{p.at("youngs_modulus_Pa"), p.at("stiffness_ratio"), p.at("friction")};
        return make_frictional_contact_law(contact, NormalViscousDamping{p.at("damping_ratio")});
      }};
  return law;
}

}  // namespace tbmdem::dem
