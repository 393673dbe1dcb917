#include "tbmdem/dem/pair_list.hpp"

namespace tbmdem::dem {

void PairList::resize(std::size_t n) {
  resize_state(n);
  resize_results(n);
}

void PairList::resize_state(std::size_t n) {
  i.resize(n);
  j.resize(n);
  bonded.resize(n);
  fresh.resize(n);
  rest_length.resize(n);
  utx.resize(n);
  uty.resize(n);
  utz.resize(n);
}

void PairList::resize_results(std::size_t n) {
  broke.assign(n, 0);
  stiffness.resize(n);
  damping.resize(n);
  for (auto* v : {&fx, &fy, &fz, &sx, &sy, &sz}) v->assign(n + 1, 0.0);
}

void PairList::take_results(PairList& other) {
  broke.swap(other.broke);
  stiffness.swap(other.stiffness);
  damping.swap(other.damping);
  fx.swap(other.fx);
  fy.swap(other.fy);
  fz.swap(other.fz);
  sx.swap(other.sx);
  sy.swap(other.sy);
  sz.swap(other.sz);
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
