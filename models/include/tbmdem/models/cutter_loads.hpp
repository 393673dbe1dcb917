#pragma once
// CutterLoads: the mean forces on one disc cutter, from any source (the CSM model,
// a DEM linear cutting test, a laboratory LCM). SI, newtons. Signs follow DESIGN.md
// "Frame and units": F_N is the reaction pushing the cutter away from the rock
// (positive), F_R the reaction against the rolling direction (positive), F_S the
// reaction along the cutter's axle (signed; on a cutterhead, positive outward).

#include <string_view>

namespace tbmdem::models {

struct CutterLoads {
  double normal = 0.0;   ///< F_N, N
  double rolling = 0.0;  ///< F_R, N
  double side = 0.0;     ///< F_S, N

  /// Throws InputError unless F_N and F_R are in [1 N, 10 000 kN] and |F_S| <=
  /// 10 000 kN (far beyond any disc). Labels default to the command-line flags.
  void validate(std::string_view normal_label = "--normal-kN", std::string_view rolling_label = "--rolling-kN",
                std::string_view side_label = "--side-kN") const;
};

}  // namespace tbmdem::models
