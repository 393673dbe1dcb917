#include "tbmdem/engine/pair_list.hpp"

#include <cstdint>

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
  const std::size_t nr = rotational ? n : 0;
  for (auto* v : {&twist, &bendx, &bendy, &bendz}) v->resize(nr);
  law_state.resize(n * law_doubles);
  law_flags.resize(n * law_bytes);
}

void PairList::resize_results(std::size_t n) {
  broke.assign(n, 0);
  stiffness.resize(n);
  damping.resize(n);
  for (auto* v : {&fx, &fy, &fz, &sx, &sy, &sz}) v->assign(n + 1, 0.0);
  for (auto* v : {&mx, &my, &mz}) v->assign(rotational ? n + 1 : 0, 0.0);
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
  mx.swap(other.mx);
  my.swap(other.my);
  mz.swap(other.mz);
}

void PairList::copy_state(std::size_t to, const PairList& source, std::int64_t from) {
  const bool kept = from >= 0;
  const std::size_t f = kept ? std::size_t(from) : 0;
  bonded[to] = kept ? source.bonded[f] : 0;
  fresh[to] = kept ? source.fresh[f] : 0;
  rest_length[to] = kept ? source.rest_length[f] : 0.0;
  utx[to] = kept ? source.utx[f] : 0.0;
  uty[to] = kept ? source.uty[f] : 0.0;
  utz[to] = kept ? source.utz[f] : 0.0;
  if (rotational) {
    twist[to] = kept ? source.twist[f] : 0.0;
    bendx[to] = kept ? source.bendx[f] : 0.0;
    bendy[to] = kept ? source.bendy[f] : 0.0;
    bendz[to] = kept ? source.bendz[f] : 0.0;
  }
  for (std::uint32_t k = 0; k < law_doubles; ++k)
    law_state[to * law_doubles + k] = kept ? source.law_state[f * law_doubles + k] : 0.0;
  for (std::uint32_t k = 0; k < law_bytes; ++k)
    law_flags[to * law_bytes + k] = kept ? source.law_flags[f * law_bytes + k] : 0;
}

std::vector<std::vector<double>*> PairList::state_arrays() {
  std::vector<std::vector<double>*> a{&rest_length, &utx, &uty, &utz};
  if (rotational) a.insert(a.end(), {&twist, &bendx, &bendy, &bendz});
  return a;
}

std::size_t PairList::bytes() const {
  std::size_t b = (i.capacity() + j.capacity() + slot.capacity() + group_slots.capacity()) * sizeof(std::uint32_t) +
                  bonded.capacity() + fresh.capacity() + broke.capacity() + law_flags.capacity() +
                  law_state.capacity() * sizeof(double);
  for (auto* v : {&rest_length, &utx, &uty, &utz, &twist, &bendx, &bendy, &bendz, &stiffness, &damping, &fx, &fy, &fz,
                  &sx, &sy, &sz, &mx, &my, &mz})
    b += v->capacity() * sizeof(double);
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
