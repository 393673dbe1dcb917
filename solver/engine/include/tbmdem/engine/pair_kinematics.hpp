#pragma once
// What a contact law sees of one pair at one step, and what it answers.
// Sphere–sphere and sphere–boundary pairs use the same two structs, so every law
// serves both (STYLE.md, LAMMPS granular).

#include <cstdint>

namespace tbmdem::dem {

inline constexpr double kPi = 3.14159265358979323846;

/// Geometry and kinematics of a pair (i, j) at step n; j may be a boundary.
struct PairInput {
  double nx, ny, nz;      ///< unit normal from i's centre towards j (or the boundary surface)
  double distance;        ///< d, m: centre–centre, or centre–surface for a boundary
  double radius_sum;      ///< r_i + r_j (r_i for a boundary), m: reference length of an unbonded contact
  double contact_radius;  ///< r_min (r_i for a boundary), m: contact area A = π r² (DESIGN.md)
  double rvx, rvy, rvz;   ///< velocity of j's surface relative to i's at the contact point, m/s
  double mass_eff;        ///< m_i m_j / (m_i + m_j) (m_i for a boundary), kg
  double rwx, rwy, rwz;  ///< spin of j relative to i, ω_j − ω_i, rad/s (0 for a boundary); moment-carrying bonds only
};

/// A law's answer for a pair at step n.
struct PairResponse {
  double fx, fy, fz;      ///< total force on i, N (j receives −F)
  double ftx, fty, ftz;   ///< its tangential part, N (for the torques)
  std::uint8_t broke;     ///< BreakMode: the bond reached its strength this step
  double damping_power;   ///< W, ≥ 0: power dissipated by contact damping
  double slip_energy;     ///< J, ≥ 0: energy dissipated by Coulomb slip this step
  double elastic_energy;  ///< J: energy stored in the pair (only when asked for)
  double mx, my, mz;      ///< moment of a moment-carrying bond on i, N·m (j receives −M); 0 otherwise
};

/// What a law derives once per pair from its radii, masses and bond state: set
/// when the pair enters the list, bonds or breaks — not every step.
struct PairConstants {
  double normal_stiffness;     ///< k_n, N/m
  double damping_coefficient;  ///< c = c_n·2·√(m_eff·k_n), N·s/m
};

/// Normal and tangential stiffness of a pair, N/m, and the rotational stiffness of
/// a moment-carrying bond against bending and twisting, N·m/rad (0 for others).
struct PairStiffness {
  double normal;
  double tangential;
  double bending = 0.0;
  double twisting = 0.0;
};

}  // namespace tbmdem::dem
