#include "tbmdem/laws/contact_laws.hpp"

#include <functional>
#include <memory>

#include "tbmdem/engine/contact_law_model.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

namespace {
/// The fields every bond has: E_c, k_t/k_n, σ_b, τ_b.
template <class Bond>
void validate_bond(const Bond& b, const std::string& prefix) {
  require_positive(prefix + "youngs_modulus (Pa)", b.youngs_modulus);
  require_in_range(prefix + "stiffness_ratio (k_t/k_n)", b.stiffness_ratio, 0.0, 1.0);
  require_positive(prefix + "tensile_strength (Pa)", b.tensile_strength);
  require_positive(prefix + "shear_strength (Pa)", b.shear_strength);
}
void validate_friction_coefficient(double friction_coefficient, const std::string& prefix) {
  require_in_range(prefix + "friction_coefficient (tan of the bond friction angle)", friction_coefficient, 0.0, 10.0);
}
}  // namespace

void ElasticBrittleBond::validate(const std::string& prefix) const { validate_bond(*this, prefix); }

void MohrCoulombBond::validate(const std::string& prefix) const {
  validate_bond(*this, prefix);
  validate_friction_coefficient(friction_coefficient, prefix);
}

void ParallelBond::validate(const std::string& prefix) const {
  validate_bond(*this, prefix);
  validate_friction_coefficient(friction_coefficient, prefix);
  require_in_range(prefix + "radius_factor (bond radius / r_min)", radius_factor, 0.1, 2.0);
  require_in_range(prefix + "moment_factor (share of the moments in the strength)", moment_factor, 0.0, 1.0);
}

void CoulombContact::validate(const std::string& prefix) const {
  require_positive(prefix + "youngs_modulus (Pa)", youngs_modulus);
  require_in_range(prefix + "stiffness_ratio (k_t/k_n)", stiffness_ratio, 0.0, 1.0);
  require_in_range(prefix + "friction", friction, 0.0, 100.0);
  require_in_range(prefix + "rolling_friction (rolling-resistance coefficient)", rolling_friction, 0.0, 1.0);
}

void NormalViscousDamping::validate(const std::string& prefix) const {
  require_in_range(prefix + "ratio (fraction of critical)", ratio, 0.0, 1.0);
}

namespace {

template <class Kernel>
ContactLawPtr make_validated(const std::string& name, const Kernel& kernel) {
  kernel.validate(name + ".");
  return std::make_shared<ContactLawModel<Kernel>>(name, kernel);
}

/// Reads parameters from a LawParameters table, refusing unknown and missing keys.
class ParameterReader {
 public:
  ParameterReader(const std::string& law, const LawParameters& p) : law_(law), p_(p) {}
  double get(const std::string& key) {
    used_.push_back(key);
    const auto it = p_.find(key);
    if (it == p_.end()) throw InputError("contact law " + law_ + " needs the parameter " + key + ", which is missing.");
    return it->second;
  }
  double get_or(const std::string& key, double fallback) {
    used_.push_back(key);
    const auto it = p_.find(key);
    return it == p_.end() ? fallback : it->second;
  }
  void finish() const {
    for (const auto& [key, value] : p_) {
      bool known = false;
      for (const auto& u : used_) known = known || u == key;
      if (!known)
        throw InputError("contact law " + law_ + " has no parameter " + key + " (value " + format_number(value) + ").");
    }
  }

 private:
  std::string law_;
  const LawParameters& p_;
  std::vector<std::string> used_;
};

CoulombContact read_contact(ParameterReader& r, double youngs_modulus, double ratio) {
  return {r.get_or("contact_youngs_modulus_Pa", youngs_modulus), r.get_or("contact_stiffness_ratio", ratio),
          r.get("friction")};
}

using Factory = std::function<ContactLawPtr(const LawParameters&)>;

const std::map<std::string, Factory>& registry() {
  static const std::map<std::string, Factory> laws = {
      {"elastic-brittle",
       [](const LawParameters& p) {
         ParameterReader r("elastic-brittle", p);
         ElasticBrittleBond bond{r.get("youngs_modulus_Pa"), r.get("stiffness_ratio"), r.get("tensile_strength_Pa"),
                                 r.get("shear_strength_Pa")};
         const CoulombContact contact = read_contact(r, bond.youngs_modulus, bond.stiffness_ratio);
         const NormalViscousDamping damping{r.get_or("damping_ratio", 0.0)};
         r.finish();
         return make_elastic_brittle_law(bond, contact, damping);
       }},
      {"mohr-coulomb",
       [](const LawParameters& p) {
         ParameterReader r("mohr-coulomb", p);
         MohrCoulombBond bond{r.get("youngs_modulus_Pa"), r.get("stiffness_ratio"), r.get("tensile_strength_Pa"),
                              r.get("shear_strength_Pa"), r.get("bond_friction_coefficient")};
         const CoulombContact contact = read_contact(r, bond.youngs_modulus, bond.stiffness_ratio);
         const NormalViscousDamping damping{r.get_or("damping_ratio", 0.0)};
         r.finish();
         return make_validated("mohr-coulomb", MohrCoulombKernel{bond, contact, damping});
       }},
      {"parallel-bond",
       [](const LawParameters& p) {
         ParameterReader r("parallel-bond", p);
         ParallelBond bond{r.get("youngs_modulus_Pa"),
                           r.get("stiffness_ratio"),
                           r.get("tensile_strength_Pa"),
                           r.get("shear_strength_Pa"),
                           r.get_or("bond_friction_coefficient", 0.0),
                           r.get_or("bond_radius_factor", 1.0),
                           r.get_or("bond_moment_factor", 1.0)};
         CoulombContact contact = read_contact(r, bond.youngs_modulus, bond.stiffness_ratio);
         contact.rolling_friction = r.get_or("rolling_friction", 0.0);  // its pairs keep a rotation state
         const NormalViscousDamping damping{r.get_or("damping_ratio", 0.0)};
         r.finish();
         if (contact.rolling_friction > 0.0)
           return make_validated("parallel-bond", RollingParallelBondKernel{bond, contact, damping});
         return make_validated("parallel-bond", ParallelBondKernel{bond, contact, damping});
       }},
      {"frictional",
       [](const LawParameters& p) {
         ParameterReader r("frictional", p);
         const CoulombContact contact{r.get("youngs_modulus_Pa"), r.get("stiffness_ratio"), r.get("friction")};
         const NormalViscousDamping damping{r.get_or("damping_ratio", 0.0)};
         r.finish();
         return make_frictional_contact_law(contact, damping);
       }},
  };
  return laws;
}

}  // namespace

ContactLawPtr make_elastic_brittle_law(const ElasticBrittleBond& bond, const CoulombContact& contact,
                                       const NormalViscousDamping& damping) {
  return make_validated("elastic-brittle", ElasticBrittleKernel{bond, contact, damping});
}

ContactLawPtr make_frictional_contact_law(const CoulombContact& contact, const NormalViscousDamping& damping) {
  return make_validated("frictional", FrictionalContactKernel{NoBond{}, contact, damping});
}

ContactLawPtr make_contact_law(const std::string& name, const LawParameters& parameters) {
  const auto& laws = registry();
  const auto it = laws.find(name);
  if (it == laws.end()) {
    std::string known;
    for (const auto& [n, f] : laws) known += (known.empty() ? "" : ", ") + n;
    throw InputError("contact law " + name + " is unknown: it must be one of " + known + ".");
  }
  return it->second(parameters);
}

std::vector<std::string> contact_law_names() {
  std::vector<std::string> names;
  for (const auto& [n, f] : registry()) names.push_back(n);
  return names;
}

}  // namespace tbmdem::dem
