#include "tbmdem/engine/contact_law.hpp"

#include "tbmdem/engine/pair_geometry.hpp"
#include "tbmdem/engine/pair_list.hpp"

namespace tbmdem::dem {

bool ContactLaw::install_bond(const ParticleArrays&, PairList&, std::size_t) const { return true; }

void ContactLaw::swap_sides(PairList&, std::size_t) const {}

double ContactLaw::release_bond(const ParticleArrays& particles, PairList& pr, std::size_t q) const {
  const PairInput in = sphere_pair_input(ParticleView(particles), pr.i[q], pr.j[q]);
  // Energy released: the bond's stored energy less what the new contact keeps.
  double ut_bond[3] = {pr.utx[q], pr.uty[q], pr.utz[q]};
  double ut_contact[3] = {pr.utx[q], pr.uty[q], pr.utz[q]};
  double rotation[4] = {0.0, 0.0, 0.0, 0.0};
  if (pr.rotational)
    rotation[0] = pr.twist[q], rotation[1] = pr.bendx[q], rotation[2] = pr.bendy[q], rotation[3] = pr.bendz[q];
  double no_rotation[4] = {0.0, 0.0, 0.0, 0.0};
  const double e_bond = respond(in, true, pr.rest_length[q], ut_bond, rotation, 0.0).elastic_energy;
  const double e_contact = respond(in, false, 0.0, ut_contact, no_rotation, 0.0).elastic_energy;
  pr.utx[q] = ut_contact[0];
  pr.uty[q] = ut_contact[1];
  pr.utz[q] = ut_contact[2];
  if (pr.rotational) pr.twist[q] = pr.bendx[q] = pr.bendy[q] = pr.bendz[q] = 0.0;  // a contact carries no moment
  pr.bonded[q] = 0;
  update_constants(particles, pr, q, q + 1);
  return e_bond - e_contact;
}

std::vector<DamageCount> ContactLaw::damage_counts(const PairList&) const { return {}; }

double ContactLaw::pair_damage(const PairList& pairs, std::size_t q) const { return pairs.bonded[q] == kBonded ? 0.0 : -1.0; }

}  // namespace tbmdem::dem
