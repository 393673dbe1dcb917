// VTK output (DESIGN.md "Outputs"): the files are read back here by a reader of
// the test's own (XML head, raw appended block) and checked against the engine's
// state: sphere fields against the Simulation and against damage counted
// independently, cracks against broken_bonds(), the cutter's surface against the
// exact profile (every vertex on it, every triangle facing out, the surface closed
// and consistently wound, its volume that of the ring), the .pvd as well-formed XML
// naming files that exist, and unwritable paths refused. SI units throughout.
#include "tbmdem/io/vtk_output.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "tbmdem/laws/contact_laws.hpp"
#include "tbmdem/models/preset_files.hpp"
#include "tbmdem/models/validation.hpp"
#include "tbmdem/scenes/benchmark_scene.hpp"
#include "tbmdem/tools/disc_cutter_tool.hpp"

namespace vtk_output_test {  // each suite in its own namespace: the suites are compiled in batches

using namespace tbmdem::dem;
using tbmdem::InputError;
namespace fs = std::filesystem;

namespace {

constexpr double kTwoPi = 6.283185307179586476925;
constexpr double kDeg = kTwoPi / 360.0;

// ---------------------------------------------------------------------------
// A minimal reader of VTK XML PolyData with one raw appended block.

struct Array {
  std::string type;
  int components = 1;
  std::size_t tuples_attribute = 0;  // NumberOfTuples, if given
  std::vector<double> values;        // every type, as double
  std::vector<std::int64_t> ints;    // integer types, exact
  std::size_t tuples() const { return values.size() / std::size_t(components); }
  Eigen::Vector3d vec(std::size_t k) const { return {values[3 * k], values[3 * k + 1], values[3 * k + 2]}; }
};

struct Vtp {
  std::map<std::string, std::string> file_attributes;   // of <VTKFile>
  std::map<std::string, std::string> piece_attributes;  // of <Piece>
  std::map<std::string, std::string> point_data_attributes;
  std::map<std::string, std::map<std::string, Array>> sections;  // section → name → array
  std::size_t count(const char* key) const { return std::stoul(piece_attributes.at(key)); }
  const Array& array(const std::string& section, const std::string& name) const {
    const auto s = sections.find(section);
    if (s == sections.end()) throw std::runtime_error("no section " + section);
    const auto a = s->second.find(name);
    if (a == s->second.end()) throw std::runtime_error("no array " + name + " in " + section);
    return a->second;
  }
};

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// One XML tag, "<name a=\"v\" ...>", "<name .../>" or "</name>", parsed strictly.
struct Tag {
  std::string name;
  bool closing = false, empty = false;
  std::map<std::string, std::string> attributes;
};

bool is_name_char(char c, bool first) {
  const auto u = static_cast<unsigned char>(c);
  return std::isalpha(u) || c == '_' || (!first && (std::isdigit(u) || c == '.' || c == '-'));
}

/// False if `text` (from '<' to '>') is not a well-formed tag: names, quoted
/// attribute values with no '<' and only the five predefined entities.
bool parse_tag(const std::string& text, Tag& out) {
  out = Tag{};
  if (text.size() < 3 || text.front() != '<' || text.back() != '>') return false;
  std::size_t k = 1, end = text.size() - 1;
  if (text[k] == '/') out.closing = true, ++k;
  if (end > k && text[end - 1] == '/') out.empty = true, --end;
  const std::size_t start = k;
  while (k < end && is_name_char(text[k], k == start)) ++k;
  if (k == start) return false;
  out.name = text.substr(start, k - start);
  while (true) {
    const std::size_t space = k;
    while (k < end && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
    if (k == end) break;
    if (k == space) return false;  // attributes are separated by white space
    const std::size_t a = k;
    while (k < end && is_name_char(text[k], k == a)) ++k;
    if (k == a || k + 1 >= end || text[k] != '=' || text[k + 1] != '"') return false;
    const std::size_t v = k + 2, close = text.find('"', v);
    if (close == std::string::npos || close >= end) return false;
    const std::string value = text.substr(v, close - v);
    if (value.find('<') != std::string::npos) return false;
    for (std::size_t amp = value.find('&'); amp != std::string::npos; amp = value.find('&', amp + 1)) {
      bool entity = false;
      for (const std::string e : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"})
        entity |= value.compare(amp, e.size(), e) == 0;
      if (!entity) return false;
    }
    if (!out.attributes.emplace(text.substr(a, k - a), value).second) return false;  // no repeats
    k = close + 1;
  }
  return !(out.closing && (out.empty || !out.attributes.empty()));
}

std::map<std::string, std::string> attributes(const std::string& tag) {
  Tag t;
  if (!parse_tag(tag, t)) throw std::runtime_error("malformed tag " + tag);
  return t.attributes;
}

template <class T>
void decode(const std::string& blob, std::size_t at, std::size_t count, Array& a, bool integer) {
  for (std::size_t k = 0; k < count; ++k) {
    T v;
    std::memcpy(&v, blob.data() + at + k * sizeof(T), sizeof(T));
    a.values.push_back(double(v));
    if (integer) a.ints.push_back(std::int64_t(v));
  }
}

std::size_t type_size(const std::string& type) {
  if (type == "Float64" || type == "Int64" || type == "UInt64") return 8;
  if (type == "Float32" || type == "Int32" || type == "UInt32") return 4;
  if (type == "UInt8" || type == "Int8") return 1;
  throw std::runtime_error("unexpected type " + type);
}

Vtp read_vtp(const fs::path& path) {
  const std::string text = read_all(path);
  const std::string marker = "<AppendedData encoding=\"raw\">";
  const std::size_t appended = text.find(marker);
  if (appended == std::string::npos) throw std::runtime_error("no raw appended block");
  const std::size_t underscore = text.find('_', appended + marker.size());
  if (underscore == std::string::npos) throw std::runtime_error("no _ before the appended data");
  for (std::size_t k = appended + marker.size(); k < underscore; ++k)
    if (!std::isspace(static_cast<unsigned char>(text[k]))) throw std::runtime_error("text before _");
  const std::string head = text.substr(0, appended);
  const std::string blob = text.substr(underscore + 1);

  Vtp vtp;
  std::string section;
  std::size_t blob_used = 0;
  std::vector<std::pair<std::size_t, std::size_t>> extents;  // (offset, bytes incl. header)
  for (std::size_t at = head.find('<'); at != std::string::npos; at = head.find('<', at + 1)) {
    const std::size_t end = head.find('>', at);
    const std::string tag = head.substr(at, end - at + 1);
    if (tag.rfind("<?", 0) == 0 || tag.rfind("<!--", 0) == 0) continue;
    Tag parsed;
    if (!parse_tag(tag, parsed)) throw std::runtime_error("bad tag " + tag);
    const std::string name = parsed.name;
    const bool closing = parsed.closing;
    if (name == "VTKFile" && !closing) vtp.file_attributes = attributes(tag);
    if (name == "Piece" && !closing) vtp.piece_attributes = attributes(tag);
    if (name == "PointData" && !closing) vtp.point_data_attributes = attributes(tag);
    if (name == "FieldData" || name == "PointData" || name == "CellData" || name == "Points" || name == "Verts" ||
        name == "Polys" || name == "Lines" || name == "Strips")
      section = closing || parsed.empty ? "" : name;
    if (name != "DataArray") continue;
    auto attr = attributes(tag);
    if (attr.at("format") != "appended") throw std::runtime_error("not appended");
    Array a;
    a.type = attr.at("type");
    if (attr.count("NumberOfComponents")) a.components = std::stoi(attr.at("NumberOfComponents"));
    if (attr.count("NumberOfTuples")) a.tuples_attribute = std::stoul(attr.at("NumberOfTuples"));
    const std::size_t offset = std::stoul(attr.at("offset"));
    std::uint64_t bytes = 0;
    std::memcpy(&bytes, blob.data() + offset, sizeof bytes);
    const std::size_t size = type_size(a.type);
    if (bytes % size != 0 || offset + 8 + bytes > blob.size()) throw std::runtime_error("bad block size");
    const std::size_t count = bytes / size, at_data = offset + 8;
    if (a.type == "Float64")
      decode<double>(blob, at_data, count, a, false);
    else if (a.type == "Int32")
      decode<std::int32_t>(blob, at_data, count, a, true);
    else if (a.type == "Int64")
      decode<std::int64_t>(blob, at_data, count, a, true);
    else if (a.type == "UInt8")
      decode<std::uint8_t>(blob, at_data, count, a, true);
    else if (a.type == "UInt32")
      decode<std::uint32_t>(blob, at_data, count, a, true);
    else if (a.type == "UInt64")
      decode<std::uint64_t>(blob, at_data, count, a, true);
    else
      throw std::runtime_error("unread type " + a.type);
    if (count % std::size_t(a.components) != 0) throw std::runtime_error("partial tuple");
    extents.push_back({offset, 8 + bytes});
    blob_used += 8 + bytes;
    if (section.empty()) throw std::runtime_error("DataArray outside a section");
    vtp.sections[section][attr.at("Name")] = std::move(a);
  }
  // The blocks tile the appended data exactly, and the file closes right after.
  std::sort(extents.begin(), extents.end());
  std::size_t next = 0;
  for (const auto& [offset, bytes] : extents) {
    if (offset != next) throw std::runtime_error("gap or overlap in the appended block");
    next = offset + bytes;
  }
  if (blob.substr(blob_used) != "\n  </AppendedData>\n</VTKFile>\n") throw std::runtime_error("bad trailer");
  return vtp;
}

/// Checks what every file of ours shares: header, counts matching each array.
void expect_well_formed(const Vtp& vtp) {
  EXPECT_EQ(vtp.file_attributes.at("type"), "PolyData");
  EXPECT_EQ(vtp.file_attributes.at("header_type"), "UInt64");
  const std::uint16_t probe = 1;
  const bool little = *reinterpret_cast<const std::uint8_t*>(&probe) == 1;
  EXPECT_EQ(vtp.file_attributes.at("byte_order"), little ? "LittleEndian" : "BigEndian");
  const std::size_t n = vtp.count("NumberOfPoints");
  EXPECT_EQ(vtp.array("Points", "Points").components, 3);
  EXPECT_EQ(vtp.array("Points", "Points").tuples(), n);
  if (vtp.sections.count("PointData")) {
    for (const auto& [name, a] : vtp.sections.at("PointData")) EXPECT_EQ(a.tuples(), n) << name;
  }
  for (const char* cells : {"Verts", "Polys"}) {
    const std::string key = std::string("NumberOf") + cells;
    const std::size_t count = vtp.count(key.c_str());
    if (count == 0) continue;
    const Array& offsets = vtp.array(cells, "offsets");
    const Array& connectivity = vtp.array(cells, "connectivity");
    ASSERT_EQ(offsets.tuples(), count) << cells;
    EXPECT_EQ(std::size_t(offsets.ints.back()), connectivity.tuples()) << cells;
    for (std::int64_t v : connectivity.ints) {
      EXPECT_GE(v, 0);
      EXPECT_LT(std::size_t(v), n);
    }
  }
}

// ---------------------------------------------------------------------------
// A small XML well-formedness check (tags balanced, attributes quoted, no stray text).

bool well_formed_xml(const std::string& text, std::string& why) {
  std::vector<std::string> open;
  std::size_t at = 0;
  bool root_seen = false;
  while (at < text.size()) {
    if (text[at] != '<') {
      if (!std::isspace(static_cast<unsigned char>(text[at]))) return why = "text outside a tag", false;
      ++at;
      continue;
    }
    if (text.compare(at, 4, "<!--") == 0) {
      const std::size_t end = text.find("-->", at);
      if (end == std::string::npos) return why = "open comment", false;
      at = end + 3;
      continue;
    }
    const std::size_t end = text.find('>', at);
    if (end == std::string::npos) return why = "open tag", false;
    const std::string tag = text.substr(at, end - at + 1);
    at = end + 1;
    if (tag.rfind("<?", 0) == 0) continue;
    Tag t;
    if (!parse_tag(tag, t)) return why = "malformed tag " + tag, false;
    if (t.closing) {
      if (open.empty() || open.back() != t.name) return why = "unbalanced " + tag, false;
      open.pop_back();
    } else {
      if (open.empty() && root_seen) return why = "two roots", false;
      root_seen = true;
      if (!t.empty) open.push_back(t.name);
    }
  }
  if (!open.empty()) return why = "unclosed " + open.back(), false;
  return root_seen || (why = "no root", false);
}

std::string xml_unescaped(std::string s) {
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}}) {
    for (std::size_t k = s.find(from); k != std::string::npos; k = s.find(from, k + to.size()))
      s.replace(k, from.size(), to);
  }
  return s;
}

/// (timestep, file) of every DataSet of a .pvd.
std::vector<std::pair<double, std::string>> read_pvd(const fs::path& path) {
  const std::string text = read_all(path);
  std::vector<std::pair<double, std::string>> out;
  for (std::size_t at = text.find("<DataSet "); at != std::string::npos; at = text.find("<DataSet ", at + 1)) {
    const auto attr = attributes(text.substr(at, text.find('>', at) - at + 1));
    out.push_back({std::stod(attr.at("timestep")), xml_unescaped(attr.at("file"))});
  }
  return out;
}

bool have_xmllint() { return std::system("command -v xmllint > /dev/null 2>&1") == 0; }

// ---------------------------------------------------------------------------

/// A fresh folder per test, removed at the end.
struct TempFolder {
  fs::path path;
  explicit TempFolder(const std::string& name)
      : path(fs::temp_directory_path() / ("tbmdem_vtk_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

/// The benchmark block with ~500 spheres, its platen fast, run until bonds broke.
struct BrokenScene {
  BenchmarkScene scene;
  ParticleFieldsReference reference;
  std::vector<Eigen::Vector3d> initial;  // the test's own copy
  Simulation& sim() { return *scene.simulation; }
};

BrokenScene& broken_scene() {
  static BrokenScene s = [] {
    BrokenScene b;
    BenchmarkSceneOptions o;
    o.particles = 500;
    o.platen_speed = 1.0;
    b.scene = build_benchmark_scene(o);
    Simulation& sim = *b.scene.simulation;
    b.reference = capture_particle_reference(sim);
    for (std::size_t i = 0; i < sim.size(); ++i) b.initial.push_back(sim.position(i));
    while (sim.bond_counts().broken() < 20 && sim.step() < 40000) sim.run(20);
    return b;
  }();
  return s;
}

/// A small bonded cubic lattice (spacing 2r), its bottom layer fixed: a scene
/// that costs nothing to build, for the tests that need no breakage.
std::unique_ptr<Simulation> lattice_block(int nx, int ny, int nz) {
  const double r = 2.7e-3;
  std::vector<SphereSpec> spheres;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        SphereSpec s;
        s.position = Eigen::Vector3d(2 * r * i, 2 * r * j, -2 * r * k);
        s.radius = r;
        s.density = kGraniteDensity;
        s.motion = k == nz - 1 ? Motion::Fixed : Motion::Free;
        s.velocity = Eigen::Vector3d(0.01 * i, 0.0, -0.02 * k);
        spheres.push_back(s);
      }
  auto sim = std::make_unique<Simulation>(spheres, benchmark_granite_law());
  sim->bond_pairs_within(kDefaultBondRange);
  return sim;
}

ContactLawPtr cutter_law() { return make_frictional_contact_law({60e9, 0.3, 0.2}, {0.0}); }

/// Cutter shapes: the 17-inch preset from its file and degenerate profiles.
struct CutterCase {
  std::string label;
  DiscCutterProfile profile;
};

std::vector<CutterCase> cutter_cases() {
  const auto preset =
      tbmdem::models::load_disc_cutter(fs::path(TBMDEM_SOURCE_DIR) / "data/cutters/ccs_17in_432mm.toml");
  return {
      {"17-inch preset", DiscCutterTool::profile_from(preset)},
      {"sharp corners (r_f = 0)", DiscCutterProfile(0.216, 0.019, 0.0, 20.0 * kDeg, 0.060)},
      {"semicircular tip (r_f = T/2, alpha = 0)", DiscCutterProfile(0.216, 0.019, 0.0095, 0.0, 0.060)},
      {"plain disc (r_f = 0, alpha = 0)", DiscCutterProfile(0.216, 0.019, 0.0, 0.0, 0.060)},
      {"steep flanks (alpha = 60 deg)", DiscCutterProfile(0.2415, 0.025, 0.005, 60.0 * kDeg, 0.030)},
  };
}

/// Volume of the ring from its half-width, ∫ 2πρ · 2 w(R − ρ) dρ (midpoint rule).
double ring_volume(const DiscCutterProfile& p) {
  const int n = 200000;
  const double R = p.max_radius(), h = R / n;
  double v = 0.0;
  for (int k = 0; k < n; ++k) {
    const double rho = (k + 0.5) * h;
    v += kTwoPi * rho * 2.0 * p.half_width_at(R - rho) * h;
  }
  return v;
}

}  // namespace

// ---------------------------------------------------------------------------

TEST(VtkOutput, ParticlesRoundTripTheSimulationState) {
  BrokenScene& b = broken_scene();
  Simulation& sim = b.sim();
  ASSERT_GT(sim.bond_counts().broken(), 0u) << "the platen broke no bond";
  const std::size_t n = sim.size();
  TempFolder dir("particles");
  const fs::path file = dir.path / "a" / "b" / "particles.vtp";  // parent folders do not exist yet
  write_particles_vtk(file, sim, b.reference);
  const Vtp vtp = read_vtp(file);
  expect_well_formed(vtp);
  EXPECT_EQ(vtp.file_attributes.at("version"), "1.0");
  ASSERT_EQ(vtp.count("NumberOfPoints"), n);
  EXPECT_EQ(vtp.count("NumberOfVerts"), n);
  EXPECT_EQ(vtp.count("NumberOfPolys"), 0u);
  EXPECT_EQ(vtp.point_data_attributes.at("Scalars"), "damage");

  // Each array: its type and component count.
  const std::vector<std::tuple<std::string, std::string, int>> expected{
      {"radius", "Float64", 1}, {"displacement", "Float64", 3}, {"velocity", "Float64", 3},
      {"damage", "Float64", 1}, {"broken_bonds", "Int32", 1},   {"initial_bonds", "Int32", 1},
      {"detached", "UInt8", 1}, {"motion", "UInt8", 1},         {"sphere_id", "UInt32", 1}};
  ASSERT_EQ(vtp.sections.at("PointData").size(), expected.size());
  for (const auto& [name, type, components] : expected) {
    const Array& a = vtp.array("PointData", name);
    EXPECT_EQ(a.type, type) << name;
    EXPECT_EQ(a.components, components) << name;
  }
  EXPECT_EQ(vtp.array("FieldData", "TimeValue").values, std::vector<double>{sim.time()});
  EXPECT_EQ(vtp.array("FieldData", "TimeValue").tuples_attribute, 1u);
  EXPECT_EQ(vtp.array("FieldData", "step").ints, std::vector<std::int64_t>{std::int64_t(sim.step())});

  // Damage counted here, independently: initial bonds by the bonding rule on the
  // initial centres (d < range·(r_i + r_j)), broken ones from broken_bonds().
  std::vector<std::uint32_t> initial(n, 0), broken(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const Eigen::Vector3d d = b.initial[j] - b.initial[i];
      if (d.norm() < kDefaultBondRange * (sim.radius(i) + sim.radius(j))) ++initial[i], ++initial[j];
    }
  for (const BrokenBond& bond : sim.broken_bonds()) ++broken[bond.sphere_a], ++broken[bond.sphere_b];
  std::size_t initial_sum = 0, broken_sum = 0, damaged = 0;
  for (std::size_t i = 0; i < n; ++i) initial_sum += initial[i], broken_sum += broken[i];
  EXPECT_EQ(initial_sum, 2 * b.scene.bonds);
  EXPECT_EQ(broken_sum, 2 * sim.bond_counts().broken());
  EXPECT_EQ(b.reference.initial_bonds, initial);

  const Array &points = vtp.array("Points", "Points"), &radius = vtp.array("PointData", "radius"),
              &displacement = vtp.array("PointData", "displacement"), &velocity = vtp.array("PointData", "velocity"),
              &damage = vtp.array("PointData", "damage"), &lost = vtp.array("PointData", "broken_bonds"),
              &had = vtp.array("PointData", "initial_bonds"), &detached = vtp.array("PointData", "detached"),
              &motion = vtp.array("PointData", "motion"), &id = vtp.array("PointData", "sphere_id");
  const Array& verts = vtp.array("Verts", "connectivity");
  const Array& vert_offsets = vtp.array("Verts", "offsets");
  std::size_t detached_count = 0, motions[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(points.vec(i), sim.position(i)) << i;  // binary: exact
    EXPECT_EQ(radius.values[i], sim.radius(i)) << i;
    EXPECT_EQ(displacement.vec(i), Eigen::Vector3d(sim.position(i) - b.initial[i])) << i;
    EXPECT_EQ(velocity.vec(i), sim.velocity(i)) << i;
    EXPECT_GE(damage.values[i], 0.0);
    EXPECT_LE(damage.values[i], 1.0);
    const double expected_damage = initial[i] > 0 ? double(broken[i]) / double(initial[i]) : 0.0;
    EXPECT_EQ(damage.values[i], expected_damage) << i;
    EXPECT_EQ(lost.ints[i], std::int64_t(broken[i])) << i;
    EXPECT_EQ(had.ints[i], std::int64_t(initial[i])) << i;
    EXPECT_EQ(detached.ints[i], initial[i] > 0 && broken[i] == initial[i] ? 1 : 0) << i;
    EXPECT_EQ(motion.ints[i], std::int64_t(sim.motion(i))) << i;
    EXPECT_EQ(id.ints[i], std::int64_t(i));
    EXPECT_EQ(verts.ints[i], std::int64_t(i));
    EXPECT_EQ(vert_offsets.ints[i], std::int64_t(i + 1));
    damaged += damage.values[i] > 0.0;
    detached_count += detached.ints[i];
    ++motions[motion.ints[i]];
  }
  EXPECT_GT(damaged, 0u);
  EXPECT_GT(motions[0], 0u);  // free, fixed base and prescribed platen all present
  EXPECT_GT(motions[1], 0u);
  EXPECT_GT(motions[2], 0u);
  // The spheres did move: the platen pressed the block down.
  double largest = 0.0;
  for (std::size_t i = 0; i < n; ++i) largest = std::max(largest, displacement.vec(i).norm());
  EXPECT_GT(largest, 0.0);

  // Size: 110 bytes a sphere plus the head.
  const std::size_t bytes = fs::file_size(file);
  EXPECT_GE(bytes, 110 * n);
  EXPECT_LE(bytes, 110 * n + 4096);
  std::printf(
      "[ size     ] %zu spheres: %zu bytes (%.1f kB per 1,000 spheres), %zu damaged, %zu detached, %zu "
      "broken bonds\n",
      n, bytes, double(bytes) / double(n), damaged, detached_count, sim.broken_bonds().size());
}

TEST(VtkOutput, DetachedSpheresAreThoseThatLostEveryBond) {
  BrokenScene& b = broken_scene();
  Simulation& sim = b.sim();
  const std::size_t n = sim.size();
  // Press on until some sphere has lost all its bonds.
  auto detached_now = [&] {
    const auto broken = broken_bonds_per_sphere(sim);
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i)
      count += b.reference.initial_bonds[i] > 0 && broken[i] == b.reference.initial_bonds[i];
    return count;
  };
  while (detached_now() < 3 && sim.step() < 40000) sim.run(100);
  ASSERT_GE(detached_now(), 3u);
  TempFolder dir("detached");
  const fs::path file = dir.path / "particles.vtp";
  write_particles_vtk(file, sim, b.reference);
  const Vtp vtp = read_vtp(file);
  const Array &detached = vtp.array("PointData", "detached"), &damage = vtp.array("PointData", "damage"),
              &had = vtp.array("PointData", "initial_bonds");
  std::vector<std::uint32_t> broken(n, 0);
  for (const BrokenBond& bond : sim.broken_bonds()) ++broken[bond.sphere_a], ++broken[bond.sphere_b];
  std::size_t count = 0, unbonded = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool lost_all = had.ints[i] > 0 && std::int64_t(broken[i]) == had.ints[i];
    EXPECT_EQ(detached.ints[i], lost_all ? 1 : 0) << i;
    EXPECT_EQ(damage.values[i] == 1.0, lost_all) << i;
    if (had.ints[i] == 0) {
      ++unbonded;
      EXPECT_EQ(detached.ints[i], 0) << i;
      EXPECT_EQ(damage.values[i], 0.0) << i;
    }
    count += detached.ints[i];
  }
  EXPECT_EQ(count, detached_now());
  std::printf("[ detached ] %zu of %zu spheres after %llu steps (%zu never bonded)\n", count, n,
              static_cast<unsigned long long>(sim.step()), unbonded);
}

// A flat-joint scene writes joint_damage: per sphere, the mean share of its joints'
// bonded elements that broke (Simulation::partial_damage_per_sphere), so a joint broken
// in part shows before any crack; a law without partial damage writes no such field.
TEST(VtkOutput, FlatJointSceneShowsTheElementDamageOfEverySphere) {
  BenchmarkSceneOptions o;
  o.particles = 500;
  o.platen_speed = 1.0;
  o.law = tbmdem::dem::test::benchmark_flat_joint_law();
  BenchmarkScene scene = build_benchmark_scene(o);
  Simulation& sim = *scene.simulation;
  const auto reference = capture_particle_reference(sim);
  auto partly = [&] {
    for (const DamageCount& c : sim.law_damage_counts())
      if (c.name == "joints partly broken") return c.count;
    return std::uint64_t(0);
  };
  while (partly() < 20 && sim.step() < 40000) sim.run(50);
  ASSERT_GE(partly(), 20u);
  TempFolder dir("joint-damage");
  write_particles_vtk(dir.path / "particles.vtp", sim, reference);
  const Vtp vtp = read_vtp(dir.path / "particles.vtp");
  const Array& damage = vtp.array("PointData", "joint_damage");
  const std::vector<double> expected = sim.partial_damage_per_sphere();
  ASSERT_EQ(damage.values.size(), sim.size());
  std::size_t damaged = 0;
  for (std::size_t i = 0; i < sim.size(); ++i) {
    EXPECT_DOUBLE_EQ(damage.values[i], expected[i]) << i;
    EXPECT_GE(damage.values[i], 0.0);
    EXPECT_LE(damage.values[i], 1.0);
    damaged += damage.values[i] > 0.0 && damage.values[i] < 1.0;
  }
  EXPECT_GT(damaged, 0u);
  EXPECT_TRUE(broken_scene().sim().partial_damage_per_sphere().empty());
}

TEST(VtkOutput, CracksRoundTripTheBrokenBonds) {
  BrokenScene& b = broken_scene();
  Simulation& sim = b.sim();
  const auto& bonds = sim.broken_bonds();
  ASSERT_FALSE(bonds.empty());
  TempFolder dir("cracks");
  const fs::path file = dir.path / "cracks.vtp";
  write_cracks_vtk(file, sim);
  const Vtp vtp = read_vtp(file);
  expect_well_formed(vtp);
  ASSERT_EQ(vtp.count("NumberOfPoints"), bonds.size());
  EXPECT_EQ(vtp.count("NumberOfVerts"), bonds.size());
  const Array &points = vtp.array("Points", "Points"), &mode = vtp.array("PointData", "mode"),
              &step = vtp.array("PointData", "step"), &time = vtp.array("PointData", "time"),
              &a = vtp.array("PointData", "sphere_a"), &bb = vtp.array("PointData", "sphere_b"),
              &radius = vtp.array("PointData", "radius"), &normal = vtp.array("PointData", "normal");
  EXPECT_EQ(mode.type, "UInt8");
  EXPECT_EQ(step.type, "UInt64");
  EXPECT_EQ(normal.components, 3);
  std::size_t modes[3] = {0, 0, 0};
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    const BrokenBond& bond = bonds[k];
    EXPECT_EQ(points.vec(k), bond.position) << k;
    EXPECT_EQ(mode.ints[k], std::int64_t(bond.mode)) << k;
    EXPECT_TRUE(mode.ints[k] == 1 || mode.ints[k] == 2) << k;
    EXPECT_EQ(std::uint64_t(step.ints[k]), bond.step) << k;
    EXPECT_EQ(time.values[k], bond.time) << k;
    EXPECT_LE(time.values[k], sim.time());
    EXPECT_EQ(a.ints[k], std::int64_t(bond.sphere_a));
    EXPECT_EQ(bb.ints[k], std::int64_t(bond.sphere_b));
    EXPECT_EQ(radius.values[k], std::min(sim.radius(bond.sphere_a), sim.radius(bond.sphere_b)));
    const Eigen::Vector3d line = (sim.position(bond.sphere_b) - sim.position(bond.sphere_a)).normalized();
    EXPECT_NEAR((normal.vec(k) - line).norm(), 0.0, 1e-15) << k;
    // The crack lies between its two spheres.
    const Eigen::Vector3d pa = sim.position(bond.sphere_a), pb = sim.position(bond.sphere_b);
    EXPECT_LT((bond.position - pa).norm(), (pb - pa).norm() + 1e-3) << k;
    ++modes[mode.ints[k]];
  }
  EXPECT_EQ(modes[1], sim.bond_counts().broken_tension);
  EXPECT_EQ(modes[2], sim.bond_counts().broken_shear);

  // A scene without broken bonds writes an empty, valid file.
  const auto fresh = lattice_block(3, 3, 2);
  write_cracks_vtk(dir.path / "none.vtp", *fresh);
  const Vtp none = read_vtp(dir.path / "none.vtp");
  expect_well_formed(none);
  EXPECT_EQ(none.count("NumberOfPoints"), 0u);
  EXPECT_EQ(none.array("PointData", "mode").tuples(), 0u);
}

TEST(VtkOutput, CutterSurfaceLiesOnTheProfileFacesOutAndIsClosed) {
  TempFolder dir("cutter");
  for (const CutterCase& c : cutter_cases()) {
    SCOPED_TRACE(c.label);
    const double R = c.profile.max_radius();
    // The pivot of a cut at penetration 6 mm, somewhere along the block.
    const Eigen::Vector3d pivot(0.137, 0.041, R - 0.006);
    const DiscCutterTool tool("cutter", cutter_law(), pivot, c.profile);
    CutterMeshOptions options;
    const fs::path file = dir.path / "cutter.vtp";
    write_cutter_vtk(file, tool, options);
    const Vtp vtp = read_vtp(file);
    expect_well_formed(vtp);
    const std::size_t n = vtp.count("NumberOfPoints"), m = vtp.count("NumberOfPolys");
    EXPECT_EQ(vtp.count("NumberOfVerts"), 0u);
    EXPECT_EQ(vtp.point_data_attributes.at("Normals"), "Normals");
    const Array &points = vtp.array("Points", "Points"), &normals = vtp.array("PointData", "Normals"),
                &azimuth = vtp.array("PointData", "azimuth"), &marker = vtp.array("PointData", "marker");
    const Array &connectivity = vtp.array("Polys", "connectivity"), &offsets = vtp.array("Polys", "offsets");
    ASSERT_EQ(connectivity.tuples(), 3 * m);
    for (std::size_t t = 0; t < m; ++t) ASSERT_EQ(offsets.ints[t], std::int64_t(3 * (t + 1)));

    // Every vertex on the profile; its normal the profile's outward normal there
    // (seen from just outside along it, which also holds at an edge's doubled vertex).
    double worst = 0.0, lowest = INFINITY;
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector3d p = points.vec(k), nk = normals.vec(k);
      worst = std::max(worst, std::abs(tool.closest_point(p).distance));
      EXPECT_NEAR(nk.norm(), 1.0, 1e-12);
      const SurfacePoint out = tool.closest_point(p + 1e-6 * nk);
      EXPECT_GT((-out.normal).dot(nk), 1.0 - 1e-9) << k;
      EXPECT_NEAR((out.point - p).norm(), 0.0, 1e-9) << k;
      EXPECT_GE(azimuth.values[k], 0.0);
      EXPECT_LT(azimuth.values[k], kTwoPi);
      EXPECT_NEAR(marker.values[k], std::cos(options.marker_lobes * azimuth.values[k]), 1e-12);
      lowest = std::min(lowest, (p - tool.lowest_point()).norm());
    }
    EXPECT_LE(worst, 1e-9);
    EXPECT_LE(lowest, 1e-12) << "no vertex at the tip's lowest point";

    // Triangles face out: their normal against the outward normal at the closest
    // profile point of their centroid (the ring is convex: centroids lie inside).
    std::size_t against = 0;
    for (std::size_t t = 0; t < m; ++t) {
      const Eigen::Vector3d p0 = points.vec(connectivity.ints[3 * t]), p1 = points.vec(connectivity.ints[3 * t + 1]),
                            p2 = points.vec(connectivity.ints[3 * t + 2]);
      const Eigen::Vector3d area = (p1 - p0).cross(p2 - p0);
      ASSERT_GT(area.norm(), 0.0) << "degenerate triangle " << t;
      const SurfacePoint sp = tool.closest_point((p0 + p1 + p2) / 3.0);
      if (area.normalized().dot(-sp.normal) <= 0.5) ++against;
    }
    EXPECT_EQ(against, 0u);

    // Closed and consistently wound: with coincident vertices merged, every edge
    // is used exactly once in each direction.
    std::map<std::array<double, 3>, std::int64_t> merged;
    std::vector<std::int64_t> unique(n);
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector3d p = points.vec(k);
      unique[k] = merged.emplace(std::array<double, 3>{p.x(), p.y(), p.z()}, std::int64_t(merged.size())).first->second;
    }
    std::map<std::pair<std::int64_t, std::int64_t>, int> directed;
    for (std::size_t t = 0; t < m; ++t)
      for (int e = 0; e < 3; ++e)
        ++directed[{unique[connectivity.ints[3 * t + e]], unique[connectivity.ints[3 * t + (e + 1) % 3]]}];
    std::size_t bad_edges = 0;
    for (const auto& [edge, count] : directed) {
      const auto reverse = directed.find({edge.second, edge.first});
      if (count != 1 || reverse == directed.end() || reverse->second != 1) ++bad_edges;
    }
    EXPECT_EQ(bad_edges, 0u);

    // Its volume is the ring's (chords of 96 azimuths cut ~0.07 %), and the same
    // about any origin (closed).
    auto volume = [&](const Eigen::Vector3d& origin) {
      double v = 0.0;
      for (std::size_t t = 0; t < m; ++t) {
        const Eigen::Vector3d p0 = points.vec(connectivity.ints[3 * t]) - origin,
                              p1 = points.vec(connectivity.ints[3 * t + 1]) - origin,
                              p2 = points.vec(connectivity.ints[3 * t + 2]) - origin;
        v += p0.dot(p1.cross(p2)) / 6.0;
      }
      return v;
    };
    const double v = volume(pivot), exact = ring_volume(c.profile);
    EXPECT_GT(v, 0.0);
    EXPECT_NEAR(v / exact, 1.0, 2e-3);
    EXPECT_NEAR(volume(pivot + Eigen::Vector3d(0.3, -0.2, 0.1)), v, 1e-9 * exact);
  }
}

TEST(VtkOutput, CutterAzimuthTurnsWithTheSpinAngle) {
  TempFolder dir("spin");
  const auto c = cutter_cases().front();
  const DiscCutterTool tool("cutter", cutter_law(), Eigen::Vector3d(0, 0, 0.21), c.profile);
  CutterMeshOptions options;
  write_cutter_vtk(dir.path / "still.vtp", tool, options);
  options.spin_angle = 0.3;
  write_cutter_vtk(dir.path / "turned.vtp", tool, options);
  const Vtp still = read_vtp(dir.path / "still.vtp"), turned = read_vtp(dir.path / "turned.vtp");
  const Array &p0 = still.array("Points", "Points"), &p1 = turned.array("Points", "Points");
  EXPECT_EQ(p0.values, p1.values);  // the mesh does not turn, its ring-fixed fields do
  const Array &a0 = still.array("PointData", "azimuth"), &a1 = turned.array("PointData", "azimuth");
  std::size_t on_ring = 0;
  for (std::size_t k = 0; k < a0.values.size(); ++k) {
    const Eigen::Vector3d r = p0.vec(k) - tool.pivot();
    if (std::hypot(r.x(), r.z()) == 0.0) continue;  // the axle
    ++on_ring;
    // The azimuth in space: from +z towards +x, right-handed about +y.
    const double space = std::fmod(std::atan2(r.x(), r.z()) + kTwoPi, kTwoPi);
    EXPECT_NEAR(std::remainder(a0.values[k] - space, kTwoPi), 0.0, 1e-9) << k;
    EXPECT_NEAR(std::remainder(a1.values[k] - (space - 0.3), kTwoPi), 0.0, 1e-9) << k;
  }
  EXPECT_GT(on_ring, 0u);
  // Options are checked.
  options.azimuths = 3;
  EXPECT_THROW(write_cutter_vtk(dir.path / "bad.vtp", tool, options), InputError);
}

TEST(VtkOutput, SeriesIsWellFormedXmlNamingExistingFiles) {
  TempFolder dir("series");
  const auto scene = lattice_block(4, 4, 3);
  Simulation& sim = *scene;
  const auto reference = capture_particle_reference(sim);
  std::vector<SeriesEntry> entries;
  for (int frame = 0; frame < 3; ++frame) {
    if (frame > 0) sim.run(20);
    // One file name that needs escaping, one absolute path inside the folder.
    const std::string name = frame == 1 ? "frame & <1>.vtp" : "frame_" + std::to_string(frame) + ".vtp";
    write_particles_vtk(dir.path / "frames" / name, sim, reference);
    const fs::path listed = frame == 2 ? dir.path / "frames" / name : fs::path("frames") / name;
    entries.push_back({sim.time(), listed, 0});
  }
  const fs::path pvd = dir.path / "particles.pvd";
  write_series(pvd, entries);
  const std::string text = read_all(pvd);
  std::string why;
  EXPECT_TRUE(well_formed_xml(text, why)) << why << "\n" << text;
  // The check itself refuses what is not XML.
  for (const char* bad : {"<a><b></a></b>", "<a x=\"1 & 2\"/>", "<a x=1/>", "<a/><b/>", "<a>text</a>", "<a>"})
    EXPECT_FALSE(well_formed_xml(bad, why)) << bad;
  EXPECT_NE(text.find("<VTKFile type=\"Collection\""), std::string::npos);
  const auto sets = read_pvd(pvd);
  ASSERT_EQ(sets.size(), 3u);
  for (std::size_t k = 0; k < sets.size(); ++k) {
    EXPECT_EQ(sets[k].first, entries[k].time);  // shortest round-trip text: exact
    EXPECT_TRUE(fs::path(sets[k].second).is_relative()) << sets[k].second;
    EXPECT_TRUE(fs::exists(dir.path / sets[k].second)) << sets[k].second;
    expect_well_formed(read_vtp(dir.path / sets[k].second));
  }
  EXPECT_GT(sets[2].first, sets[0].first);
  if (have_xmllint()) {
    EXPECT_EQ(std::system(("xmllint --noout '" + pvd.string() + "'").c_str()), 0);
  } else {
    std::printf("[ note     ] xmllint not found: only the test's own XML check ran\n");
  }
  EXPECT_THROW(write_series(pvd, {{NAN, "x.vtp", 0}}), InputError);
  EXPECT_THROW(write_series(pvd, {{0.0, "", 0}}), InputError);
}

TEST(VtkOutput, FrameSeriesWritesFramesAndCollections) {
  TempFolder dir("frames");
  const auto scene = lattice_block(4, 4, 3);
  Simulation& sim = *scene;
  const DiscCutterTool tool("cutter", cutter_law(), Eigen::Vector3d(0, 0, 0.21), cutter_cases().front().profile);
  VtkFrameSeries series(dir.path / "vtk", capture_particle_reference(sim));
  for (int frame = 0; frame < 3; ++frame) {
    if (frame > 0) sim.run(10);
    series.write(sim, &tool, 0.1 * frame);
  }
  EXPECT_EQ(series.frames(), 3u);
  for (const char* kind : {"particles", "cracks", "cutter"}) {
    const fs::path pvd = dir.path / "vtk" / (std::string(kind) + ".pvd");
    std::string why;
    EXPECT_TRUE(well_formed_xml(read_all(pvd), why)) << kind << ": " << why;
    const auto sets = read_pvd(pvd);
    ASSERT_EQ(sets.size(), 3u) << kind;
    for (const auto& [t, f] : sets) {
      EXPECT_TRUE(fs::exists(dir.path / "vtk" / f)) << f;
      EXPECT_EQ(f.rfind(kind, 0), 0u) << f;
    }
    EXPECT_EQ(sets.back().first, sim.time());
  }
  EXPECT_EQ(read_vtp(dir.path / "vtk" / "particles_000002.vtp").count("NumberOfPoints"), sim.size());
}

TEST(VtkOutput, UnwritablePathsAreInputErrors) {
  TempFolder dir("unwritable");
  fs::create_directories(dir.path);
  // A regular file where a folder should be: no one (not even root) can write below it.
  const fs::path blocker = dir.path / "blocker";
  std::ofstream(blocker) << "not a folder\n";
  const auto scene = lattice_block(4, 4, 3);
  const Simulation& sim = *scene;
  const auto reference = capture_particle_reference(sim);
  const DiscCutterTool tool("cutter", cutter_law(), Eigen::Vector3d(0, 0, 0.21), cutter_cases().front().profile);
  const fs::path bad = blocker / "sub" / "file.vtp";
  auto expect_names_path = [&](auto&& attempt) {
    try {
      attempt();
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
    }
  };
  expect_names_path([&] { write_particles_vtk(bad, sim, reference); });
  expect_names_path([&] { write_cracks_vtk(bad, sim); });
  expect_names_path([&] { write_cutter_vtk(bad, tool); });
  expect_names_path([&] { write_series(bad, {{0.0, "a.vtp", 0}}); });
  EXPECT_THROW(write_particles_vtk("", sim, reference), InputError);
  EXPECT_FALSE(fs::exists(blocker / "sub"));
}

TEST(VtkOutput, ReferenceOfAnotherSceneIsRefused) {
  const auto small = lattice_block(4, 4, 3), larger = lattice_block(5, 4, 3);
  TempFolder dir("mismatch");
  const fs::path file = dir.path / "p.vtp";
  try {
    write_particles_vtk(file, *larger, capture_particle_reference(*small));
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(file));
  // A reference without the bonds (captured before bonding) is refused once bonds break.
  BrokenScene& b = broken_scene();
  ParticleFieldsReference unbonded = b.reference;
  std::fill(unbonded.initial_bonds.begin(), unbonded.initial_bonds.end(), 0u);
  EXPECT_THROW(write_particles_vtk(file, b.sim(), unbonded), InputError);
}

}  // namespace vtk_output_test
