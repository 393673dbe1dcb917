#include "tbmdem/laws/mohr_coulomb_bond.hpp"

#include "tbmdem/laws/law_factory.hpp"
#include "tbmdem/laws/law_parameters.hpp"

namespace tbmdem::dem {

namespace {
/// tan φ_b: required, and fitted by a calibration.
LawParameterSpec fitted_bond_friction() {
  LawParameterSpec s = law_rows::bond_friction_coefficient(std::nullopt);
  s.calibration = CalibrationRange{0.05, 5.0, true};
  return s;
}
}  // namespace

void MohrCoulombBond::validate(const std::string& prefix) const {
  law_rows::check_bond_fields(*this, prefix);
  law_rows::bond_friction_coefficient(std::nullopt).check(prefix, friction_coefficient);
}

void MohrCoulombBond::describe(RunIdentity& id) const {
  law_rows::describe_bond_fields(*this, id);
  id.add("bond_friction_coefficient", friction_coefficient);
}

const LawDescriptor& mohr_coulomb_law() {
  static const LawDescriptor law{
      "mohr-coulomb",
      "a bond whose shear strength grows with its compression, τ_b + tan φ_b·σ_c; tension as the paper's bond",
      true,
      {law_rows::bond_youngs_modulus(), law_rows::bond_stiffness_ratio(), law_rows::bond_tensile_strength(),
       law_rows::bond_shear_strength(), fitted_bond_friction(), law_rows::contact_youngs_modulus(),
       law_rows::contact_stiffness_ratio(), law_rows::contact_friction(), law_rows::damping_ratio()},
      [](const LawParameters& p) {
        const MohrCoulombBond bond{p.at("youngs_modulus_Pa"), p.at("stiffness_ratio"), p.at("tensile_strength_Pa"),
                                   p.at("shear_strength_Pa"), p.at("bond_friction_coefficient")};
        const CoulombContact contact{p.at("contact_youngs_modulus_Pa"), p.at("contact_stiffness_ratio"),
                                     p.at("friction")};
        return make_validated_law("mohr-coulomb",
                                  MohrCoulombKernel{bond, contact, NormalViscousDamping{p.at("damping_ratio")}});
      }};
  return law;
}

}  // namespace tbmdem::dem
