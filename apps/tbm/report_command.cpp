// tbm report: the design report of a study folder (report_writer.hpp).

#include <boost/program_options.hpp>
#include <iostream>

#include "command.hpp"
#include "command_line.hpp"
#include "report_writer.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::app {

namespace po = boost::program_options;

namespace {

int run_report(const std::vector<std::string>& args) {
  std::string in;
  bool json = false;
  po::options_description options(
      "tbm report: report.html, report.md and results.json with gnuplot SVG plots (plots/) from a study folder\n"
      "written by tbm design, tbm sweep --out or tbm optimize --out: force history of the cut at the optimum\n"
      "(Fig. 16), forces against p and S (Figs. 17, 18, 20, 21), SE against S/p for DEM and CFM (Figs. 22–27), the\n"
      "cutterhead layout to scale, and tables of the inputs, the calibration, the optimum and the machine.\n\n"
      "options");
  // clang-format off
  options.add_options()
      ("in", po::value(&in)->required(), "the study folder (required)")
      ("json", po::bool_switch(&json), "print results.json on stdout")
      ("help,h", "show this help");
  // clang-format on
  po::variables_map vm;
  if (!parse_flags(args, options, vm)) return kExitOk;
  if (!std::filesystem::is_directory(in)) throw InputError("--in = " + in + " is not allowed: it is not a folder.");
  const auto results = write_design_report(in, "report");
  if (json)
    std::cout << results.dump(2) << "\n";
  else
    std::cout << "tbm report: " << (std::filesystem::path(in) / "report.html").string() << ", "
              << (std::filesystem::path(in) / "report.md").string() << ", " << results.at("report").at("plots").size()
              << " plots\n";
  return kExitOk;
}

}  // namespace

const CommandRegistration kReportCommand("report", "design report (HTML, Markdown, SVG plots, JSON) of a study folder",
                                         run_report, 430);

}  // namespace tbmdem::app
