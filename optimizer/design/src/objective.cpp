#include "tbmdem/design/objective.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "tbmdem/design/run_identity_json.hpp"
#include "tbmdem/models/cutting_geometry.hpp"
#include "tbmdem/models/fnv1a.hpp"
#include "tbmdem/models/specific_energy.hpp"
#include "tbmdem/models/validation.hpp"
#include "tbmdem/scenes/cutting_presets.hpp"
#include "tbmdem/scenes/linear_cutting_identity.hpp"
#include "tbmdem/scenes/material.hpp"

namespace tbmdem::design {

namespace {

/// Bumped whenever a change to the cutting test or to this file could change a
/// result that the version number does not already separate.
constexpr const char* kEvaluationSchema = "lct-3";

template <class T, class Fields>
nlohmann::ordered_json fields_json(const T& object, const Fields& fields) {
  nlohmann::ordered_json j;
  for (const auto& f : fields) j[std::string(f.key)] = f.in_key_unit(object);
  return j;
}

models::CuttingGeometry geometry_of(const DesignCase& at) {
  models::CuttingGeometry g;
  g.spacing = at.spacing;
  g.penetration = at.penetration;
  return g;
}

}  // namespace

std::string code_version() { return std::string("tbmdem ") + TBMDEM_VERSION + " " + kEvaluationSchema; }

double percent_difference(double value, double reference) { return 100.0 * (value - reference) / reference; }

Objective::Objective(DesignInputs inputs, Fidelity fidelity)
    : inputs_(std::move(inputs)), fidelity_(std::move(fidelity)) {
  inputs_.cutter.validate("cutter");
  if (fidelity_.is_dem()) {
    const dem::CuttingPreset& preset = dem::cutting_preset(fidelity_.preset);
    models::DemMaterial m = inputs_.material;
    if (inputs_.scene.radius > 0.0)
      m.radius_mean = inputs_.scene.radius;
    else if (preset.radius > 0.0)
      m.radius_mean = preset.radius;
    m.validate("material " + m.name);
    inputs_.material = m;
    material_ = dem::make_lab_material(m);
    require_non_negative("scene speed (m/s)", inputs_.scene.speed);
    require_non_negative("scene steady length (m)", inputs_.scene.steady_length);
    require_non_negative("scene side margin (m)", inputs_.scene.side_margin);
    require_non_negative("scene depth margin (m)", inputs_.scene.below_margin);
  } else {
    inputs_.rock.validate("rock");
    inputs_.csm.validate();
  }
}

dem::LinearCuttingOptions Objective::cutting_options(const DesignCase& at) const {
  const dem::CuttingPreset& preset = dem::cutting_preset(fidelity_.is_dem() ? fidelity_.preset : "coarse");
  const DemScene& s = inputs_.scene;
  dem::LinearCuttingOptions o;
  dem::apply_cutting_preset(preset, inputs_.material, o);
  o.spacing = at.spacing;
  o.penetration = at.penetration;
  if (s.speed > 0.0) o.speed = s.speed;
  o.paper_block = s.paper_block;
  if (s.steady_length > 0.0) o.margins.steady_length = s.steady_length;
  o.margins.side = s.side_margin;
  o.margins.below = s.below_margin;
  o.sleeping = s.sleeping;
  o.seed = s.seed;
  return o;
}

CanonicalCase Objective::canonical(const DesignCase& at) const {
  geometry_of(at).validate(inputs_.cutter, "spacing S [mm]", "penetration p [mm]");
  nlohmann::ordered_json j;
  j["code_version"] = code_version();
  j["fidelity"] = fidelity_.key();
  j["spacing_m"] = at.spacing;
  j["penetration_m"] = at.penetration;
  if (fidelity_.is_dem()) {
    // The cut's identity: every option, the disc's shape and every micro-parameter of
    // the rock at the preset's radius, as the checkpoint of the same cut holds them.
    j["cut"] = run_identity_json(dem::linear_cutting_identity(material_, inputs_.cutter, cutting_options(at)));
  } else {
    j["cutter"] = fields_json(inputs_.cutter, models::disc_cutter_fields());
    j["rock"] = fields_json(inputs_.rock, models::rock_fields());
    j["csm"] = {{"psi", inputs_.csm.psi},
                {"beta_rule", std::string(models::resultant_angle_rule_key(inputs_.csm.beta_rule))},
                {"coefficient", inputs_.csm.coefficient}};
  }
  CanonicalCase c;
  c.at = at;
  c.input_json = j.dump();
  c.key = models::fnv1a_hex(c.input_json);
  return c;
}

Evaluation cfm_evaluation(const DesignInputs& inputs, const DesignCase& at) {
  const models::CuttingGeometry g = geometry_of(at);
  const models::CsmForces f = models::csm_forces(inputs.rock, inputs.cutter, g, inputs.csm);
  Evaluation e;
  e.at = at;
  e.fidelity = Fidelity::cfm().key();
  e.normal = f.normal;
  e.rolling = f.rolling;
  e.side = 0.0;
  e.specific_energy = models::specific_energy(f.rolling, g);
  return e;
}

Evaluation Objective::evaluate(const DesignCase& at, tbb::task_arena* arena,
                               std::vector<dem::ForceSample>* history) const {
  if (!fidelity_.is_dem()) return cfm_evaluation(inputs_, at);
  const CanonicalCase c = canonical(at);
  const dem::LinearCuttingOptions o = cutting_options(at);
  o.validate(inputs_.cutter);
  const dem::LinearCuttingResult r = dem::run_linear_cutting_test(material_, inputs_.cutter, o, arena);
  simulations_->fetch_add(1);
  Evaluation e;
  e.at = at;
  e.fidelity = fidelity_.key();
  e.normal = r.pass2.normal.mean;
  e.rolling = r.pass2.rolling.mean;
  e.side = r.pass2.side.mean;
  e.specific_energy = r.pass2.specific_energy;
  e.normal_peak = r.pass2.normal.maximum;
  e.unrelieved_normal = r.pass1.normal.mean;
  e.unrelieved_rolling = r.pass1.rolling.mean;
  e.particles = r.particles;
  e.steps = r.steps;
  e.wall_seconds = r.wall_seconds;
  e.key = c.key;
  if (history) *history = r.history;
  return e;
}

}  // namespace tbmdem::design
