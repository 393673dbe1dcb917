#include "tbmdem/dem/cutting_presets.hpp"

#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

const std::vector<CuttingPreset>& cutting_presets() {
  static const std::vector<CuttingPreset> presets = {
      {"coarse", 4.0e-3, 5.0, 0.03, "quick look and tests: 4 mm spheres, about a minute on two cores"},
      {"paper", 0.0, 5.0, 0.12, "the paper's resolution (the material's radius, 2.7 mm for granite)"},
      {"fine", 2.0e-3, 2.0, 0.12, "reference for error estimates: 2 mm spheres"},
  };
  return presets;
}

const CuttingPreset& cutting_preset(const std::string& name) {
  for (const auto& p : cutting_presets())
    if (p.name == name) return p;
  std::string known;
  for (const auto& p : cutting_presets()) known += (known.empty() ? "" : ", ") + p.name;
  throw InputError("preset '" + name + "' is unknown: it must be one of " + known + ".");
}

}  // namespace tbmdem::dem
