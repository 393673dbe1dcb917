#pragma once
// The identity of a linear cutting test (engine/run_identity.hpp): every input that
// changes its result, from one field table of the cut's options, the disc's geometry
// and every micro-parameter of the rock. The cut's checkpoint must match it to resume,
// a design's cached evaluation is keyed by it and a cutting study's reference cut is
// written with it, so each of them holds the same list.

#include <span>
#include <string_view>
#include <variant>

#include "tbmdem/engine/run_identity.hpp"
#include "tbmdem/models/disc_cutter.hpp"
#include "tbmdem/scenes/linear_cutting.hpp"
#include "tbmdem/scenes/platen_loading.hpp"

namespace tbmdem::dem {

/// One option of the cut that changes its result: its key (unit in it, SI), what it
/// is, its value, and when it applies (a graded band's fields only with the band on).
struct CutOptionField {
  using Value = std::variant<double, bool, std::uint64_t>;
  std::string_view key;
  std::string_view meaning;
  Value (*value)(const LinearCuttingOptions&);
  bool (*applies)(const LinearCuttingOptions&) = nullptr;  ///< nullptr: always
};

/// The table: every member of LinearCuttingOptions but its outputs (frames, checkpoints).
std::span<const CutOptionField> linear_cutting_option_fields();

/// The rows of the table that apply to `options`.
RunIdentity linear_cutting_options_identity(const LinearCuttingOptions& options);
/// The disc's shape and bearing (disc_cutter_fields() but the rated load and rim speed,
/// which size a machine and change no cut), in the table's units.
RunIdentity disc_cutter_identity(const models::DiscCutter& cutter);
/// "scene_revision", then material.*, cutter.* and cut.* rows.
RunIdentity linear_cutting_identity(const LabMaterial& material, const models::DiscCutter& cutter,
                                    const LinearCuttingOptions& options);

}  // namespace tbmdem::dem
