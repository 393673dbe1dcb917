#include "study_file_check.hpp"

#include <cmath>
#include <string>

#include "tbmdem/models/disc_cutter.hpp"
#include "tbmdem/models/machine.hpp"
#include "tbmdem/models/rock.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::app {

namespace {

using Json = nlohmann::ordered_json;

/// Largest force a point may report, kN: ten times the rating of the largest disc in use.
constexpr double kMaxForce_kN = 1e4;
/// Largest specific energy a point may report, kWh/m³ (hard rock: tens).
constexpr double kMaxSpecificEnergy_kWh_m3 = 1e4;

class StudyFile {
 public:
  explicit StudyFile(const std::filesystem::path& file) : file_(file.string()) {}

  [[noreturn]] void refuse(const std::string& where, const std::string& why) const {
    throw InputError(file_ + ": " + where + " " + why);
  }

  const Json& member(const Json& j, const std::string& where, const std::string& key) const {
    if (!j.is_object()) refuse(where, "is not allowed: it must be a JSON object, as tbm writes it.");
    if (!j.contains(key)) refuse(where.empty() ? key : where + "." + key, "is missing: the file is not one tbm wrote.");
    return j.at(key);
  }

  double number(const Json& j, const std::string& where, const std::string& key) const {
    const Json& v = member(j, where, key);
    const std::string name = where + "." + key;
    if (!v.is_number()) refuse(name, "= " + v.dump() + " is not allowed: it must be a number.");
    const double x = v.get<double>();
    if (!std::isfinite(x)) refuse(name, "is not allowed: it must be finite.");
    return x;
  }

  void in_range(const Json& j, const std::string& where, const std::string& key, double lo, double hi,
                const std::string& meaning) const {
    const double x = number(j, where, key);
    if (!(x >= lo && x <= hi))
      refuse(where + "." + key, "(" + meaning + ") = " + format_number(x) + " is not allowed: it must be in [" +
                                    format_number(lo) + ", " + format_number(hi) + "].");
  }

  /// Every numeric field of a type's table, under its key, in its range.
  template <class Fields>
  void table(const Json& j, const std::string& where, const Fields& fields) const {
    for (const auto& field : fields) {
      const std::string key(field.key);
      if (field.optional && !j.contains(key)) continue;
      const double x = number(j, where, key);
      try {
        field.check(where + "." + key, x);
      } catch (const InputError& e) {
        throw InputError(file_ + ": " + e.what());
      }
    }
  }

  /// One evaluated point: S and p on the disc (`diameter`, `tip` in mm, as checked by
  /// the cutter's table), forces and SE finite and bounded.
  void point(const Json& e, const std::string& where, double diameter, double tip) const {
    in_range(e, where, "spacing_mm", tip, diameter, "spacing S, mm: from the tip width to the disc diameter");
    in_range(e, where, "penetration_mm", 1e-3, diameter / 8.0, "penetration p, mm: up to a quarter of the radius");
    in_range(e, where, "normal_kN", 0.0, kMaxForce_kN, "normal force F_N, kN");
    in_range(e, where, "rolling_kN", -kMaxForce_kN, kMaxForce_kN, "rolling force F_R, kN");
    in_range(e, where, "side_kN", -kMaxForce_kN, kMaxForce_kN, "side force F_S, kN");
    in_range(e, where, "specific_energy_kWh_m3", -kMaxSpecificEnergy_kWh_m3, kMaxSpecificEnergy_kWh_m3,
             "specific energy SE, kWh/m3");
  }

  const Json& array(const Json& j, const std::string& where, const std::string& key, bool non_empty) const {
    const Json& a = member(j, where, key);
    const std::string name = where.empty() ? key : where + "." + key;
    if (!a.is_array()) refuse(name, "is not allowed: it must be a list, as tbm writes it.");
    if (non_empty && a.empty()) refuse(name, "is empty: a report needs at least one point.");
    return a;
  }

 private:
  std::string file_;
};

}  // namespace

void check_study_file(const Json& study, const std::filesystem::path& file) {
  const StudyFile f(file);
  const Json& inputs = f.member(study, "", "inputs");
  f.table(f.member(inputs, "inputs", "rock"), "inputs.rock", models::rock_fields());
  const Json& cutter = f.member(inputs, "inputs", "cutter");
  f.table(cutter, "inputs.cutter", models::disc_cutter_fields());
  const double diameter = cutter.at("diameter_mm").get<double>(), tip = cutter.at("tip_width_mm").get<double>();
  f.table(f.member(inputs, "inputs", "machine"), "inputs.machine", models::machine_fields());
  if (study.contains("points")) {  // a sweep
    const Json& points = f.array(study, "", "points", true);
    for (std::size_t k = 0; k < points.size(); ++k) {
      const std::string where = "points[" + std::to_string(k) + "]";
      f.point(f.member(points[k], where, "cfm"), where + ".cfm", diameter, tip);
      if (points[k].contains("dem")) f.point(points[k].at("dem"), where + ".dem", diameter, tip);
    }
  }
  if (study.contains("optimum")) {  // a design or an optimization
    f.point(study.at("optimum"), "optimum", diameter, tip);
    const Json& dem_points = f.array(study, "", "dem_points", false);
    for (std::size_t k = 0; k < dem_points.size(); ++k) {  // each a DEM cut and the CFM at its S and p
      const std::string where = "dem_points[" + std::to_string(k) + "]";
      f.point(f.member(dem_points[k], where, "dem"), where + ".dem", diameter, tip);
      f.point(f.member(dem_points[k], where, "cfm"), where + ".cfm", diameter, tip);
    }
  }
}

}  // namespace tbmdem::app
