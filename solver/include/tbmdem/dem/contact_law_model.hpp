#pragma once
// Turns an inlined kernel (contact_kernel.hpp) into a ContactLaw: the pair loop
// lives here once, vectorized, for every law.

#include <string>
#include <utility>

#include "tbmdem/dem/contact_law.hpp"
#include "tbmdem/dem/pair_geometry.hpp"
#include "tbmdem/dem/pair_list.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

template <class Kernel>
class ContactLawModel final : public ContactLaw {
 public:
  ContactLawModel(std::string name, Kernel kernel) : name_(std::move(name)), kernel_(std::move(kernel)) {}

  std::string name() const override { return name_; }
  void validate(const std::string& prefix) const override { kernel_.validate(prefix); }
  bool can_bond() const override { return Kernel::kCanBond; }
  PairStiffness stiffness(double r, double length, bool bonded) const override {
    return kernel_.stiffness(r, length, bonded);
  }
  double damping_ratio() const override { return kernel_.damping.ratio; }
  const Kernel& kernel() const { return kernel_; }

  PassSums particle_pairs(const ParticleArrays& particles, PairList& pairs, std::size_t begin, std::size_t end,
                          const StepContext& context) const override {
    return context.measure_energy ? pass<true>(particles, pairs, begin, end, context.dt)
                                  : pass<false>(particles, pairs, begin, end, context.dt);
  }

  PairResponse respond(const PairInput& in, bool bonded, double rest_length, double ut[3],
                       double dt) const override {
    PairResponse r;
    kernel_.template respond<true>(in, bonded ? 1 : 0, rest_length, ut[0], ut[1], ut[2], dt, r);
    return r;
  }

 private:
  template <bool Energy>
  PassSums pass(const ParticleArrays& particles, PairList& pairs, std::size_t begin, std::size_t end,
                double dt) const {
    const ParticleView pv(particles);
    const std::uint32_t* __restrict I = pairs.i.data();
    const std::uint32_t* __restrict J = pairs.j.data();
    const std::uint8_t* __restrict bonded = pairs.bonded.data();
    const double* __restrict rest = pairs.rest_length.data();
    double* __restrict ux = pairs.utx.data();
    double* __restrict uy = pairs.uty.data();
    double* __restrict uz = pairs.utz.data();
    double* __restrict fx = pairs.fx.data();
    double* __restrict fy = pairs.fy.data();
    double* __restrict fz = pairs.fz.data();
    double* __restrict sx = pairs.sx.data();
    double* __restrict sy = pairs.sy.data();
    double* __restrict sz = pairs.sz.data();
    std::uint8_t* __restrict broke = pairs.broke.data();
    const Kernel kernel = kernel_;

    double damping = 0.0, slip = 0.0, elastic = 0.0;
    std::uint32_t breaks = 0, interacting = 0;
#pragma omp simd reduction(+ : damping, slip, elastic, breaks, interacting)
    for (std::size_t p = begin; p < end; ++p) {
      const PairInput in = sphere_pair_input(pv, I[p], J[p]);
      double u0 = ux[p], u1 = uy[p], u2 = uz[p];
      PairResponse r;
      kernel.template respond<Energy>(in, bonded[p], rest[p], u0, u1, u2, dt, r);
      ux[p] = u0;
      uy[p] = u1;
      uz[p] = u2;
      fx[p] = r.fx;
      fy[p] = r.fy;
      fz[p] = r.fz;
      // torque on i = a_i n × F_t = r_i·S, on j = r_j·S, with S = d/(r_i+r_j)·(n × F_t)
      const double lever = in.distance / in.radius_sum;
      sx[p] = lever * (in.ny * r.ftz - in.nz * r.fty);
      sy[p] = lever * (in.nz * r.ftx - in.nx * r.ftz);
      sz[p] = lever * (in.nx * r.fty - in.ny * r.ftx);
      broke[p] = r.broke;
      damping += r.damping_power * dt;
      slip += r.slip_energy;
      elastic += r.elastic_energy;
      breaks += r.broke != 0 ? 1u : 0u;
      interacting += (bonded[p] != 0 || in.distance < in.radius_sum) ? 1u : 0u;
    }
    PassSums sums;
    sums.damping_energy = damping;
    sums.slip_energy = slip;
    sums.elastic_energy = elastic;
    sums.breaks = breaks;
    sums.interacting = interacting;
    return sums;
  }

  std::string name_;
  Kernel kernel_;
};

}  // namespace tbmdem::dem
