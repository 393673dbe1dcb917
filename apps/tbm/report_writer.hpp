#pragma once
// The design report: from a study folder's sweep.json and optimum.json
// (and the cached force histories) to report.html, report.md, results.json and the
// gnuplot SVG plots in plots/ — one folder that opens from disk.

#include <filesystem>
#include <nlohmann/json.hpp>

namespace tbmdem::app {

/// Writes the report into `dir`; returns results.json's content. InputError when
/// the folder holds neither sweep.json nor optimum.json; SimulationError... never:
/// a gnuplot failure throws std::runtime_error naming the plot.
nlohmann::ordered_json write_design_report(const std::filesystem::path& dir, const char* command);

}  // namespace tbmdem::app
