#include "tbmdem/models/rock.hpp"

#include <array>

#include "tbmdem/models/units.hpp"

namespace tbmdem::models {

namespace {
// Ranges are what any rock a TBM bores can have, wide enough for every real rock
// and narrow enough to catch a wrong unit (a UCS typed in Pa or in psi). Closed
// lower bounds above zero keep every model result finite (no underflow to 0).
const std::array<QuantityField<Rock>, 6> kRockFields{{
    {"ucs_MPa", "uniaxial compressive strength", &Rock::ucs, units::from_MPa, units::to_MPa, 1.0, 1000.0, true, true},
    {"bts_MPa", "Brazilian tensile strength", &Rock::bts, units::from_MPa, units::to_MPa, 0.1, 100.0, true, true},
    {"youngs_modulus_MPa", "Young's modulus", &Rock::youngs_modulus, units::from_MPa, units::to_MPa, 100.0, 300000.0,
     true, true},
    {"poisson_ratio", "Poisson's ratio", &Rock::poisson_ratio, units::identity, units::identity, 0.0, 0.5, false,
     false},
    {"density_kg_m3", "density", &Rock::density, units::identity, units::identity, 1000.0, 6000.0, true, true},
    {"friction_coefficient", "friction coefficient", &Rock::friction_coefficient, units::identity, units::identity, 0.0,
     2.0, true, true},
}};

const std::array<TextField<Rock>, 2> kRockTextFields{{
    {"name", "the rock's name", &Rock::name, true},
    {"source", "where the values come from", &Rock::source, false},
}};
}  // namespace

std::span<const QuantityField<Rock>> rock_fields() { return kRockFields; }
std::span<const TextField<Rock>> rock_text_fields() { return kRockTextFields; }

void Rock::validate(std::string_view context) const {
  check_fields<Rock>(*this, kRockFields, context);
  // A rock is far weaker in tension than in compression (UCS/BTS is about 5 to 30);
  // BTS >= UCS means the two were swapped or typed in different units.
  if (!(bts < ucs)) {
    rethrow_with_context(
        context,
        InputError("bts_MPa (Brazilian tensile strength) = " + format_number(units::to_MPa(bts)) +
                   " is not allowed: it must be less than ucs_MPa = " + format_number(units::to_MPa(ucs)) + "."));
  }
}

}  // namespace tbmdem::models
