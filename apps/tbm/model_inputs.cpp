#include "model_inputs.hpp"

#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "tbmdem/models/data_files.hpp"
#include "tbmdem/models/preset_files.hpp"
#include "tbmdem/models/specific_energy.hpp"
#include "tbmdem/models/units.hpp"

namespace tbmdem::app {

namespace po = boost::program_options;
using namespace tbmdem::models;

bool given(const po::variables_map& vm, const char* name) { return vm.count(name) && !vm[name].defaulted(); }

void add_rock_options(po::options_description& options, RockFlags& flags) {
  // clang-format off
  options.add_options()
      ("rock", po::value(&flags.file)->default_value(flags.file),
       "rock file (TOML) or preset name under data/rocks")
      ("ucs-MPa", po::value(&flags.ucs_MPa), "override the rock's uniaxial compressive strength σc, MPa")
      ("bts-MPa", po::value(&flags.bts_MPa), "override the rock's Brazilian tensile strength σt, MPa");
  // clang-format on
}

void add_cutter_options(po::options_description& options, CutterFlags& flags) {
  // clang-format off
  options.add_options()
      ("cutter", po::value(&flags.file)->default_value(flags.file),
       "disc cutter file (TOML) or preset name under data/cutters")
      ("disc-diameter-mm", po::value(&flags.disc_diameter_mm), "override the disc diameter 2R, mm")
      ("tip-width-mm", po::value(&flags.tip_width_mm), "override the tip width T, mm");
  // clang-format on
}

void add_csm_options(po::options_description& options, CsmFlags& flags) {
  // clang-format off
  options.add_options()
      ("psi", po::value(&flags.psi)->default_value(flags.psi),
       "CSM pressure distribution constant ψ, in [-0.2, 0.2] (0: uniform pressure)")
      ("beta-rule", po::value(&flags.beta_rule)->default_value(flags.beta_rule),
       "angle β of the resultant: 'half' (φ/2) or 'psi' (φ/(2+ψ))");
  // clang-format on
}

namespace {
template <class T>
void apply_override(const po::variables_map& vm, const char* flag, double value, T& object,
                    std::span<const QuantityField<T>> fields, std::string_view key, bool& changed) {
  if (!vm.count(flag)) return;
  find_field(fields, key)->assign(object, value, std::string("--") + flag);
  changed = true;
}
}  // namespace

Loaded<Rock> load_rock_input(const po::variables_map& vm, const RockFlags& flags) {
  Loaded<Rock> r;
  r.file = resolve_preset_file(flags.file, PresetKind::Rock);
  r.value = load_rock(r.file);
  bool changed = false;
  apply_override(vm, "ucs-MPa", flags.ucs_MPa, r.value, rock_fields(), "ucs_MPa", changed);
  apply_override(vm, "bts-MPa", flags.bts_MPa, r.value, rock_fields(), "bts_MPa", changed);
  if (changed) r.value.validate(r.file.string() + " with --ucs-MPa/--bts-MPa");
  return r;
}

Loaded<DiscCutter> load_cutter_input(const po::variables_map& vm, const CutterFlags& flags) {
  Loaded<DiscCutter> c;
  c.file = resolve_preset_file(flags.file, PresetKind::DiscCutter);
  c.value = load_disc_cutter(c.file);
  bool changed = false;
  apply_override(vm, "disc-diameter-mm", flags.disc_diameter_mm, c.value, disc_cutter_fields(), "diameter_mm", changed);
  apply_override(vm, "tip-width-mm", flags.tip_width_mm, c.value, disc_cutter_fields(), "tip_width_mm", changed);
  if (changed) c.value.validate(c.file.string() + " with --disc-diameter-mm/--tip-width-mm");
  return c;
}

CsmOptions csm_options(const CsmFlags& flags) {
  CsmOptions o;
  o.beta_rule = parse_resultant_angle_rule(flags.beta_rule, "--beta-rule");
  o.psi = flags.psi;
  require_in_range("--psi (pressure distribution constant)", o.psi, kMinPressureDistributionPsi,
                   kMaxPressureDistributionPsi);
  o.validate();
  return o;
}

nlohmann::ordered_json rock_json(const Loaded<Rock>& rock) {
  nlohmann::ordered_json j;
  j["file"] = models::data_relative_name(rock.file);
  j["name"] = rock.value.name;
  for (const auto& f : rock_fields()) j[std::string(f.key)] = f.in_key_unit(rock.value);
  return j;
}

nlohmann::ordered_json cutter_json(const Loaded<DiscCutter>& cutter) {
  nlohmann::ordered_json j;
  j["file"] = models::data_relative_name(cutter.file);
  j["name"] = cutter.value.name;
  for (const auto& f : disc_cutter_fields()) j[std::string(f.key)] = f.in_key_unit(cutter.value);
  return j;
}

nlohmann::ordered_json csm_json(const CsmForces& f, const CsmOptions& options, const DiscCutter& cutter,
                                const CuttingGeometry& geometry) {
  const double se = specific_energy(f.rolling, geometry);
  nlohmann::ordered_json j;
  j["normal_kN"] = units::to_kN(f.normal);
  j["rolling_kN"] = units::to_kN(f.rolling);
  j["side_kN"] = 0.0;
  j["resultant_kN"] = units::to_kN(f.resultant);
  j["contact_angle_deg"] = units::to_deg(f.contact_angle);
  j["resultant_angle_deg"] = units::to_deg(f.resultant_angle);
  j["crushed_zone_pressure_MPa"] = units::to_MPa(f.crushed_zone_pressure);
  j["cutting_coefficient"] = f.cutting_coefficient();
  j["specific_energy_kWh_m3"] = units::to_kWh_per_m3(se);
  j["specific_energy_MJ_m3"] = units::to_MPa(se);  // J/m³ = Pa
  j["cutter_load_ratio"] = f.normal / cutter.rated_load;
  j["psi"] = options.psi;
  j["beta_rule"] = std::string(resultant_angle_rule_key(options.beta_rule));
  j["coefficient_C"] = options.coefficient;
  return j;
}

std::string table_number(double value, int precision) {
  std::ostringstream s;
  const double magnitude = std::abs(value);
  if (value == 0.0) return "0";
  if (magnitude >= 1e-3 && magnitude < 1e7) {
    // Fixed notation with `precision` significant digits.
    const int digits = magnitude == 0.0 ? 0 : int(std::floor(std::log10(magnitude))) + 1;
    s << std::fixed << std::setprecision(std::max(0, precision - digits)) << value;
  } else {
    s << std::setprecision(precision) << value;
  }
  return s.str();
}

std::string pad(const std::string& text, std::size_t width, bool right_align) {
  // Display width counts UTF-8 code points (φ, ², ·), not bytes.
  std::size_t shown = 0;
  for (const unsigned char c : text) shown += (c & 0xC0) != 0x80;
  const std::string fill(shown < width ? width - shown : 0, ' ');
  return right_align ? fill + text : text + fill;
}

void print_row(std::ostream& out, const std::string& name, const std::string& value, const std::string& unit) {
  out << "  " << pad(name, 34, false) << pad(value, 12, true) << "  " << unit << "\n";
}

}  // namespace tbmdem::app
