#include "tbmdem/laws/parallel_bond.hpp"

#include "tbmdem/laws/law_factory.hpp"
#include "tbmdem/laws/law_parameters.hpp"

namespace tbmdem::dem {

namespace {
/// tan φ_b: 0 unless given; a calibration keeps its start, which must lie in [0.05, 5].
LawParameterSpec bond_friction_row() {
  LawParameterSpec s = law_rows::bond_friction_coefficient(0.0);
  s.calibration = CalibrationRange{0.05, 5.0, false};
  return s;
}
/// λ: bond radius λ·r_min, in [0.1, 2], 1 unless given; fitted over its whole range.
LawParameterSpec radius_factor_row() {
  return law_rows::own_row("bond_radius_factor", "1", "bond radius over the smaller sphere's radius λ",
                           "radius_factor (bond radius / r_min)", 0.1, 2.0, 1.0, {0.1, 2.0, true});
}
/// β: share of the moments' stresses in the strength, in [0, 1], 1 unless given; fitted
/// from kLowestBondMomentFactor.
LawParameterSpec moment_factor_row() {
  return law_rows::own_row("bond_moment_factor", "1", "share of the bond moments in the bond strength β",
                           "moment_factor (share of the moments in the strength)", 0.0, 1.0, 1.0,
                           {kLowestBondMomentFactor, 1.0, true});
}
}  // namespace

void ParallelBond::validate(const std::string& prefix) const {
  law_rows::check_bond_fields(*this, prefix);
  bond_friction_row().check(prefix, friction_coefficient);
  radius_factor_row().check(prefix, radius_factor);
  moment_factor_row().check(prefix, moment_factor);
}

void ParallelBond::describe(RunIdentity& id) const {
  law_rows::describe_bond_fields(*this, id);
  id.add("bond_friction_coefficient", friction_coefficient);
  id.add("bond_radius_factor", radius_factor);
  id.add("bond_moment_factor", moment_factor);
}

const LawDescriptor& parallel_bond_law() {
  static const LawDescriptor law{
      "parallel-bond",
      "a moment-carrying bond of radius λ·r_min (Potyondy & Cundall 2004), then Coulomb contacts, rolling "
      "resistance optional",
      true,
      {law_rows::bond_youngs_modulus(), law_rows::bond_stiffness_ratio(), law_rows::bond_tensile_strength(),
       law_rows::bond_shear_strength(), bond_friction_row(), radius_factor_row(), moment_factor_row(),
       law_rows::contact_youngs_modulus(), law_rows::contact_stiffness_ratio(), law_rows::contact_friction(),
       law_rows::rolling_friction(), law_rows::damping_ratio()},
      [](const LawParameters& p) {
        const ParallelBond bond{p.at("youngs_modulus_Pa"),         p.at("stiffness_ratio"),
                                p.at("tensile_strength_Pa"),       p.at("shear_strength_Pa"),
                                p.at("bond_friction_coefficient"), p.at("bond_radius_factor"),
                                p.at("bond_moment_factor")};
        CoulombContact contact{p.at("contact_youngs_modulus_Pa"), p.at("contact_stiffness_ratio"), p.at("friction")};
        contact.rolling_friction = p.at("rolling_friction");  // its pairs keep a rotation state
        const NormalViscousDamping damping{p.at("damping_ratio")};
        if (contact.rolling_friction > 0.0)
          return make_validated_law("parallel-bond", RollingParallelBondKernel{bond, contact, damping});
        return make_validated_law("parallel-bond", ParallelBondKernel{bond, contact, damping});
      }};
  return law;
}

}  // namespace tbmdem::dem
