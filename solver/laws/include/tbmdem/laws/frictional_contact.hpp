#pragma once
// The unbonded frictional law: Coulomb contacts (eqs. 16–17) with contact damping and
// no bond — walls, platens, the cutter, granular beds.

#include "tbmdem/laws/contact_kernel.hpp"
#include "tbmdem/laws/law_registry.hpp"

namespace tbmdem::dem {

/// Unbonded frictional contact only (boundaries, granular beds).
using FrictionalContactKernel = ContactKernel<NoBond>;

/// Unbonded frictional contact (walls, platens, the cutter, granular beds).
ContactLawPtr make_frictional_contact_law(const CoulombContact& contact, const NormalViscousDamping& damping);
/// "frictional": its parameter table and factory.
const LawDescriptor& frictional_law();

}  // namespace tbmdem::dem
