#include "tbmdem/design/cutting_scene_json.hpp"

namespace tbmdem::design {

nlohmann::ordered_json cutting_scene_json(const dem::LinearCuttingOptions& o) {
  nlohmann::ordered_json s;
  s["scene_revision"] = dem::kCuttingSceneRevision;
  s["speed_m_s"] = o.speed;
  s["paper_block"] = o.paper_block;
  s["steady_length_m"] = o.margins.steady_length;
  s["exit_margin_m"] = o.margins.exit;
  s["side_margin_m"] = o.margins.side;
  s["below_margin_m"] = o.margins.below;
  s["paper_block_m"] = {o.paper.length, o.paper.width, o.paper.depth};
  s["cutter_youngs_modulus_Pa"] = o.cutter_youngs_modulus;
  s["cutter_friction"] = o.cutter_friction;
  s["gravity"] = o.gravity;
  s["local_damping"] = o.local_damping;
  s["sleeping"] = o.sleeping;
  s["second_pass"] = o.second_pass;
  s["sample_every"] = o.sample_every;
  s["seed"] = o.seed;
  s["safety_factor"] = o.safety_factor;
  if (o.graded.enabled)  // absent when off: the keys of ungraded cuts stay what they were
    s["graded_block"] = {
        {"fine_radius_m", o.graded.fine_radius},     {"penetration_diameters", o.graded.penetration_diameters},
        {"coarse_radius_m", o.graded.coarse_radius}, {"band_depth_m", o.graded.band_depth},
        {"band_side_m", o.graded.band_side},         {"gradient", o.graded.gradient}};
  if (o.spin == dem::DiscSpin::Free) s["free_spin_inertia_kg_m2"] = o.spin_inertia;
  return s;
}

}  // namespace tbmdem::design
