#include "tbmdem/engine/particles.hpp"

#include <string>

#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

void validate_sphere(const SphereSpec& s, std::size_t index) {
  const std::string prefix = "sphere " + std::to_string(index) + " ";
  for (int k = 0; k < 3; ++k) {
    require_finite(prefix + "position[" + std::to_string(k) + "] (m)", s.position[k]);
    require_finite(prefix + "velocity[" + std::to_string(k) + "] (m/s)", s.velocity[k]);
    require_finite(prefix + "spin[" + std::to_string(k) + "] (rad/s)", s.spin[k]);
  }
  require_positive(prefix + "radius (m)", s.radius);
  require_positive(prefix + "density (kg/m3)", s.density);
}

namespace {
template <class V>
void permute_one(V& v, const std::vector<std::uint32_t>& order) {
  V out(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v.swap(out);
}
template <class F>
void for_each_array(ParticleArrays& p, F&& f) {
  for (auto* v :
       {&p.x,  &p.y,  &p.z,  &p.vx, &p.vy,     &p.vz,   &p.wx,       &p.wy,          &p.wz,    &p.fx,    &p.fy,
        &p.fz, &p.tx, &p.ty, &p.tz, &p.radius, &p.mass, &p.inv_mass, &p.inv_inertia, &p.x_ref, &p.y_ref, &p.z_ref})
    f(*v);
  f(p.id);
  f(p.motion);
  f(p.asleep);
  f(p.calm);
}
}  // namespace

void ParticleArrays::resize(std::size_t n) {
  for_each_array(*this, [n](auto& v) { v.resize(n); });
}

void ParticleArrays::permute(const std::vector<std::uint32_t>& order) {
  for_each_array(*this, [&order](auto& v) { permute_one(v, order); });
}

std::size_t ParticleArrays::bytes() const {
  std::size_t total = 0;
  for_each_array(const_cast<ParticleArrays&>(*this), [&total](auto& v) { total += v.capacity() * sizeof(v[0]); });
  return total;
}

}  // namespace tbmdem::dem
