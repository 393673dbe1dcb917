#include "tbmdem/models/machine.hpp"

#include <array>

#include "tbmdem/models/units.hpp"

namespace tbmdem::models {

namespace {
// Ranges cover hard-rock TBMs from 1 m micro-TBMs to the largest 20 m heads, with
// margin, and catch a wrong unit (power in W, thrust in N, torque in N·m). Closed
// lower bounds above zero keep every sizing result finite.
const std::array<QuantityField<Machine>, 8> kMachineFields{{
    {"diameter_m", "bored diameter", &Machine::diameter, units::identity, units::identity, 1.0, 20.0, true, true},
    {"installed_power_kW", "installed cutterhead power", &Machine::installed_power, units::from_kW, units::to_kW, 10.0,
     50000.0, true, true},
    {"max_thrust_kN", "maximum thrust", &Machine::max_thrust, units::from_kN, units::to_kN, 100.0, 500000.0, true,
     true},
    {"max_torque_kNm", "maximum cutterhead torque", &Machine::max_torque, units::from_kNm, units::to_kNm, 10.0,
     500000.0, true, true},
    {"max_rpm", "maximum cutterhead speed in revolutions per minute", &Machine::max_rotational_speed, units::from_rpm,
     units::to_rpm, 0.1, 30.0, true, true},
    {"friction_loss_factor", "friction loss factor f_L", &Machine::friction_loss_factor, units::identity,
     units::identity, 1.0, 3.0, true, true},
    {"energy_transfer_efficiency", "energy transfer efficiency eta", &Machine::energy_transfer_efficiency,
     units::identity, units::identity, 0.01, 1.0, true, true},
    {"utilization", "utilization (share of time boring)", &Machine::utilization, units::identity, units::identity, 0.01,
     1.0, true, true},
}};

const std::array<TextField<Machine>, 2> kMachineTextFields{{
    {"name", "the machine's name", &Machine::name, true},
    {"source", "where the values come from", &Machine::source, false},
}};
}  // namespace

std::span<const QuantityField<Machine>> machine_fields() { return kMachineFields; }
std::span<const TextField<Machine>> machine_text_fields() { return kMachineTextFields; }

void Machine::validate(std::string_view context) const { check_fields<Machine>(*this, kMachineFields, context); }

}  // namespace tbmdem::models
