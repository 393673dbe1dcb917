#include "tbmdem/io/vtk_output.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <utility>

#include "tbmdem/engine/pair_kinematics.hpp"
#include "tbmdem/models/atomic_write.hpp"
#include "tbmdem/models/validation.hpp"

namespace tbmdem::dem {

namespace {

namespace fs = std::filesystem;

static_assert(std::endian::native == std::endian::little || std::endian::native == std::endian::big,
              "VTK files name one byte order");
constexpr const char* kByteOrder = std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";

template <class T>
constexpr const char* vtk_type() {
  if constexpr (std::is_same_v<T, double>)
    return "Float64";
  else if constexpr (std::is_same_v<T, std::int32_t>)
    return "Int32";
  else if constexpr (std::is_same_v<T, std::int64_t>)
    return "Int64";
  else if constexpr (std::is_same_v<T, std::uint8_t>)
    return "UInt8";
  else if constexpr (std::is_same_v<T, std::uint32_t>)
    return "UInt32";
  else if constexpr (std::is_same_v<T, std::uint64_t>)
    return "UInt64";
  else
    static_assert(sizeof(T) == 0, "no VTK name for this type");
}

/// Shortest decimal text that reads back to the same double.
std::string exact_text(double value) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, r.ptr);
}

std::string xml_escaped(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void require_path(const fs::path& path, std::string_view what) {
  if (path.empty()) throw InputError(std::string(what) + " was given an empty path: it needs a file name.");
}

/// One VTK XML PolyData piece whose arrays all live in one raw appended block.
class PolyDataFile {
 public:
  enum class Section { Field, Point, Points, Verts, Polys };

  template <class T>
  void add(Section section, std::string_view name, int components, const std::vector<T>& values) {
    std::string& xml = text(section);
    xml += "        <DataArray type=\"";
    xml += vtk_type<T>();
    xml += "\" Name=\"" + xml_escaped(name) + "\"";
    if (components != 1) xml += " NumberOfComponents=\"" + std::to_string(components) + "\"";
    if (section == Section::Field) xml += " NumberOfTuples=\"" + std::to_string(values.size() / components) + "\"";
    xml += " format=\"appended\" offset=\"" + std::to_string(blob_.size()) + "\"/>\n";
    const std::uint64_t bytes = values.size() * sizeof(T);
    append_bytes(&bytes, sizeof bytes);
    if (bytes > 0) append_bytes(values.data(), bytes);
  }

  /// A cell section (Verts, Polys) from per-cell point counts laid end to end:
  /// connectivity and offsets, Int32 when they fit, else Int64.
  void add_cells(Section section, const std::vector<std::int64_t>& connectivity,
                 const std::vector<std::int64_t>& offsets) {
    const std::int64_t largest =
        std::max(connectivity.empty() ? 0 : *std::max_element(connectivity.begin(), connectivity.end()),
                 offsets.empty() ? 0 : offsets.back());
    if (largest <= std::numeric_limits<std::int32_t>::max()) {
      add(section, "connectivity", 1, std::vector<std::int32_t>(connectivity.begin(), connectivity.end()));
      add(section, "offsets", 1, std::vector<std::int32_t>(offsets.begin(), offsets.end()));
    } else {
      add(section, "connectivity", 1, connectivity);
      add(section, "offsets", 1, offsets);
    }
  }

  /// The whole file. `point_attributes`: e.g. Scalars="damage" on <PointData>.
  std::string finish(std::size_t points, std::size_t verts, std::size_t polys, std::string_view point_attributes,
                     std::string_view comment) const {
    std::string out;
    out.reserve(blob_.size() + 4096);
    out += "<?xml version=\"1.0\"?>\n<!-- ";
    out += comment;
    out += " -->\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"";
    out += kByteOrder;
    out += "\" header_type=\"UInt64\">\n  <PolyData>\n";
    if (!field_.empty()) out += "    <FieldData>\n" + field_ + "    </FieldData>\n";
    out += "    <Piece NumberOfPoints=\"" + std::to_string(points) + "\" NumberOfVerts=\"" + std::to_string(verts) +
           "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" + std::to_string(polys) + "\">\n";
    out += "      <PointData";
    if (!point_attributes.empty()) {
      out += ' ';
      out += point_attributes;
    }
    out += ">\n" + point_ + "      </PointData>\n";
    out += "      <Points>\n" + points_ + "      </Points>\n";
    // A section is written when it holds arrays (every block of the appended data is named).
    if (!verts_.empty()) out += "      <Verts>\n" + verts_ + "      </Verts>\n";
    if (!polys_.empty()) out += "      <Polys>\n" + polys_ + "      </Polys>\n";
    out += "    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _";
    out += blob_;
    out += "\n  </AppendedData>\n</VTKFile>\n";
    return out;
  }

 private:
  std::string& text(Section s) {
    switch (s) {
      case Section::Field:
        return field_;
      case Section::Point:
        return point_;
      case Section::Points:
        return points_;
      case Section::Verts:
        return verts_;
      case Section::Polys:
        break;
    }
    return polys_;
  }
  void append_bytes(const void* data, std::size_t bytes) { blob_.append(static_cast<const char*>(data), bytes); }

  std::string field_, point_, points_, verts_, polys_;
  std::string blob_;
};

/// Time and step as field data (ParaView shows them; readers take TimeValue as the time).
void add_time(PolyDataFile& file, double time, std::uint64_t step) {
  file.add(PolyDataFile::Section::Field, "TimeValue", 1, std::vector<double>{time});
  file.add(PolyDataFile::Section::Field, "step", 1, std::vector<std::uint64_t>{step});
}

/// One vertex cell per point.
void add_vertex_cells(PolyDataFile& file, std::size_t n) {
  if (n == 0) return;  // no <Verts> section then (NumberOfVerts="0")
  std::vector<std::int64_t> connectivity(n), offsets(n);
  for (std::size_t k = 0; k < n; ++k) {
    connectivity[k] = std::int64_t(k);
    offsets[k] = std::int64_t(k + 1);
  }
  file.add_cells(PolyDataFile::Section::Verts, connectivity, offsets);
}

void write_text(const fs::path& path, std::string_view content) { write_file_atomically(path, content); }

/// A sample of the profile's boundary: point and outward normal in (ρ, ζ).
struct ProfileSample {
  double rho, zeta, nrho, nzeta;
};

/// The profile's boundary from (0, −ζ_D) round the tip to (0, +ζ_D), cut into
/// polylines at its edges (where the normal jumps).
std::vector<std::vector<ProfileSample>> profile_polylines(const DiscCutterProfile& p, int fillet_segments) {
  const double R = p.max_radius(), rf = p.fillet_radius(), zc = p.flat_half_width();
  const double rC = p.fillet_centre_rho(), rB = p.flank_start_rho(), zB = p.flank_start_zeta();
  const double rD = p.hub_radius(), zD = p.max_half_width();
  const double s = std::sin(p.flank_half_angle()), c = std::cos(p.flank_half_angle());
  const double sweep = 0.5 * kPi - p.flank_half_angle();  // fillet arc angle, from A (t = 0) to B

  // Pieces as (ζ ≥ 0) sample lists walked from the tip outwards to the axle; the
  // −ζ half is their mirror, walked the other way.
  std::vector<ProfileSample> fillet;  // A → B
  if (rf > 0.0) {
    fillet.push_back({R, zc, 1.0, 0.0});
    for (int k = 1; k < fillet_segments; ++k) {
      const double t = sweep * double(k) / double(fillet_segments);
      fillet.push_back({rC + rf * std::cos(t), zc + rf * std::sin(t), std::cos(t), std::sin(t)});
    }
    fillet.push_back({rB, zB, s, c});
  }
  const std::vector<ProfileSample> flank{{rB, zB, s, c}, {rD, zD, s, c}};          // B → D
  const std::vector<ProfileSample> side{{rD, zD, 0.0, 1.0}, {0.0, zD, 0.0, 1.0}};  // D → axle

  std::vector<std::vector<ProfileSample>> pieces;
  auto mirrored_reversed = [](const std::vector<ProfileSample>& piece) {
    std::vector<ProfileSample> out(piece.rbegin(), piece.rend());
    for (auto& q : out) {
      q.zeta = -q.zeta;
      q.nzeta = -q.nzeta;
    }
    return out;
  };
  pieces.push_back(mirrored_reversed(side));
  pieces.push_back(mirrored_reversed(flank));
  if (!fillet.empty()) pieces.push_back(mirrored_reversed(fillet));
  if (zc > 0.0)
    pieces.push_back({{R, -zc, 1.0, 0.0}, {R, 0.0, 1.0, 0.0}, {R, zc, 1.0, 0.0}});  // through the lowest point
  if (!fillet.empty()) pieces.push_back(fillet);
  pieces.push_back(flank);
  pieces.push_back(side);

  // Join pieces that meet with the same normal (smooth); start a new polyline at an edge.
  std::vector<std::vector<ProfileSample>> lines;
  for (const auto& piece : pieces) {
    if (!lines.empty()) {
      const ProfileSample& last = lines.back().back();
      const ProfileSample& first = piece.front();
      const bool smooth = std::abs(last.nrho - first.nrho) < 1e-12 && std::abs(last.nzeta - first.nzeta) < 1e-12;
      if (smooth) {
        lines.back().insert(lines.back().end(), piece.begin() + 1, piece.end());
        continue;
      }
    }
    lines.push_back(piece);
  }
  return lines;
}

}  // namespace

ParticleFieldsReference capture_particle_reference(const Simulation& sim) {
  ParticleFieldsReference ref;
  const std::size_t n = sim.size();
  ref.initial_position.resize(n);
  for (std::size_t i = 0; i < n; ++i) ref.initial_position[i] = sim.position(i);
  ref.initial_bonds = sim.intact_bonds_per_sphere();
  for (const BrokenBond& b : sim.broken_bonds()) {
    ++ref.initial_bonds[b.sphere_a];
    ++ref.initial_bonds[b.sphere_b];
  }
  ref.step = sim.step();
  ref.time = sim.time();
  return ref;
}

std::vector<std::uint32_t> broken_bonds_per_sphere(const Simulation& sim) {
  std::vector<std::uint32_t> broken(sim.size(), 0);
  for (const BrokenBond& b : sim.broken_bonds()) {
    ++broken[b.sphere_a];
    ++broken[b.sphere_b];
  }
  return broken;
}

void write_particles_vtk(const fs::path& path, const Simulation& sim, const ParticleFieldsReference& reference) {
  require_path(path, "the particle VTK file");
  const std::size_t n = sim.size();
  if (reference.size() != n || reference.initial_bonds.size() != n)
    throw InputError("the particle VTK file " + path.string() + " cannot be written: its reference holds " +
                     std::to_string(reference.size()) + " spheres but the simulation has " + std::to_string(n) +
                     " (capture the reference from this simulation).");
  const std::vector<std::uint32_t> broken = broken_bonds_per_sphere(sim);

  std::vector<double> points(3 * n), radius(n), displacement(3 * n), velocity(3 * n), damage(n);
  std::vector<std::int32_t> broken_count(n), initial_count(n);
  std::vector<std::uint8_t> detached(n), motion(n);
  std::vector<std::uint32_t> ids(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d x = sim.position(i), v = sim.velocity(i);
    const Eigen::Vector3d u = x - reference.initial_position[i];
    for (int d = 0; d < 3; ++d) {
      points[3 * i + d] = x[d];
      displacement[3 * i + d] = u[d];
      velocity[3 * i + d] = v[d];
    }
    radius[i] = sim.radius(i);
    const std::uint32_t had = reference.initial_bonds[i], lost = broken[i];
    if (lost > had)
      throw InputError("the particle VTK file " + path.string() + " cannot be written: sphere " + std::to_string(i) +
                       " lost " + std::to_string(lost) + " bonds but its reference has only " + std::to_string(had) +
                       " (capture the reference after the bonds are made).");
    damage[i] = had > 0 ? double(lost) / double(had) : 0.0;
    broken_count[i] = std::int32_t(lost);
    initial_count[i] = std::int32_t(had);
    detached[i] = had > 0 && lost == had ? 1 : 0;
    motion[i] = std::uint8_t(sim.motion(i));
    ids[i] = std::uint32_t(i);
  }

  using S = PolyDataFile::Section;
  PolyDataFile file;
  add_time(file, sim.time(), sim.step());
  file.add(S::Point, "radius", 1, radius);
  file.add(S::Point, "displacement", 3, displacement);
  file.add(S::Point, "velocity", 3, velocity);
  file.add(S::Point, "damage", 1, damage);
  file.add(S::Point, "broken_bonds", 1, broken_count);
  file.add(S::Point, "initial_bonds", 1, initial_count);
  file.add(S::Point, "detached", 1, detached);
  // Laws whose bonds break in part (flat joints): the mean broken share of a sphere's joints.
  if (const std::vector<double> partial = sim.partial_damage_per_sphere(); !partial.empty())
    file.add(S::Point, "joint_damage", 1, partial);
  file.add(S::Point, "motion", 1, motion);
  file.add(S::Point, "sphere_id", 1, ids);
  file.add(S::Points, "Points", 3, points);
  add_vertex_cells(file, n);
  write_text(path, file.finish(n, n, 0, "Scalars=\"damage\" Vectors=\"displacement\"",
                               "tbmdem spheres: centres (m), SI point data, damage = broken/initial bonds"));
}

void write_cracks_vtk(const fs::path& path, const Simulation& sim) {
  require_path(path, "the crack VTK file");
  const auto& bonds = sim.broken_bonds();
  const std::size_t n = bonds.size();
  std::vector<double> points(3 * n), time(n), radius(n), normal(3 * n, 0.0);
  std::vector<std::uint8_t> mode(n);
  std::vector<std::uint64_t> step(n);
  std::vector<std::uint32_t> a(n), b(n);
  for (std::size_t k = 0; k < n; ++k) {
    const BrokenBond& bond = bonds[k];
    const Eigen::Vector3d line = sim.position(bond.sphere_b) - sim.position(bond.sphere_a);
    const double length = line.norm();
    for (int d = 0; d < 3; ++d) {
      points[3 * k + d] = bond.position[d];
      if (length > 0.0) normal[3 * k + d] = line[d] / length;
    }
    time[k] = bond.time;
    step[k] = bond.step;
    mode[k] = std::uint8_t(bond.mode);
    a[k] = bond.sphere_a;
    b[k] = bond.sphere_b;
    radius[k] = std::min(sim.radius(bond.sphere_a), sim.radius(bond.sphere_b));
  }
  using S = PolyDataFile::Section;
  PolyDataFile file;
  add_time(file, sim.time(), sim.step());
  file.add(S::Point, "mode", 1, mode);
  file.add(S::Point, "step", 1, step);
  file.add(S::Point, "time", 1, time);
  file.add(S::Point, "sphere_a", 1, a);
  file.add(S::Point, "sphere_b", 1, b);
  file.add(S::Point, "radius", 1, radius);
  file.add(S::Point, "normal", 3, normal);
  file.add(S::Points, "Points", 3, points);
  add_vertex_cells(file, n);
  write_text(path, file.finish(n, n, 0, "Scalars=\"mode\" Vectors=\"normal\"",
                               "tbmdem broken bonds: contact point at breakage (m), mode 1 tension 2 shear"));
}

void CutterMeshOptions::validate() const {
  require_in_range("cutter mesh azimuths", double(azimuths), 8.0, 1e5);
  require_in_range("cutter mesh fillet segments", double(fillet_segments), 1.0, 1e4);
  require_finite("cutter spin angle (rad)", spin_angle);
  require_in_range("cutter marker lobes", double(marker_lobes), 1.0, 1e4);
}

void write_cutter_vtk(const fs::path& path, const DiscCutterTool& cutter, const CutterMeshOptions& options) {
  require_path(path, "the cutter VTK file");
  options.validate();
  const auto lines = profile_polylines(cutter.profile(), options.fillet_segments);
  const std::size_t N = std::size_t(options.azimuths);
  const Eigen::Vector3d pivot = cutter.pivot();
  const double two_pi = 2.0 * kPi;

  std::vector<double> points, normals, azimuth, marker;
  std::vector<std::int64_t> connectivity, offsets;
  auto add_vertex = [&](const ProfileSample& q, double phi) {
    // e_ρ = (sin φ, 0, cos φ): φ from +z towards +x, a right-handed angle about +y.
    const double sp = q.rho > 0.0 ? std::sin(phi) : 0.0, cp = q.rho > 0.0 ? std::cos(phi) : 0.0;
    points.insert(points.end(), {pivot.x() + q.rho * sp, pivot.y() + q.zeta, pivot.z() + q.rho * cp});
    normals.insert(normals.end(), {q.nrho * sp, q.nzeta, q.nrho * cp});
    double psi = 0.0;
    if (q.rho > 0.0) {
      psi = std::fmod(phi - options.spin_angle, two_pi);
      if (psi < 0.0) psi += two_pi;
      if (psi >= two_pi) psi = 0.0;
    }
    azimuth.push_back(psi);
    marker.push_back(std::cos(double(options.marker_lobes) * psi));
  };
  auto add_triangle = [&](std::int64_t a, std::int64_t b, std::int64_t c) {
    connectivity.insert(connectivity.end(), {a, b, c});
    offsets.push_back(std::int64_t(connectivity.size()));
  };

  for (const auto& line : lines) {
    // Vertex rings: one vertex on the axle, N elsewhere.
    std::vector<std::int64_t> base(line.size());
    for (std::size_t i = 0; i < line.size(); ++i) {
      base[i] = std::int64_t(points.size() / 3);
      const std::size_t count = line[i].rho > 0.0 ? N : 1;
      for (std::size_t k = 0; k < count; ++k) add_vertex(line[i], two_pi * double(k) / double(N));
    }
    auto vertex = [&](std::size_t i, std::size_t k) { return base[i] + (line[i].rho > 0.0 ? std::int64_t(k % N) : 0); };
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      for (std::size_t k = 0; k < N; ++k) {
        // a = (i, φ_k), b = (i+1, φ_k), c = (i+1, φ_k+1), d = (i, φ_k+1). Walking the
        // profile from −ζ round the tip to +ζ keeps the solid on its left in (ρ, ζ);
        // with φ growing about +y, (a, d, c) and (a, c, b) face outwards.
        const auto a = vertex(i, k), b = vertex(i + 1, k), c = vertex(i + 1, k + 1), d = vertex(i, k + 1);
        if (line[i].rho > 0.0) add_triangle(a, d, c);
        if (line[i + 1].rho > 0.0) add_triangle(a, c, b);
      }
    }
  }

  using S = PolyDataFile::Section;
  PolyDataFile file;
  file.add(S::Point, "Normals", 3, normals);
  file.add(S::Point, "azimuth", 1, azimuth);
  file.add(S::Point, "marker", 1, marker);
  file.add(S::Points, "Points", 3, points);
  file.add_cells(S::Polys, connectivity, offsets);
  write_text(path, file.finish(points.size() / 3, 0, offsets.size(), "Normals=\"Normals\" Scalars=\"marker\"",
                               "tbmdem disc cutter ring: surface of revolution about its axle (y), m"));
}

void write_series(const fs::path& path_pvd, const std::vector<SeriesEntry>& entries) {
  require_path(path_pvd, "the ParaView collection");
  std::error_code ec;
  const fs::path folder = fs::absolute(path_pvd, ec).parent_path().lexically_normal();
  std::string out = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"";
  out += kByteOrder;
  out += "\">\n  <Collection>\n";
  for (const SeriesEntry& e : entries) {
    if (!std::isfinite(e.time))
      throw InputError("the ParaView collection " + path_pvd.string() + " cannot be written: the time of " +
                       e.file.string() + " is " + format_number(e.time) + ", not a finite number of seconds.");
    if (e.file.empty())
      throw InputError("the ParaView collection " + path_pvd.string() +
                       " cannot be written: one of its entries has an empty file name.");
    fs::path file = e.file;
    if (file.is_absolute() && !ec) {
      const fs::path relative = file.lexically_normal().lexically_relative(folder);
      if (!relative.empty() && *relative.begin() != "..") file = relative;
    }
    out += "    <DataSet timestep=\"" + exact_text(e.time) + "\" group=\"\" part=\"" + std::to_string(e.part) +
           "\" file=\"" + xml_escaped(file.generic_string()) + "\"/>\n";
  }
  out += "  </Collection>\n</VTKFile>\n";
  write_text(path_pvd, out);
}

VtkFrameSeries::VtkFrameSeries(fs::path directory, ParticleFieldsReference reference)
    : directory_(std::move(directory)), reference_(std::move(reference)) {}

void VtkFrameSeries::write(const Simulation& sim, const DiscCutterTool* cutter, double cutter_spin_angle) {
  char number[32];
  std::snprintf(number, sizeof number, "%06zu", frames_);
  const std::string suffix = std::string(number) + ".vtp";
  const double t = sim.time();
  write_particles_vtk(directory_ / ("particles_" + suffix), sim, reference_);
  write_cracks_vtk(directory_ / ("cracks_" + suffix), sim);
  if (cutter) {
    CutterMeshOptions o;
    o.spin_angle = cutter_spin_angle;
    write_cutter_vtk(directory_ / ("cutter_" + suffix), *cutter, o);
  }
  particles_.push_back({t, "particles_" + suffix, 0});
  cracks_.push_back({t, "cracks_" + suffix, 0});
  if (cutter) cutter_.push_back({t, "cutter_" + suffix, 0});
  ++frames_;
  write_series(directory_ / "particles.pvd", particles_);
  write_series(directory_ / "cracks.pvd", cracks_);
  if (!cutter_.empty()) write_series(directory_ / "cutter.pvd", cutter_);
}

}  // namespace tbmdem::dem
