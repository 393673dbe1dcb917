#include "tbmdem/calibration/calibration_targets.hpp"

#include <cmath>

#include "tbmdem/models/validation.hpp"

namespace tbmdem::calibration {

const std::array<std::string, kPropertyCount>& property_keys() {
  static const std::array<std::string, kPropertyCount> keys{"ucs_MPa", "bts_MPa", "youngs_modulus_GPa",
                                                            "poisson_ratio"};
  return keys;
}

double in_key_unit(const dem::LabProperties& p, Property property) {
  switch (property) {
    case Property::Ucs:
      return p.ucs / 1e6;
    case Property::Bts:
      return p.bts / 1e6;
    case Property::YoungsModulus:
      return p.youngs_modulus / 1e9;
    case Property::PoissonRatio:
      return p.poisson_ratio;
  }
  return 0.0;
}

std::array<double, kPropertyCount> in_key_units(const dem::LabProperties& p) {
  std::array<double, kPropertyCount> v{};
  for (int i = 0; i < kPropertyCount; ++i) v[i] = in_key_unit(p, Property(i));
  return v;
}

void CalibrationTargets::validate() const {
  const auto t = in_key_units(target);
  require_in_range("target ucs_MPa", t[0], 0.0, 1e4, false);
  require_in_range("target bts_MPa", t[1], 0.0, 1e3, false);
  require_in_range("target youngs_modulus_GPa", t[2], 0.0, 1e4, false);
  require_in_range("target poisson_ratio", t[3], 0.0, 0.5, false, false);
  if (!(target.bts < target.ucs))
    throw InputError("target bts_MPa = " + format_number(t[1]) +
                     " is not allowed: it must be less than the target ucs_MPa = " + format_number(t[0]) + ".");
  double total = 0.0;
  for (int i = 0; i < kPropertyCount; ++i) {
    require_in_range("weight of " + property_keys()[i], weights[i], 0.0, 1e3);
    total += weights[i];
  }
  if (!(total > 0.0)) throw InputError("weights = 0 for every property is not allowed: at least one must be > 0.");
  require_in_range("relative tolerance", relative_tolerance, 0.0, 1.0, false);
  require_in_range("Poisson's ratio tolerance", poisson_tolerance, 0.0, 0.5, false);
}

std::array<double, kPropertyCount> CalibrationTargets::relative_errors(const dem::LabProperties& achieved) const {
  const auto a = in_key_units(achieved), t = in_key_units(target);
  std::array<double, kPropertyCount> e{};
  for (int i = 0; i < kPropertyCount; ++i) e[i] = a[i] / t[i] - 1.0;
  return e;
}

std::array<double, kPropertyCount> CalibrationTargets::residuals(const dem::LabProperties& achieved) const {
  auto r = relative_errors(achieved);
  for (int i = 0; i < kPropertyCount; ++i) r[i] *= weights[i];
  return r;
}

bool CalibrationTargets::within_tolerance(const dem::LabProperties& achieved) const {
  const auto e = relative_errors(achieved);
  for (int i = 0; i < kPropertyCount; ++i) {
    if (weights[i] == 0.0) continue;
    const bool poisson = Property(i) == Property::PoissonRatio;
    const double error = poisson ? std::abs(achieved.poisson_ratio - target.poisson_ratio) : std::abs(e[i]);
    if (!(error <= (poisson ? poisson_tolerance : relative_tolerance))) return false;
  }
  return true;
}

CalibrationTargets targets_from_rock(const models::Rock& rock) {
  rock.validate(rock.name.empty() ? "rock" : rock.name);
  CalibrationTargets t;
  t.target.ucs = rock.ucs;
  t.target.bts = rock.bts;
  t.target.youngs_modulus = rock.youngs_modulus;
  t.target.poisson_ratio = rock.poisson_ratio;
  return t;
}

}  // namespace tbmdem::calibration
