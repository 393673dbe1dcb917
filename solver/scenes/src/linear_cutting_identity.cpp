#include "tbmdem/scenes/linear_cutting_identity.hpp"

#include <array>

namespace tbmdem::dem {

namespace {
using O = LinearCuttingOptions;
using V = CutOptionField::Value;

bool paper_block(const O& o) { return o.paper_block; }
bool graded(const O& o) { return o.graded.enabled; }
bool free_spin(const O& o) { return o.spin == DiscSpin::Free; }

const std::array<CutOptionField, 29> kCutOptionFields{{
    {"spacing_m", "cutter spacing S", [](const O& o) -> V { return o.spacing; }},
    {"penetration_m", "penetration p", [](const O& o) -> V { return o.penetration; }},
    {"speed_m_s", "cutter speed v", [](const O& o) -> V { return o.speed; }},
    {"paper_block", "the paper's fixed block", [](const O& o) -> V { return o.paper_block; }},
    {"paper_block_length_m", "fixed block length", [](const O& o) -> V { return o.paper.length; }, paper_block},
    {"paper_block_width_m", "fixed block width", [](const O& o) -> V { return o.paper.width; }, paper_block},
    {"paper_block_depth_m", "fixed block depth", [](const O& o) -> V { return o.paper.depth; }, paper_block},
    {"steady_length_m", "length of each pass's steady part", [](const O& o) -> V { return o.margins.steady_length; }},
    {"exit_margin_m", "margin beyond the steady part (0: default)", [](const O& o) -> V { return o.margins.exit; }},
    {"side_margin_m", "margin beyond the outer grooves (0: default)", [](const O& o) -> V { return o.margins.side; }},
    {"below_margin_m", "margin below the cut (0: default)", [](const O& o) -> V { return o.margins.below; }},
    {"graded_block", "fine spheres only in the cutting band", [](const O& o) -> V { return o.graded.enabled; }},
    {"graded_fine_radius_m", "band radius (0: from p)", [](const O& o) -> V { return o.graded.fine_radius; }, graded},
    {"graded_penetration_diameters", "p over the band's diameter",
     [](const O& o) -> V { return o.graded.penetration_diameters; }, graded},
    {"graded_coarse_radius_m", "far radius (0: the material's)", [](const O& o) -> V { return o.graded.coarse_radius; },
     graded},
    {"graded_band_depth_m", "band depth (0: 3 p)", [](const O& o) -> V { return o.graded.band_depth; }, graded},
    {"graded_band_side_m", "band beyond the grooves (0: p)", [](const O& o) -> V { return o.graded.band_side; },
     graded},
    {"graded_gradient", "radius growth dr/ds", [](const O& o) -> V { return o.graded.gradient; }, graded},
    {"free_spin", "the disc turns on its bearing", [](const O& o) -> V { return o.spin == DiscSpin::Free; }},
    {"spin_inertia_kg_m2", "disc inertia about its axle (0: the steel ring)",
     [](const O& o) -> V { return o.spin_inertia; }, free_spin},
    {"cutter_youngs_modulus_Pa", "cutter-sphere contact E (0: the rock's E_c)",
     [](const O& o) -> V { return o.cutter_youngs_modulus; }},
    {"cutter_friction", "cutter-sphere friction", [](const O& o) -> V { return o.cutter_friction; }},
    {"gravity", "gravity on", [](const O& o) -> V { return o.gravity; }},
    {"local_damping", "Cundall alpha (< 0: the material's)", [](const O& o) -> V { return o.local_damping; }},
    {"sleeping", "spheres at rest far from the cutter sleep", [](const O& o) -> V { return o.sleeping; }},
    {"second_pass", "the relieved pass is cut", [](const O& o) -> V { return o.second_pass; }},
    {"sample_every_steps", "steps per force sample", [](const O& o) -> V { return std::uint64_t(o.sample_every); }},
    {"seed", "packing seed", [](const O& o) -> V { return o.seed; }},
    {"safety_factor", "time step over the critical one", [](const O& o) -> V { return o.safety_factor; }},
}};
}  // namespace

std::span<const CutOptionField> linear_cutting_option_fields() { return kCutOptionFields; }

RunIdentity linear_cutting_options_identity(const LinearCuttingOptions& options) {
  RunIdentity id;
  for (const CutOptionField& field : kCutOptionFields) {
    if (field.applies && !field.applies(options)) continue;
    std::visit([&](auto value) { id.add(std::string(field.key), value); }, field.value(options));
  }
  return id;
}

RunIdentity disc_cutter_identity(const models::DiscCutter& cutter) {
  RunIdentity id;
  for (const auto& field : models::disc_cutter_fields()) {
    if (field.key == "rated_load_kN" || field.key == "max_rim_speed_m_min") continue;
    id.add(std::string(field.key), field.in_key_unit(cutter));
  }
  return id;
}

RunIdentity linear_cutting_identity(const LabMaterial& material, const models::DiscCutter& cutter,
                                    const LinearCuttingOptions& options) {
  RunIdentity id;
  id.add("scene", "linear cutting test");
  id.add("scene_revision", kCuttingSceneRevision);
  id.add("material.", material.identity());
  id.add("cutter.", disc_cutter_identity(cutter));
  id.add("cut.", linear_cutting_options_identity(options));
  return id;
}

}  // namespace tbmdem::dem
