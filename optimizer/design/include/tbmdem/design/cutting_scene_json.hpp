#pragma once
// The settings of a linear cut that decide its result, as JSON: what an evaluation's
// cache key (objective.cpp) and a fidelity study's run key (tbm study) record of the
// scene, so that a preset or a default that changes any of them makes a new key, not a
// stale hit. Spacing and penetration are the caller's (the design case's own fields).

#include <nlohmann/json.hpp>

#include "tbmdem/scenes/linear_cutting.hpp"

namespace tbmdem::design {

/// speed_m_s, paper_block, steady_length_m, exit/side/below_margin_m, paper_block_m,
/// cutter_youngs_modulus_Pa, cutter_friction, gravity, local_damping, sleeping,
/// second_pass, sample_every, seed, safety_factor: in this order (keys hash the text).
nlohmann::ordered_json cutting_scene_json(const dem::LinearCuttingOptions& options);

}  // namespace tbmdem::design
