#pragma once
// Values shared by the models tests: the paper's granite, the 17-inch cutter and the
// 8 m machine, built in code with the numbers of the shipped data files.

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "tbmdem/models/disc_cutter.hpp"
#include "tbmdem/models/machine.hpp"
#include "tbmdem/models/rock.hpp"
#include "tbmdem/models/units.hpp"

namespace tbmdem::models::testing {

inline Rock granite() {
  Rock r;
  r.name = "granite";
  r.ucs = units::from_MPa(147.3);
  r.bts = units::from_MPa(10.2);
  r.youngs_modulus = units::from_MPa(40000.0);
  r.poisson_ratio = 0.24;
  r.density = 2650.0;
  r.friction_coefficient = 0.879;
  return r;
}

inline DiscCutter cutter_17in() {
  DiscCutter c;
  c.name = "17-inch";
  c.diameter = units::from_mm(432.0);
  c.tip_width = units::from_mm(19.0);
  c.tip_fillet_radius = units::from_mm(3.0);
  c.flank_half_angle = units::from_deg(20.0);
  c.rated_load = units::from_kN(250.0);
  c.max_rim_speed = units::from_m_per_min(165.0);
  return c;
}

inline Machine machine_8m() {
  Machine m;
  m.name = "8 m";
  m.diameter = 8.0;
  m.installed_power = units::from_kW(3500.0);
  m.max_thrust = units::from_kN(21000.0);
  m.max_torque = units::from_kNm(9000.0);
  m.max_rotational_speed = units::from_rpm(7.0);
  m.friction_loss_factor = 1.2;
  m.energy_transfer_efficiency = 0.8;
  m.utilization = 0.4;
  return m;
}

/// The InputError message `f` throws, or "" (and a test failure) when it does not.
inline std::string input_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got another exception: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected InputError, nothing was thrown";
  return "";
}

/// True when `message` is one sentence: ends with '.', and has no line break.
inline bool one_sentence(const std::string& message) {
  return !message.empty() && message.back() == '.' && message.find('\n') == std::string::npos;
}

}  // namespace tbmdem::models::testing
