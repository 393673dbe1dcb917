#pragma once
// The design objective: specific energy SE(S, p) = F_R/(p S) (paper eq. 1) and the
// forces behind it, at one fidelity — the CSM/CFM model (eq. 18) or the DEM linear
// cutting test at a cutting preset, run in-process (tbmdem/scenes/linear_cutting.hpp).
//
// Every evaluation has a canonical input: the JSON text of everything its result
// depends on (material fields, cutter, S, p, preset, every scene option, the code
// version), and a key hashed from it. The evaluation cache (evaluation_cache.hpp) and
// the batch layer (evaluation_batch.hpp) work on these. SI throughout.

#include <tbb/task_arena.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tbmdem/design/fidelity.hpp"
#include "tbmdem/models/csm_model.hpp"
#include "tbmdem/models/dem_material.hpp"
#include "tbmdem/models/disc_cutter.hpp"
#include "tbmdem/models/rock.hpp"
#include "tbmdem/scenes/linear_cutting.hpp"

namespace tbmdem::design {

/// Where the disc cuts: spacing S and penetration p, m.
struct DesignCase {
  double spacing = 0.0;
  double penetration = 0.0;
};

/// The DEM scene beyond S and p. 0 takes the preset's value (speed, steady length,
/// sphere radius) or the cutting test's default (margins).
struct DemScene {
  double radius = 0.0;         ///< mean sphere radius, m (0: the preset's, or the material's for 'paper')
  double speed = 0.0;          ///< cutter speed, m/s
  double steady_length = 0.0;  ///< steady part of each pass, m
  double side_margin = 0.0;    ///< rock beyond each outer groove edge, m (0: max(S, 40 mm))
  double below_margin = 0.0;   ///< rock below the cut, m (0: max(5p, 45 mm))
  bool paper_block = false;    ///< the paper's 0.4 × 0.2 × 0.05 m block
  bool sleeping = true;        ///< resting spheres far from the cutter are not integrated
  std::uint64_t seed = 1;      ///< packing seed
};

/// Everything an objective needs besides (S, p).
struct DesignInputs {
  models::Rock rock;  ///< for the CFM model
  models::DiscCutter cutter;
  models::DemMaterial material;  ///< for DEM
  models::CsmOptions csm{};
  DemScene scene{};
};

/// One evaluation at (S, p). Forces are those of the relieved cut (DEM pass 2:
/// "the force at spacing S"), means over its steady part; the CFM has no side force.
struct Evaluation {
  DesignCase at;
  std::string fidelity;          ///< Fidelity::key()
  double normal = 0.0;           ///< F_N, N
  double rolling = 0.0;          ///< F_R, N
  double side = 0.0;             ///< F_S, N
  double specific_energy = 0.0;  ///< SE = F_R/(p S), J/m³ (eq. 1)
  // DEM only (0 for CFM):
  double normal_peak = 0.0;         ///< largest F_N sample of the relieved pass, N
  double unrelieved_normal = 0.0;   ///< pass 1 mean F_N, N
  double unrelieved_rolling = 0.0;  ///< pass 1 mean F_R, N
  std::size_t particles = 0, steps = 0;
  double wall_seconds = 0.0;  ///< of the simulation when it ran (kept from the run that filled the cache)
  std::string key;            ///< cache key (DEM); empty for CFM
  bool from_cache = false;    ///< read from the cache by this run
};

/// The canonical input of one evaluation and its key (16 hex digits of a 64-bit
/// FNV-1a hash of `input_json`).
struct CanonicalCase {
  DesignCase at;
  std::string input_json;
  std::string key;
};

/// The code version in every key: a new version never reuses an old cache entry.
std::string code_version();

class Objective {
 public:
  /// Validates the inputs the fidelity uses (InputError naming the field).
  Objective(DesignInputs inputs, Fidelity fidelity);

  const Fidelity& fidelity() const { return fidelity_; }
  const DesignInputs& inputs() const { return inputs_; }

  /// The canonical input at (S, p); InputError when S or p is outside the models'
  /// range (T <= S <= 2R, 0.01 mm <= p <= R/4).
  CanonicalCase canonical(const DesignCase& at) const;
  /// The cutting test's options at (S, p): the preset, then the scene's overrides.
  dem::LinearCuttingOptions cutting_options(const DesignCase& at) const;

  /// Computes one evaluation without any cache. DEM cuts run in `arena` (nullptr:
  /// the caller's); `history`, when given, receives the cut's force samples.
  Evaluation evaluate(const DesignCase& at, tbb::task_arena* arena = nullptr,
                      std::vector<dem::ForceSample>* history = nullptr) const;

  /// DEM cuts this objective (and its copies) has run.
  std::size_t simulations() const { return simulations_->load(); }

 private:
  DesignInputs inputs_;
  Fidelity fidelity_;
  dem::LabMaterial material_;  ///< DEM: the engine's material at the preset's radius
  std::shared_ptr<std::atomic<std::size_t>> simulations_ = std::make_shared<std::atomic<std::size_t>>(0);
};

/// The CFM evaluation at (S, p) (paper eq. 18, then eq. 1).
Evaluation cfm_evaluation(const DesignInputs& inputs, const DesignCase& at);

/// Signed difference of `value` from `reference` in percent: 100·(value − reference)/reference.
double percent_difference(double value, double reference);

}  // namespace tbmdem::design
