#pragma once
// How fast a DEM cut may run and still be quasi-static (docs/studies/2026-12-12-cut-shortcuts/README.md
// "Cutter speed").
//
// A bonded sphere breaks its bond after a stretch δ = σ_b·L/E_c = 2r·σ_b/E_c (k_n =
// E_c·A/L, L = 2r, R_n = σ_b·A) and answers a load within its contact period
// t_c = √(m/k_n) = r·√(8ρ/(3E_c)). A cutter at speed v moves v·t_c in that time, so
//   v·t_c / δ = √(2/3) · v / v*,   v* = σ_b / √(ρ·E_c),
// and the sphere radius drops out: v* is the particle speed at which a plane elastic
// wave in the bonded rock (c = √(E_c/ρ), σ = ρ·c·v) carries the bond strength. A cut
// with v/v* of order one breaks bonds faster than the rock around them can take up
// the load, and its forces grow with the speed; the cutting speed number v/v* says how
// far from quasi-static a cut is, at any resolution.

#include "tbmdem/models/dem_material.hpp"

namespace tbmdem::dem {

/// v* = σ_b / √(ρ·E_c), m/s (σ_b the bond tensile strength, ρ the sphere density, E_c
/// the bond modulus). Granite-initial: 33 MPa / √(2650 kg/m³ · 76.5 GPa) = 2.32 m/s.
double bond_strength_wave_speed(const models::DemMaterial& material);

/// The cutting speed number v / v* (dimensionless).
double cutting_speed_number(double speed, const models::DemMaterial& material);

/// The largest speed number taken as quasi-static for a cut: the coarse paper case (three
/// seeds at 5 … 0.625 m/s, two at 0.3125 m/s; docs/studies/2026-12-12-cut-shortcuts/README.md, "Cutter speed")
/// lost 25 % of its pass work and ~40 % of its relieved F_N from 2.16 to 1.08 v*, and from
/// 0.27 to 0.135 v* only 4 % of its work and 5 % of F_N (seeds 1–2; F_R still lost 15 %
/// and the unrelieved F_N 20 %, so the bound is provisional). The virtual laboratory is stricter: UCS rises 5 % between
/// 0.047 and 0.093 v* of platen closing speed (docs/studies/2026-12-12-fidelity/README.md), where the whole specimen
/// must equilibrate. Nor is 0.27 v* quasi-static on every scene: on stability_cut_tests' small scene (0.67 sphere
/// diameters deep) a cutter 100× slower reads F_N and F_R a third lower over three packings
/// (docs/studies/2026-12-12-fidelity/README.md "A slower cutter"), so forces cut at this bound probably read high.
inline constexpr double kQuasiStaticSpeedNumber = 0.27;

}  // namespace tbmdem::dem
