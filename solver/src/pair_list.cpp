#include "tbmdem/dem/pair_list.hpp"

namespace tbmdem::dem {

void PairList::resize(std::size_t n) {
  i.resize(n);
  j.resize(n);
  bonded.resize(n);
  fresh.resize(n);
  broke.assign(n, 0);
  rest_length.resize(n);
  utx.resize(n);
  uty.resize(n);
  utz.resize(n);
  stiffness.resize(n);
  damping.resize(n);
  for (auto* v : {&fx, &fy, &fz, &sx, &sy, &sz}) v->assign(n + 1, 0.0);
}

std::size_t PairList::bytes() const {
  std::size_t b = (i.capacity() + j.capacity() + slot.capacity()) * sizeof(std::uint32_t) +
                  bonded.capacity() + fresh.capacity() + broke.capacity();
  for (auto* v : {&rest_length, &utx, &uty, &utz, &stiffness, &damping, &fx, &fy, &fz, &sx, &sy, &sz}) b += v->capacity() * sizeof(double);
  return b;
}

void BoundaryPairList::resize(std::size_t n) {
  particle.resize(n);
  boundary.resize(n);
  for (auto* v : {&utx, &uty, &utz}) v->resize(n);
  for (auto* v : {&fx, &fy, &fz, &tx, &ty, &tz, &cx, &cy, &cz, &power}) v->assign(n, 0.0);
}

std::size_t BoundaryPairList::bytes() const {
  std::size_t b = particle.capacity() * 4 + boundary.capacity() * 2;
  for (auto* v : {&utx, &uty, &utz, &fx, &fy, &fz, &tx, &ty, &tz, &cx, &cy, &cz, &power})
    b += v->capacity() * sizeof(double);
  return b;
}

}  // namespace tbmdem::dem
