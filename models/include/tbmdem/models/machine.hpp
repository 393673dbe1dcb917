#pragma once
// Machine: a hard-rock TBM's cutterhead and its limits, the capacities sizing
// (tbm_sizing.hpp, paper eqs. 2–6) checks a design against. SI inside (speeds in
// rad/s); files use the keys of machine_fields() (diameter_m, max_rpm, ...).

#include <span>
#include <string>
#include <string_view>

#include "tbmdem/models/field_spec.hpp"

namespace tbmdem::models {

struct Machine {
  std::string name;                         ///< e.g. "8 m open gripper TBM"
  std::string source;                       ///< where the numbers come from (free text, may be empty)
  double diameter = 0.0;                    ///< D, bored diameter (gauge), m
  double installed_power = 0.0;             ///< cutterhead drive power, W
  double max_thrust = 0.0;                  ///< maximum thrust of the thrust cylinders, N
  double max_torque = 0.0;                  ///< maximum (rated) cutterhead torque, N·m
  double max_rotational_speed = 0.0;        ///< maximum cutterhead speed, rad/s (file key max_rpm)
  double friction_loss_factor = 0.0;        ///< f_L of eqs. 2 and 4, >= 1 (paper: usually 1.2)
  double energy_transfer_efficiency = 0.0;  ///< η of eq. 6: share of the drive power that breaks rock
  double utilization = 0.0;                 ///< share of calendar time spent boring, (0, 1]

  /// Throws InputError naming the field (with its unit), the value and the allowed
  /// range; the sentence starts with `context` (e.g. the file name).
  void validate(std::string_view context = "machine") const;
};

/// The numeric fields as files and messages name them, in file order.
std::span<const QuantityField<Machine>> machine_fields();
/// The text fields: name (required), source (optional).
std::span<const TextField<Machine>> machine_text_fields();

}  // namespace tbmdem::models
