#include "report_writer.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "design_study.hpp"
#include "model_inputs.hpp"
#include "report_document.hpp"
#include "sizing_json.hpp"
#include "study_file_check.hpp"
#include "tbmdem/design/evaluation_cache.hpp"
#include "tbmdem/models/atomic_write.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::app {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

constexpr const char* kPlotFolder = "plots";

Json read_json(const fs::path& file) {
  std::ifstream in(file);
  try {
    return Json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + " is not allowed: it is not a JSON file tbm wrote (" + e.what() + ").");
  }
}

std::string num(const Json& v, int precision = 4) { return table_number(v.get<double>(), precision); }

/// A DEM or CFM evaluation row for the data files: S, p, S/p, F_N, F_R, F_S, SE.
std::string data_row(const Json& e) {
  std::ostringstream o;
  o << std::setprecision(10) << e.at("spacing_mm").get<double>() << ' ' << e.at("penetration_mm").get<double>() << ' '
    << e.at("spacing_to_penetration").get<double>() << ' ' << e.at("normal_kN").get<double>() << ' '
    << e.at("rolling_kN").get<double>() << ' ' << e.at("side_kN").get<double>() << ' '
    << e.at("specific_energy_kWh_m3").get<double>() << '\n';
  return o.str();
}

/// Writes plots/<name>.gp and the data it reads, runs gnuplot, returns plots/<name>.svg.
class Plotter {
 public:
  explicit Plotter(fs::path dir) : dir_(std::move(dir)) { fs::create_directories(dir_ / kPlotFolder); }

  std::string data(const std::string& name, const std::string& text) {
    const fs::path f = dir_ / kPlotFolder / (name + ".dat");
    write_file_atomically(f, text);
    return f.filename().string();
  }

  /// `body`: the plot commands after the terminal; data files are named relative to plots/.
  std::string plot(const std::string& name, const std::string& title, const std::string& body, int width = 800,
                   int height = 560) {
    const fs::path folder = dir_ / kPlotFolder;
    std::ostringstream gp;
    gp << "set terminal svg size " << width << "," << height << " dynamic enhanced font 'sans,12'\n"
       << "set output '" << name << ".svg'\n"
       << "set encoding utf8\nset title \"" << title << "\"\nset grid\nset key outside right top\n"
       << body << "\nunset output\n";
    write_file_atomically(folder / (name + ".gp"), gp.str());
    const std::string command = "cd '" + folder.string() + "' && gnuplot '" + name + ".gp' > '" + name + ".log' 2>&1";
    if (std::system(command.c_str()) != 0 || !fs::exists(folder / (name + ".svg")))
      throw std::runtime_error("gnuplot failed on " + (folder / (name + ".gp")).string() + " (see " + name +
                               ".log there); is gnuplot installed (apt-get install gnuplot-nox)?");
    fs::remove(folder / (name + ".log"));
    return std::string(kPlotFolder) + "/" + name + ".svg";
  }

 private:
  fs::path dir_;
};

/// Values of `key` over the points, sorted, distinct.
std::vector<double> distinct(const Json& points, const char* key) {
  std::set<double> s;
  for (const auto& p : points) s.insert(p.at(key).get<double>());
  return {s.begin(), s.end()};
}

/// "4 mm", "187.4 mm": a grid value as a label and in file names.
std::string short_number(double v) { return format_number(std::round(v * 100.0) / 100.0); }
std::string label_mm(double v) { return short_number(v) + " mm"; }

/// The plots: drawn by `plotter`, shown in a section and listed in results.json.
struct Figures {
  Plotter plotter;
  Json list = Json::array();

  void add(ReportSection& section, const std::string& file, const std::string& caption) {
    section.figures.push_back({file, caption});
    list.push_back({{"file", file}, {"caption", caption}});
  }
};

ReportSection inputs_section(const Json& inputs) {
  ReportSection in{"Inputs", {}, "", {}, {}};
  const auto& r = inputs.at("rock");
  in.tables.push_back({"Rock: " + r.at("name").get<std::string>() + " (" + r.at("file").get<std::string>() + ")",
                       {"property", "value", "unit"},
                       {{"uniaxial compressive strength σc", num(r.at("ucs_MPa")), "MPa"},
                        {"Brazilian tensile strength σt", num(r.at("bts_MPa")), "MPa"},
                        {"Young's modulus E", num(r.at("youngs_modulus_MPa")), "MPa"},
                        {"Poisson's ratio ν", num(r.at("poisson_ratio")), ""},
                        {"density ρ", num(r.at("density_kg_m3")), "kg/m³"},
                        {"friction coefficient μ", num(r.at("friction_coefficient")), ""}}});
  const auto& c = inputs.at("cutter");
  in.tables.push_back({"Disc cutter: " + c.at("name").get<std::string>(),
                       {"property", "value", "unit"},
                       {{"diameter 2R", num(c.at("diameter_mm")), "mm"},
                        {"tip width T", num(c.at("tip_width_mm")), "mm"},
                        {"rated load", num(c.at("rated_load_kN")), "kN"},
                        {"maximum rim speed", num(c.at("max_rim_speed_m_min")), "m/min"}}});
  const auto& m = inputs.at("machine");
  in.tables.push_back({"Machine limits: " + m.at("name").get<std::string>(),
                       {"limit", "value", "unit"},
                       {{"diameter D", num(m.at("diameter_m")), "m"},
                        {"installed power", num(m.at("installed_power_kW")), "kW"},
                        {"maximum thrust", num(m.at("max_thrust_kN")), "kN"},
                        {"maximum torque", num(m.at("max_torque_kNm")), "kN·m"},
                        {"maximum speed", num(m.at("max_rpm")), "rpm"},
                        {"friction loss factor f_L", num(m.at("friction_loss_factor")), ""},
                        {"energy transfer efficiency η", num(m.at("energy_transfer_efficiency")), ""},
                        {"utilization", num(m.at("utilization")), ""}}});
  const auto& csm = inputs.at("csm");
  in.paragraphs.push_back(
      "CFM (CSM model, paper eq. 18): ψ = " + num(csm.at("psi")) + ", β rule '" +
      csm.at("beta_rule").get<std::string>() + "', C = " + num(csm.at("coefficient_C")) + ". Search bounds: S " +
      num(inputs.at("bounds").at("spacing_min_mm")) + "–" + num(inputs.at("bounds").at("spacing_max_mm")) + " mm, p " +
      num(inputs.at("bounds").at("penetration_min_mm")) + "–" + num(inputs.at("bounds").at("penetration_max_mm")) +
      " mm. Code: " + inputs.at("code_version").get<std::string>() + ".");
  return in;
}

/// The DEM material's micro-parameters and how they were calibrated.
ReportSection calibration_section(const Json& inputs, const Json& material) {
  ReportSection cal{"DEM material and calibration", {}, "", {}, {}};
  ReportTable t{"Material " + material.at("name").get<std::string>() + " (" + material.at("file").get<std::string>() +
                    "), law " + material.at("law").get<std::string>(),
                {"micro-parameter", "value"},
                {}};
  for (const auto& [k, v] : material.items())
    if (v.is_number()) t.rows.push_back({k, num(v)});
  cal.tables.push_back(t);
  const std::string provenance = material.at("provenance").get<std::string>();
  std::string radius;  // absent from studies written before it was recorded
  if (inputs.contains("dem_sphere_radius_mm"))
    radius = " The DEM cuts (" + inputs.at("fidelity").get<std::string>() + ") use spheres of mean radius " +
             num(inputs.at("dem_sphere_radius_mm")) +
             " mm (a preset may re-size the file's spheres; the micro-parameters are resolution-independent).";
  cal.paragraphs.push_back("Source: " + material.at("source").get<std::string>() + "." + radius);
  if (provenance.empty())
    cal.paragraphs.push_back(
        "The material file has no [provenance] table: it is not a calibrated material, and the "
        "DEM forces are those of its first-guess micro-parameters.");
  else
    cal.preformatted = provenance;
  return cal;
}

/// The search (global and local stage), the optimum against the CFM at the same point,
/// and the global (CFM) optimum the local stage started from.
ReportSection optimum_section(const Json& optimum) {
  const auto& o = optimum.at("optimum");
  ReportSection opt{"Optimum", {}, "", {}, {}};
  const auto& g = optimum.at("global");
  opt.paragraphs.push_back(
      std::string("Goal: ") + (optimum.at("goal") == "min-se" ? "least specific energy" : "highest penetration rate") +
      " within the cutter's rated load and the machine's thrust, torque and power. Global stage: " +
      g.at("algorithm").get<std::string>() + " on " + g.at("fidelity").get<std::string>() + ", " +
      std::to_string(g.at("evaluations").get<int>()) + " evaluations (" + g.at("stop_reason").get<std::string>() +
      ").");
  if (optimum.contains("local")) {
    const auto& l = optimum.at("local");
    opt.paragraphs.push_back("Local stage: " + l.at("algorithm").get<std::string>() + " on " +
                             l.at("fidelity").get<std::string>() + ", " +
                             std::to_string(l.at("distinct_points").get<std::size_t>()) + " points, " +
                             std::to_string(l.at("simulations").get<std::size_t>()) + " cuts run by this study (" +
                             l.at("stop_reason").get<std::string>() + ").");
  }
  if (optimum.contains("local_note")) opt.paragraphs.push_back(optimum.at("local_note").get<std::string>() + ".");
  const auto& c = optimum.at("cfm_at_optimum");
  ReportTable t{"Optimum (" + o.at("fidelity").get<std::string>() + " forces, " +
                    optimum.at("optimum_stage").get<std::string>() + " stage) and the CFM at the same point",
                {"quantity", o.at("fidelity").get<std::string>(), "CFM", "unit"},
                {{"spacing S", num(o.at("spacing_mm")), num(c.at("spacing_mm")), "mm"},
                 {"penetration p", num(o.at("penetration_mm")), num(c.at("penetration_mm")), "mm"},
                 {"S/p", num(o.at("spacing_to_penetration")), num(c.at("spacing_to_penetration")), ""},
                 {"specific energy SE (eq. 1)", num(o.at("specific_energy_kWh_m3")),
                  num(c.at("specific_energy_kWh_m3")), "kWh/m³"},
                 {"normal force F_N", num(o.at("normal_kN")), num(c.at("normal_kN")), "kN"},
                 {"rolling force F_R", num(o.at("rolling_kN")), num(c.at("rolling_kN")), "kN"},
                 {"side force F_S", num(o.at("side_kN")), num(c.at("side_kN")), "kN"}}};
  opt.tables.push_back(t);
  if (optimum.at("optimum_stage") != "global" && g.contains("best")) {
    // The CFM optimum the local stage started from, and the machine sized on its forces.
    const auto& b = g.at("best");
    const auto& bs = b.at("sizing");
    opt.tables.push_back({"Global (CFM) optimum, the local stage's start, and the TBM sized on its forces",
                          {"quantity", "value", "unit"},
                          {{"spacing S", num(b.at("spacing_mm")), "mm"},
                           {"penetration p", num(b.at("penetration_mm")), "mm"},
                           {"S/p", num(b.at("spacing_to_penetration")), ""},
                           {"specific energy SE", num(b.at("specific_energy_kWh_m3")), "kWh/m³"},
                           {"normal force F_N", num(b.at("normal_kN")), "kN"},
                           {"cutters N_c", std::to_string(bs.at("cutters").get<int>()), cutter_roles_text(bs)},
                           {"thrust F_T", num(bs.at("thrust_kN")), "kN"},
                           {"drive torque", num(bs.at("drive_torque_kNm")), "kN·m"},
                           {"power", num(bs.at("power_kW")), "kW"},
                           {"cutterhead speed", num(bs.at("rpm")), "rpm"},
                           {"penetration rate p·RPM", num(bs.at("penetration_rate_m_h")), "m/h"},
                           {"binding limit", bs.at("binding_limit").get<std::string>(), ""}}});
  }
  if (optimum.contains("dem_minus_cfm_percent_at_optimum")) {
    const auto& d = optimum.at("dem_minus_cfm_percent_at_optimum");
    opt.tables.push_back({"DEM − CFM at the optimum",
                          {"quantity", "difference", "unit"},
                          {{"specific energy", num(d.at("specific_energy"), 3), "%"},
                           {"normal force", num(d.at("normal"), 3), "%"},
                           {"rolling force", num(d.at("rolling"), 3), "%"}}});
  }
  return opt;
}

/// The layout to scale: the gauge circle and each disc as a segment of its diameter
/// along its rolling direction. Returns the plot's file.
std::string layout_plot(Plotter& plotter, const Json& inputs, const Json& o) {
  const auto& s = o.at("sizing");
  const double diameter_mm = 1000.0 * inputs.at("machine").at("diameter_m").get<double>();
  const double disc_mm = inputs.at("cutter").at("diameter_mm").get<double>();
  std::map<std::string, std::ostringstream> by_role;
  for (const auto& k : s.at("layout")) {
    const double r = k.at("radius_mm").get<double>(), a = k.at("angle_deg").get<double>() * M_PI / 180.0;
    const double x = r * std::cos(a), y = r * std::sin(a), tx = -std::sin(a), ty = std::cos(a);
    by_role[k.at("role").get<std::string>()] << std::setprecision(8) << x - 0.5 * disc_mm * tx << ' '
                                             << y - 0.5 * disc_mm * ty << ' ' << disc_mm * tx << ' ' << disc_mm * ty
                                             << ' ' << x << ' ' << y << '\n';
  }
  std::string body =
      "set size ratio -1\nset xlabel 'x [mm]'\nset ylabel 'y [mm]'\nset parametric\nset trange [0:2*pi]\n"
      "R0 = " +
      std::to_string(0.5 * diameter_mm) + "\nplot R0*cos(t), R0*sin(t) with lines lc rgb '#888888' title 'gauge D = " +
      table_number(diameter_mm / 1000.0, 3) + " m'";
  const char* colours[] = {"#d62728", "#1f77b4", "#2ca02c"};
  int ci = 0;
  for (auto& [role, text] : by_role) {
    const std::string f = plotter.data("layout_" + role, text.str());
    body += ", '" + f + "' using 1:2:3:4 with vectors nohead lw 3 lc rgb '" + colours[ci % 3] + "' title '" + role +
            " cutters', '" + f + "' using 5:6 with points pt 7 ps 0.4 lc rgb '" + colours[ci % 3] + "' notitle";
    ++ci;
  }
  return plotter.plot("cutterhead_layout", "Cutterhead layout to scale (S = " + num(o.at("spacing_mm")) + " mm)", body,
                      720, 640);
}

/// The TBM sized on the optimum's forces, its limits and its cutterhead layout.
ReportSection machine_section(const Json& inputs, const Json& optimum, Figures& figures) {
  const auto& o = optimum.at("optimum");
  const auto& s = o.at("sizing");
  ReportSection mach{"Machine specification at the optimum", {}, "", {}, {}};
  mach.tables.push_back({"TBM sizing (paper eqs. 2–6) on the optimum's forces",
                         {"quantity", "value", "unit"},
                         {{"cutters N_c", std::to_string(s.at("cutters").get<int>()), cutter_roles_text(s)},
                          {"thrust F_T (eq. 2)", num(s.at("thrust_kN")), "kN"},
                          {"torque Σ r_k F_R (eq. 3)", num(s.at("torque_kNm")), "kN·m"},
                          {"torque (eq. 4)", num(s.at("torque_eq4_kNm")), "kN·m"},
                          {"drive torque f_L·Σ r_k F_R", num(s.at("drive_torque_kNm")), "kN·m"},
                          {"power (eq. 5)", num(s.at("power_kW")), "kW"},
                          {"cutterhead speed", num(s.at("rpm")), "rpm"},
                          {"penetration rate p·RPM", num(s.at("penetration_rate_m_h")), "m/h"},
                          {"penetration rate (eq. 6)", num(s.at("penetration_rate_eq6_m_h")), "m/h"},
                          {"advance rate", num(s.at("advance_rate_m_day")), "m/day"},
                          {"binding limit", s.at("binding_limit").get<std::string>(), ""}}});
  ReportTable limits{"Limits", {"limit", "demand", "capacity", "unit", "ratio", "met"}, {}};
  for (const auto& [k, v] : s.at("limits").items())
    limits.rows.push_back({k, num(v.at("demand")), num(v.at("capacity")), v.at("unit").get<std::string>(),
                           num(v.at("ratio"), 3), v.at("satisfied").get<bool>() ? "yes" : "NO"});
  mach.tables.push_back(limits);
  figures.add(mach, layout_plot(figures.plotter, inputs, o),
              "Cutterhead layout drawn to scale: " + std::to_string(s.at("cutters").get<int>()) +
                  " discs, each drawn as its diameter along its rolling direction; grey: the gauge circle.");
  return mach;
}

/// The force history of the cut at the optimum as its CSV text, when the study kept it,
/// read through its cache entry, which holds its checksum: a damaged one is refused
/// (before the report writes anything).
std::optional<std::string> optimum_force_history(const fs::path& dir, const Json& optimum) {
  if (!optimum.contains("optimum_force_history") || !optimum.contains("dem_at_optimum")) return std::nullopt;
  const fs::path file = dir / optimum.at("optimum_force_history").get<std::string>();
  if (!fs::exists(file)) return std::nullopt;
  const std::string key = optimum.at("dem_at_optimum").at("key").get<std::string>();
  std::optional<std::string> text = design::EvaluationCache(file.parent_path()).history(key);
  if (!text)
    throw InputError(file.string() + " does not match the checksum its cache entry holds (it is damaged, or an " +
                     "earlier tbm wrote it without one): run the design again to cut it anew.");
  return text;
}

/// Fig. 16: the force history of the cut at the optimum (optimum_force_history's text).
void add_force_history(const std::string& history, ReportSection& dp, Figures& figures) {
  std::istringstream csv(history);
  std::string line;
  std::getline(csv, line);  // header
  std::ostringstream pass1, pass2;
  while (std::getline(csv, line)) {
    std::stringstream cells(line);
    std::string pass, time, x, fn, fr, fsd;
    std::getline(cells, pass, ','), std::getline(cells, time, ','), std::getline(cells, x, ',');
    std::getline(cells, fn, ','), std::getline(cells, fr, ','), std::getline(cells, fsd, ',');
    (pass == "1" ? pass1 : pass2) << x << ' ' << fn << ' ' << fr << ' ' << fsd << '\n';
  }
  const std::string f = figures.plotter.data("force_history", pass1.str() + "\n\n" + pass2.str());
  const std::string body16 = "set xlabel 'cutter position x [mm]'\nset ylabel 'force [kN]'\nplot '" + f +
                             "' index 1 using 1:2 with lines lw 1.5 title 'F_N (relieved pass)', '" + f +
                             "' index 1 using 1:3 with lines lw 1.5 title 'F_R', '" + f +
                             "' index 1 using 1:4 with lines title 'F_S', '" + f +
                             "' index 0 using 1:2 with lines lc rgb '#aaaaaa' title 'F_N (first pass)'";
  figures.add(
      dp, figures.plotter.plot("force_history", "Forces on the cutter during the cut at the optimum (Fig. 16)", body16),
      "Force history of the DEM cut at the optimum (paper Fig. 16): the relieved pass at spacing S, and the "
      "first (unrelieved) pass in grey.");
}

/// The DEM cuts around the optimum against the CFM at each, and the force history.
ReportSection dem_points_section(const std::optional<std::string>& history, const Json& optimum, Figures& figures) {
  ReportSection dp{"DEM cuts around the optimum", {}, "", {}, {}};
  ReportTable t2{"DEM (relieved pass) against the CFM at each DEM point",
                 {"S mm", "p mm", "S/p", "DEM F_N kN", "DEM F_R kN", "DEM SE kWh/m³", "CFM SE kWh/m³", "ΔSE %",
                  "ΔF_N %", "DEM feasible"},
                 {}};
  for (const auto& p : optimum.at("dem_points")) {
    const auto& d = p.at("dem");
    t2.rows.push_back(
        {num(d.at("spacing_mm")), num(d.at("penetration_mm")), num(d.at("spacing_to_penetration")),
         num(d.at("normal_kN")), num(d.at("rolling_kN")), num(d.at("specific_energy_kWh_m3")),
         num(p.at("cfm").at("specific_energy_kWh_m3")), num(p.at("dem_minus_cfm_percent").at("specific_energy"), 3),
         num(p.at("dem_minus_cfm_percent").at("normal"), 3), p.at("dem_feasible").get<bool>() ? "yes" : "no"});
  }
  dp.tables.push_back(t2);
  const auto& sum = optimum.at("dem_minus_cfm_percent");
  dp.paragraphs.push_back(
      "DEM − CFM over these " + std::to_string(sum.at("points").get<std::size_t>()) + " points: SE " +
      num(sum.at("specific_energy").at("mean"), 3) + " % on average (|·| " +
      num(sum.at("specific_energy").at("mean_absolute"), 3) + " %, from " +
      num(sum.at("specific_energy").at("min"), 3) + " to " + num(sum.at("specific_energy").at("max"), 3) + " %); F_N " +
      num(sum.at("normal").at("mean"), 3) + " %; F_R " + num(sum.at("rolling").at("mean"), 3) + " %.");
  if (history) add_force_history(*history, dp, figures);
  return dp;
}

/// Every DEM evaluation the study has, for the plots: the sweep's, then the optimum's.
Json study_dem_points(const Json& sweep, const Json& optimum, bool has_sweep, bool has_optimum) {
  Json dem_points = Json::array();
  if (has_sweep)
    for (const auto& p : sweep.at("points"))
      if (p.contains("dem")) dem_points.push_back(p.at("dem"));
  if (has_optimum)
    for (const auto& p : optimum.at("dem_points")) dem_points.push_back(p.at("dem"));
  return dem_points;
}

/// The sweep's plot data: its CFM points and the study's DEM points.
struct SweepData {
  std::vector<double> spacings, penetrations;
  std::string by_spacing, by_penetration;  ///< CFM: one block per spacing (plots against p), one per penetration
  std::string dem;                         ///< empty without DEM points
};

SweepData sweep_data(const Json& pts, const Json& dem_points, Plotter& plotter) {
  SweepData d;
  d.spacings = distinct(pts, "spacing_mm");
  d.penetrations = distinct(pts, "penetration_mm");
  std::ostringstream by_s, by_p;
  for (double s : d.spacings) {
    for (const auto& p : pts)
      if (p.at("spacing_mm").get<double>() == s) by_s << data_row(p.at("cfm"));
    by_s << "\n\n";
  }
  for (double pv : d.penetrations) {
    for (const auto& p : pts)
      if (p.at("penetration_mm").get<double>() == pv) by_p << data_row(p.at("cfm"));
    by_p << "\n\n";
  }
  d.by_spacing = plotter.data("cfm_by_spacing", by_s.str());
  d.by_penetration = plotter.data("cfm_by_penetration", by_p.str());
  std::string dem_text;
  for (const auto& e : dem_points) dem_text += data_row(e);
  d.dem = dem_text.empty() ? "" : plotter.data("dem_points", dem_text);
  return d;
}

/// Figs. 17, 18, 20–22: forces and SE against p, S and S/p, one CFM curve per spacing or
/// penetration, the DEM points as black dots.
void add_sweep_figures(ReportSection& sw, const SweepData& d, Figures& figures) {
  auto series = [&](const std::string& file, const std::vector<double>& groups, int column_x, int column_y,
                    const char* group_name) {
    std::string b;
    for (std::size_t i = 0; i < groups.size(); ++i)
      b += std::string(i ? ", " : "plot ") + "'" + file + "' index " + std::to_string(i) + " using " +
           std::to_string(column_x) + ":" + std::to_string(column_y) + " with linespoints pt 6 ps 0.6 title 'CFM " +
           group_name + " " + label_mm(groups[i]) + "'";
    if (!d.dem.empty())
      b += ", '" + d.dem + "' using " + std::to_string(column_x) + ":" + std::to_string(column_y) +
           " with points pt 7 ps 1.2 lc rgb 'black' title 'DEM'";
    return b;
  };
  struct Fig {
    const char* name;
    const char* title;
    const char* xlabel;
    const char* ylabel;
    bool against_p;
    int y;
    const char* caption;
  };
  const Fig figs[] = {
      {"rolling_vs_penetration", "Rolling force against penetration (Fig. 17)", "penetration p [mm]", "F_R [kN]", true,
       5, "Rolling force F_R against penetration, one CFM curve per spacing; DEM cuts as black dots (paper Fig. 17)."},
      {"normal_vs_penetration", "Normal force against penetration (Fig. 18)", "penetration p [mm]", "F_N [kN]", true, 4,
       "Normal force F_N against penetration, one CFM curve per spacing; DEM cuts as black dots (paper Fig. 18)."},
      {"rolling_vs_spacing", "Rolling force against spacing (Fig. 20)", "spacing S [mm]", "F_R [kN]", false, 5,
       "Rolling force F_R against spacing, one CFM curve per penetration; DEM cuts as black dots (paper Fig. 20)."},
      {"normal_vs_spacing", "Normal force against spacing (Fig. 21)", "spacing S [mm]", "F_N [kN]", false, 4,
       "Normal force F_N against spacing, one CFM curve per penetration; DEM cuts as black dots (paper Fig. 21)."},
      {"se_vs_ratio", "Specific energy against S/p (Fig. 22)", "S/p", "SE [kWh/m^3]", false, 7,
       "Specific energy SE = F_R/(p S) against S/p, one CFM curve per penetration; DEM cuts as black dots (paper "
       "Fig. 22)."}};
  for (const Fig& f : figs) {
    const std::string b = std::string("set xlabel '") + f.xlabel + "'\nset ylabel '" + f.ylabel + "'\n" +
                          (f.against_p ? series(d.by_spacing, d.spacings, 2, f.y, "S =")
                                       : series(d.by_penetration, d.penetrations,
                                                std::string(f.name) == "se_vs_ratio" ? 3 : 1, f.y, "p ="));
    figures.add(sw, figures.plotter.plot(f.name, f.title, b), f.caption);
  }
}

/// Figs. 23–27: DEM against CFM, SE against S/p, one plot per penetration.
void add_ratio_figures(ReportSection& sw, const SweepData& d, const Json& dem_points, Figures& figures) {
  int fig_number = 23;
  for (std::size_t i = 0; i < d.penetrations.size(); ++i, ++fig_number) {
    const double pv = d.penetrations[i];
    std::string dem_at;
    for (const auto& e : dem_points)
      if (std::abs(e.at("penetration_mm").get<double>() - pv) < 1e-9) dem_at += data_row(e);
    std::string b = "set xlabel 'S/p'\nset ylabel 'SE [kWh/m^3]'\nplot '" + d.by_penetration + "' index " +
                    std::to_string(i) + " using 3:7 with linespoints pt 6 title 'CFM'";
    if (!dem_at.empty()) {
      const std::string f = figures.plotter.data("dem_p" + short_number(pv), dem_at);
      b += ", '" + f + "' using 3:7 with points pt 7 ps 1.3 lc rgb 'black' title 'DEM'";
    }
    const std::string name = "se_vs_ratio_p" + short_number(pv);
    const std::string fig = fig_number <= 27 ? " (Fig. " + std::to_string(fig_number) + ")" : "";
    figures.add(
        sw, figures.plotter.plot(name, "SE against S/p at p = " + label_mm(pv) + fig, b),
        "DEM against CFM at p = " + label_mm(pv) + fig + (dem_at.empty() ? ": no DEM cut at this penetration." : "."));
  }
}

/// The sweep's points as a table (CFM, and DEM when the sweep ran it) and the DEM − CFM summary.
void add_sweep_table(ReportSection& sw, const Json& sweep) {
  const Json& pts = sweep.at("points");
  ReportTable t{"Sweep (CFM" + std::string(sweep.at("inputs").at("fidelity") != "cfm" ? " and DEM" : "") + ")",
                {"S mm", "p mm", "S/p", "CFM F_N kN", "CFM F_R kN", "CFM SE kWh/m³"},
                {}};
  const bool dem_sweep = !pts.empty() && pts.front().contains("dem");
  if (dem_sweep)
    for (const char* h : {"DEM F_N kN", "DEM F_R kN", "DEM F_S kN", "DEM SE kWh/m³", "ΔSE %"}) t.header.push_back(h);
  for (const auto& p : pts) {
    const auto& c = p.at("cfm");
    std::vector<std::string> row{
        num(p.at("spacing_mm")), num(p.at("penetration_mm")), num(p.at("spacing_to_penetration")),
        num(c.at("normal_kN")),  num(c.at("rolling_kN")),     num(c.at("specific_energy_kWh_m3"))};
    if (p.contains("dem")) {
      const auto& d = p.at("dem");
      for (const char* k : {"normal_kN", "rolling_kN", "side_kN", "specific_energy_kWh_m3"})
        row.push_back(num(d.at(k)));
      row.push_back(num(p.at("dem_minus_cfm_percent").at("specific_energy"), 3));
    }
    t.rows.push_back(row);
  }
  sw.tables.push_back(t);
  const auto& sum = sweep.at("dem_minus_cfm_percent");
  if (sum.at("points").get<std::size_t>() > 0)
    sw.paragraphs.push_back("DEM − CFM across the sweep (" + std::to_string(sum.at("points").get<std::size_t>()) +
                            " points): SE " + num(sum.at("specific_energy").at("mean"), 3) + " % on average (|·| " +
                            num(sum.at("specific_energy").at("mean_absolute"), 3) + " %), F_N " +
                            num(sum.at("normal").at("mean"), 3) + " %, F_R " + num(sum.at("rolling").at("mean"), 3) +
                            " %.");
  else
    sw.paragraphs.push_back("The sweep ran the CFM only; the DEM cuts of the study are the black dots.");
}

/// The sweep plots (Figs. 17, 18, 20–27) and its table.
ReportSection sweep_section(const Json& sweep, const Json& dem_points, Figures& figures) {
  ReportSection sw{"Sweep: forces and specific energy against spacing and penetration", {}, "", {}, {}};
  const SweepData d = sweep_data(sweep.at("points"), dem_points, figures.plotter);
  add_sweep_figures(sw, d, figures);
  add_ratio_figures(sw, d, dem_points, figures);
  add_sweep_table(sw, sweep);
  return sw;
}

Json write_checked_report(const fs::path& dir, const char* command, const Json& sweep, const Json& optimum,
                          bool has_sweep, bool has_optimum, const std::optional<std::string>& history);

/// results.json: the report's files and plots, every table, and the study's own files.
Json results_json(const ReportDocument& doc, const Json& plots, const Json& sweep, const Json& optimum, bool has_sweep,
                  bool has_optimum) {
  Json results;
  results["report"] = {{"html", "report.html"}, {"markdown", "report.md"}, {"plots", plots}};
  Json tables = Json::array();
  for (const auto& s : doc.sections)
    for (const auto& t : s.tables)
      tables.push_back({{"section", s.title}, {"title", t.title}, {"header", t.header}, {"rows", t.rows}});
  results["tables"] = tables;
  if (has_sweep) results["sweep"] = sweep;
  if (has_optimum) results["optimum"] = optimum;
  return results;
}

}  // namespace

Json write_design_report(const fs::path& dir, const char* command) {
  const fs::path sweep_file = dir / kSweepFile, optimum_file = dir / kOptimumFile;
  const bool has_sweep = fs::exists(sweep_file), has_optimum = fs::exists(optimum_file);
  if (!has_sweep && !has_optimum)
    throw InputError("--in = " + dir.string() + " is not allowed: it holds neither " + kSweepFile + " nor " +
                     kOptimumFile + " (run tbm design, tbm sweep or tbm optimize with --out there first).");
  const Json sweep = has_sweep ? read_json(sweep_file) : Json();
  const Json optimum = has_optimum ? read_json(optimum_file) : Json();
  // What the report trusts is checked before it writes anything.
  if (has_sweep) check_study_file(sweep, sweep_file);
  if (has_optimum) check_study_file(optimum, optimum_file);
  try {
    const std::optional<std::string> history = has_optimum ? optimum_force_history(dir, optimum) : std::nullopt;
    return write_checked_report(dir, command, sweep, optimum, has_sweep, has_optimum, history);
  } catch (const nlohmann::json::exception& e) {  // a shape the checks above do not cover
    throw InputError("--in = " + dir.string() + " is not allowed: its study files do not have the shape tbm writes (" +
                     e.what() + ").");
  }
}

namespace {

Json write_checked_report(const fs::path& dir, const char* command, const Json& sweep, const Json& optimum,
                          bool has_sweep, bool has_optimum, const std::optional<std::string>& history) {
  const Json& inputs = has_optimum ? optimum.at("inputs") : sweep.at("inputs");
  Figures figures{Plotter(dir)};
  ReportDocument doc;
  doc.title = "TBM cutterhead design study";

  doc.sections.push_back(inputs_section(inputs));
  if (inputs.contains("material")) doc.sections.push_back(calibration_section(inputs, inputs.at("material")));
  const Json dem_points = study_dem_points(sweep, optimum, has_sweep, has_optimum);
  if (has_optimum) {
    doc.sections.push_back(optimum_section(optimum));
    doc.sections.push_back(machine_section(inputs, optimum, figures));
    if (!optimum.at("dem_points").empty()) doc.sections.push_back(dem_points_section(history, optimum, figures));
  }
  if (has_sweep) doc.sections.push_back(sweep_section(sweep, dem_points, figures));

  write_file_atomically(dir / "report.md", render_markdown(doc));
  write_file_atomically(dir / "report.html", render_html(doc));
  Json results = results_json(doc, figures.list, sweep, optimum, has_sweep, has_optimum);
  write_file_atomically(dir / "results.json", results.dump(2) + "\n");
  std::fprintf(stderr, "tbm %s: report written: %s (and report.md, results.json, %zu plots)\n", command,
               (dir / "report.html").string().c_str(), figures.list.size());
  return results;
}

}  // namespace

}  // namespace tbmdem::app
