#pragma once
// Energy bookkeeping. State terms are measured at a step (the last step of each
// Simulation::run); flows are cumulative since the start. With leapfrog
// velocities, kinetic energy is ½m·v(n−½)·v(n+½): for linear springs this
// modified energy is conserved exactly by the central-difference scheme.

namespace tbmdem::dem {

struct EnergyBudget {
  // State at the measured step, J.
  double kinetic = 0.0;            ///< translational + rotational, spheres that move
  double elastic = 0.0;            ///< stored in bonds and contacts (sphere–sphere and sphere–boundary)
  double gravity_potential = 0.0;  ///< −Σ m g·x of free spheres
  // Cumulative flows, J.
  double damping_dissipated = 0.0;        ///< contact damping
  double friction_dissipated = 0.0;       ///< Coulomb slip
  double local_damping_dissipated = 0.0;  ///< Cundall local damping
  double bond_breakage = 0.0;             ///< elastic energy released when bonds broke
  double ejected_kinetic = 0.0;           ///< kinetic energy of spheres stopped when they left the domain
  double sleeping_kinetic = 0.0;          ///< kinetic energy of spheres stopped when they fell asleep
  double boundary_work = 0.0;             ///< work done by boundaries on the spheres
  double prescribed_work = 0.0;           ///< work done by velocity-prescribed spheres on the rest

  /// Mechanical energy in the spheres and pairs.
  double mechanical() const { return kinetic + elastic + gravity_potential; }
  double dissipated() const {
    return damping_dissipated + friction_dissipated + local_damping_dissipated + bond_breakage + ejected_kinetic +
           sleeping_kinetic;
  }
  /// Conserved total: mechanical + dissipated − work put in. Constant up to the integrator's error.
  double total() const { return mechanical() + dissipated() - boundary_work - prescribed_work; }
};

}  // namespace tbmdem::dem
