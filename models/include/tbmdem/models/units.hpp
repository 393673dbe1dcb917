#pragma once
// Unit conversions at the library's edges (DESIGN.md "Frame and units"): SI inside,
// files and reports in the engineering units named in their keys. from_X(x) turns a
// value in X into SI, to_X(v) turns SI into X. Decimal factors are applied as a
// product or quotient by an exact integer (never by an inexact 1e-3), so
// to_mm(from_mm(432)) == 432 exactly.

#include <numbers>

namespace tbmdem::models::units {

inline constexpr double kPi = std::numbers::pi;

inline constexpr double kPascalsPerMegapascal = 1e6;
inline constexpr double kNewtonsPerKilonewton = 1e3;
inline constexpr double kMillimetresPerMetre = 1e3;
inline constexpr double kWattsPerKilowatt = 1e3;
inline constexpr double kJoulesPerKilowattHour = 3.6e6;  ///< 1 kWh = 1000 W · 3600 s
inline constexpr double kSecondsPerMinute = 60.0;
inline constexpr double kSecondsPerHour = 3600.0;
inline constexpr double kHoursPerDay = 24.0;
inline constexpr double kRadiansPerDegree = kPi / 180.0;

// Stress and pressure.
constexpr double from_MPa(double MPa) { return MPa * kPascalsPerMegapascal; }
constexpr double to_MPa(double Pa) { return Pa / kPascalsPerMegapascal; }
// Force.
constexpr double from_kN(double kN) { return kN * kNewtonsPerKilonewton; }
constexpr double to_kN(double N) { return N / kNewtonsPerKilonewton; }
// Moment and torque: kN·m <-> N·m.
constexpr double from_kNm(double kNm) { return kNm * kNewtonsPerKilonewton; }
constexpr double to_kNm(double Nm) { return Nm / kNewtonsPerKilonewton; }
// Length.
constexpr double from_mm(double mm) { return mm / kMillimetresPerMetre; }
constexpr double to_mm(double m) { return m * kMillimetresPerMetre; }
// Power.
constexpr double from_kW(double kW) { return kW * kWattsPerKilowatt; }
constexpr double to_kW(double W) { return W / kWattsPerKilowatt; }
// Energy per volume (specific energy): kWh/m³ <-> J/m³ (eq. 1 reports kWh/m³).
constexpr double from_kWh_per_m3(double kWh_m3) { return kWh_m3 * kJoulesPerKilowattHour; }
constexpr double to_kWh_per_m3(double J_m3) { return J_m3 / kJoulesPerKilowattHour; }
// Speed: m/min and m/h <-> m/s.
constexpr double from_m_per_min(double m_min) { return m_min / kSecondsPerMinute; }
constexpr double to_m_per_min(double m_s) { return m_s * kSecondsPerMinute; }
constexpr double from_m_per_h(double m_h) { return m_h / kSecondsPerHour; }
constexpr double to_m_per_h(double m_s) { return m_s * kSecondsPerHour; }
// Rotational speed: revolutions per minute <-> rad/s.
constexpr double from_rpm(double rpm) { return rpm * 2.0 * kPi / kSecondsPerMinute; }
constexpr double to_rpm(double rad_s) { return rad_s * kSecondsPerMinute / (2.0 * kPi); }
// Dimensionless and SI-keyed values (poisson_ratio, density_kg_m3, diameter_m).
constexpr double identity(double value) { return value; }
// Angle.
constexpr double from_deg(double deg) { return deg * kRadiansPerDegree; }
constexpr double to_deg(double rad) { return rad / kRadiansPerDegree; }

}  // namespace tbmdem::models::units
