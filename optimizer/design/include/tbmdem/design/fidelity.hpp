#pragma once
// The fidelity of one evaluation of SE(S, p) (DESIGN.md "Fidelity"): the CSM/CFM
// model (paper eq. 18, zero cost) or the DEM linear cutting test at a cutting preset
// (solver/cutting_presets.hpp: coarse, paper, fine).

#include <string>
#include <string_view>

namespace tbmdem::design {

struct Fidelity {
  enum class Kind { Cfm, Dem };
  Kind kind = Kind::Cfm;
  std::string preset;  ///< DEM cutting preset name (coarse, paper, fine); empty for CFM

  bool is_dem() const { return kind == Kind::Dem; }
  /// "cfm" or "dem-<preset>", as flags, files and cache keys spell it.
  std::string key() const;

  static Fidelity cfm();
  static Fidelity dem(std::string_view preset);
};

/// "cfm", "dem" (with `dem_preset`), or "dem-coarse" / "dem-paper" / "dem-fine".
/// InputError naming `label`, the value and the accepted ones otherwise.
Fidelity parse_fidelity(std::string_view text, std::string_view dem_preset = "coarse",
                        std::string_view label = "--fidelity");

}  // namespace tbmdem::design
