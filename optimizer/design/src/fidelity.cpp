#include "tbmdem/design/fidelity.hpp"

#include "tbmdem/models/validation.hpp"
#include "tbmdem/scenes/cutting_presets.hpp"

namespace tbmdem::design {

std::string Fidelity::key() const { return is_dem() ? "dem-" + preset : "cfm"; }

Fidelity Fidelity::cfm() { return {}; }

Fidelity Fidelity::dem(std::string_view preset) {
  Fidelity f;
  f.kind = Kind::Dem;
  f.preset = dem::cutting_preset(std::string(preset)).name;  // InputError for an unknown preset
  return f;
}

Fidelity parse_fidelity(std::string_view text, std::string_view dem_preset, std::string_view label) {
  if (text == "cfm" || text == "csm") return Fidelity::cfm();
  std::string preset;
  if (text == "dem")
    preset = dem_preset;
  else if (text.rfind("dem-", 0) == 0)
    preset = text.substr(4);
  else
    throw InputError(std::string(label) + " = " + std::string(text) +
                     " is not allowed: it must be cfm, dem (with --preset), dem-coarse, dem-paper or dem-fine.");
  for (const auto& p : dem::cutting_presets())
    if (p.name == preset) return Fidelity::dem(preset);
  throw InputError(std::string(label) + " = " + std::string(text) +
                   " names no cutting preset: it must be cfm, dem-coarse, dem-paper or dem-fine.");
}

}  // namespace tbmdem::design
