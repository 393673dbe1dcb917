#pragma once
// What a law's factory ends with: its kernel validated (naming the law in a refusal)
// and wrapped in the engine's ContactLaw interface.

#include <memory>
#include <string>

#include "tbmdem/engine/contact_law_model.hpp"

namespace tbmdem::dem {

template <class Kernel>
ContactLawPtr make_validated_law(const std::string& name, const Kernel& kernel) {
  kernel.validate(name + ".");
  return std::make_shared<ContactLawModel<Kernel>>(name, kernel);
}

}  // namespace tbmdem::dem
