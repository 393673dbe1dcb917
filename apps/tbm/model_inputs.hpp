#pragma once
// Command-line inputs shared by `tbm cfm` and `tbm size`: the rock and cutter
// files with their override flags, and the CSM model's options. Files are found
// with models::resolve_preset_file (a path, or a preset name such as "granite").

#include <boost/program_options.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tbmdem/models/csm_model.hpp"
#include "tbmdem/models/disc_cutter.hpp"
#include "tbmdem/models/rock.hpp"

namespace tbmdem::app {

inline constexpr const char* kDefaultRock = "granite";
inline constexpr const char* kDefaultCutter = "ccs_17in_432mm";
inline constexpr const char* kDefaultMachine = "gripper_8m";
/// The DEM material of tbm lab, cut and study, and the start of tbm calibrate: the
/// paper's granite micro-parameters at 2.7 mm (data/materials/granite-initial.toml).
inline constexpr const char* kDefaultDemMaterial = "granite-initial";
/// `tbm cut`'s rock: the calibrated granite at the radius the paper preset cuts with
/// (elastic-brittle, 2.7 mm; data/materials/granite-paper.toml), not the paper's start values.
inline constexpr const char* kDefaultCutMaterial = "granite-paper";

/// A value type loaded from a file, with the path it came from.
template <class T>
struct Loaded {
  T value;
  std::filesystem::path file;
};

struct RockFlags {
  std::string file = kDefaultRock;
  double ucs_MPa = 0.0;  ///< used when given
  double bts_MPa = 0.0;
};

struct CutterFlags {
  std::string file = kDefaultCutter;
  double disc_diameter_mm = 0.0;
  double tip_width_mm = 0.0;
};

struct CsmFlags {
  double psi = models::kDefaultPressureDistributionPsi;
  std::string beta_rule = "half";
};

void add_rock_options(boost::program_options::options_description& options, RockFlags& flags);
void add_cutter_options(boost::program_options::options_description& options, CutterFlags& flags);
void add_csm_options(boost::program_options::options_description& options, CsmFlags& flags);

/// Loads the rock and applies --ucs-MPa/--bts-MPa when given; InputError names the flag or file.
Loaded<models::Rock> load_rock_input(const boost::program_options::variables_map& vm, const RockFlags& flags);
/// Loads the cutter and applies --disc-diameter-mm/--tip-width-mm when given.
Loaded<models::DiscCutter> load_cutter_input(const boost::program_options::variables_map& vm, const CutterFlags& flags);
models::CsmOptions csm_options(const CsmFlags& flags);

/// True when the user gave `name` on the command line (not just its default).
bool given(const boost::program_options::variables_map& vm, const char* name);

/// Summaries for --json ("rock": {...}, "cutter": {...}).
nlohmann::ordered_json rock_json(const Loaded<models::Rock>& rock);
nlohmann::ordered_json cutter_json(const Loaded<models::DiscCutter>& cutter);
nlohmann::ordered_json csm_json(const models::CsmForces& forces, const models::CsmOptions& options,
                                const models::DiscCutter& cutter, const models::CuttingGeometry& geometry);

/// A number for a table: `precision` significant digits, no exponent for ordinary sizes.
std::string table_number(double value, int precision = 4);
/// `text` padded with spaces to `width` display columns.
std::string pad(const std::string& text, std::size_t width, bool right_align = false);
/// One aligned table row: "  name            value       unit".
void print_row(std::ostream& out, const std::string& name, const std::string& value, const std::string& unit = "");

}  // namespace tbmdem::app
