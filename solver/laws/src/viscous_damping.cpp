#include "tbmdem/laws/viscous_damping.hpp"

#include "tbmdem/laws/law_parameters.hpp"

namespace tbmdem::dem {

void NormalViscousDamping::validate(const std::string& prefix) const { law_rows::damping_ratio().check(prefix, ratio); }

void NormalViscousDamping::describe(RunIdentity& id) const { id.add("damping_ratio", ratio); }

}  // namespace tbmdem::dem
