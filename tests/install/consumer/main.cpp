// A program outside the tbmdem tree: two bonded spheres pulled apart until the
// bond breaks, through the installed headers and library only.
#include <cstdio>
#include <tbmdem/engine/simulation.hpp>
#include <tbmdem/laws/contact_laws.hpp>

int main() {
  using namespace tbmdem::dem;
  std::vector<SphereSpec> spheres(2);
  spheres[0].position = {0, 0, 0};
  spheres[1].position = {2e-3, 0, 0};
  for (auto& s : spheres) s.radius = 1e-3, s.density = 2650;
  spheres[0].motion = spheres[1].motion = Motion::Prescribed;
  spheres[0].velocity = {-0.01, 0, 0};
  spheres[1].velocity = {0.01, 0, 0};
  const auto law = make_elastic_brittle_law({50e9, 0.3, 10e6, 20e6}, {50e9, 0.3, 0.5}, {0.0});
  Simulation sim(spheres, law);
  sim.bond_pairs_within(1.01);
  for (int k = 0; k < 100000 && sim.bond_counts().broken() == 0; ++k) sim.run(1);
  if (sim.bond_counts().broken() != 1) return 1;
  std::printf("bond broke at step %llu\n", static_cast<unsigned long long>(sim.broken_bonds()[0].step));
  return 0;
}
