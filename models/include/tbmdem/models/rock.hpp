#pragma once
// Rock: the laboratory properties the design starts from (paper Table 1). SI
// inside; files use the keys of rock_fields() (ucs_MPa, bts_MPa, ...).
// Invariants after validate(): every field in its range and 0 < BTS < UCS.

#include <span>
#include <string>
#include <string_view>

#include "tbmdem/models/field_spec.hpp"

namespace tbmdem::models {

struct Rock {
  std::string name;                   ///< e.g. "granite"
  std::string source;                 ///< where the numbers come from (free text, may be empty)
  double ucs = 0.0;                   ///< σc, uniaxial compressive strength, Pa
  double bts = 0.0;                   ///< σt, Brazilian (indirect) tensile strength, Pa
  double youngs_modulus = 0.0;        ///< E, Pa
  double poisson_ratio = 0.0;         ///< ν, in (0, 0.5)
  double density = 0.0;               ///< ρ, kg/m³
  double friction_coefficient = 0.0;  ///< μ, Coulomb friction coefficient (Table 1), dimensionless

  /// Throws InputError naming the field (with its unit), the value and the allowed
  /// range; the sentence starts with `context` (e.g. the file name).
  void validate(std::string_view context = "rock") const;
};

/// The numeric fields as files and messages name them, in file order.
std::span<const QuantityField<Rock>> rock_fields();
/// The text fields: name (required), source (optional).
std::span<const TextField<Rock>> rock_text_fields();

}  // namespace tbmdem::models
