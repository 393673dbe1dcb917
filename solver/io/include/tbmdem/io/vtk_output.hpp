#pragma once
// VTK files of the engine's state that ParaView opens directly (DESIGN.md
// "Outputs"): the spheres with their damage and displacement, the broken bonds
// (the cracks), the disc cutter's ring, and .pvd collections that play the
// frames as an animation.
//
// Format: VTK XML PolyData (.vtp), version 1.0, every array in one raw binary
// appended block (header_type UInt64, the machine's byte order), which is what
// VTK's own writers produce by default. Binary keeps every double exactly (no
// decimal round trip) and costs 8 bytes per value against ~24 in ASCII; raw
// rather than base64 saves another quarter and the encoding pass. A sphere takes
// 110 bytes (see write_particles_vtk), so 200,000 spheres are a 22 MB frame.
// The XML head is plain text and names every array; only the block after
// `<AppendedData encoding="raw">` is binary.
//
// Frame and units: DESIGN.md "Frame and units": SI (m, s, m/s, rad), cutting
// direction +x, the cutter's axle y, up +z, the rock's top face at z = 0.
//
// Every file is written whole or not at all (tbmdem::write_file_atomically);
// missing parent folders are created. A path that cannot be written throws
// tbmdem::InputError, one sentence naming the path.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "tbmdem/engine/simulation.hpp"
#include "tbmdem/tools/disc_cutter_tool.hpp"

namespace tbmdem::dem {

/// What the particle fields need beyond the Simulation: each sphere's state when
/// the damage starts to count. By the user's sphere index.
struct ParticleFieldsReference {
  std::vector<Eigen::Vector3d> initial_position;  ///< m; displacement = position − this
  std::vector<std::uint32_t> initial_bonds;       ///< bonds the sphere had; damage = broken / this
  std::uint64_t step = 0;                         ///< the simulation's step at capture
  double time = 0.0;                              ///< its time at capture, s

  std::size_t size() const { return initial_position.size(); }
};

/// Captures the reference from `sim` as it is now; call it once the bonds exist
/// (right after bond_pairs_within, before run). A sphere's initial bonds are the
/// bonded pairs of sim.pairs() it belongs to (slots mapped to user indices via
/// sim.particles().id) plus the bonds of sim.broken_bonds() it lost before the
/// capture, so that broken / initial stays in [0, 1] whenever the capture is made.
/// The initial positions are sim.position(i) now.
ParticleFieldsReference capture_particle_reference(const Simulation& sim);

/// Broken bonds per sphere (user index) so far, counted from sim.broken_bonds()
/// (each broken bond counts for both of its spheres).
std::vector<std::uint32_t> broken_bonds_per_sphere(const Simulation& sim);

/// One point (and one vertex cell) per sphere, in the user's order. Point data:
///   radius        Float64   m (Glyph "Scale Array", or Point Gaussian "Scale By Array")
///   displacement  Float64×3 m, position − reference.initial_position
///   velocity      Float64×3 m/s, at the last half step (Simulation::velocity)
///   damage        Float64   broken bonds / initial bonds, in [0, 1]; 0 with no initial bond
///   broken_bonds  Int32     bonds the sphere lost
///   initial_bonds Int32     bonds it had (reference.initial_bonds)
///   detached      UInt8     1 if it lost every bond it had (0 for a sphere that had none)
///   motion        UInt8     0 free, 1 fixed, 2 prescribed
///   sphere_id     UInt32    the user's index
/// Field data: TimeValue (s) and step. Points are the centres (Float64, m).
/// Bytes per sphere: 24 centre + 8 radius + 24 + 24 + 8 + 4 + 4 + 1 + 1 + 4 + 8
/// (vertex cell) = 110, plus ~2 kB of head per file.
/// Throws InputError if `reference` was captured from a scene of another size or
/// before bonds that have since broken were created.
void write_particles_vtk(const std::filesystem::path& path, const Simulation& sim,
                         const ParticleFieldsReference& reference);

/// One point (and one vertex cell) per broken bond at its contact point at
/// breakage, in the order they broke. Point data:
///   mode      UInt8     1 tension, 2 shear
///   step      UInt64    the step it broke in
///   time      Float64   s
///   sphere_a, sphere_b  UInt32  the two spheres (user indices)
///   radius    Float64   m, min(r_a, r_b): a size for glyphs (crack discs)
///   normal    Float64×3 unit vector from sphere a to sphere b at the time of writing
///                       (their line at breakage is not recorded): orientation for
///                       disc glyphs; 0 if the two centres coincide
/// Field data: TimeValue (s) and step.
void write_cracks_vtk(const std::filesystem::path& path, const Simulation& sim);

/// How the cutter's surface is drawn.
struct CutterMeshOptions {
  int azimuths = 96;        ///< vertices round the axle, ≥ 8
  int fillet_segments = 8;  ///< segments per tip fillet arc, ≥ 1
  /// Angle the ring has turned about +y (right-handed, ω_y > 0 when rolling along
  /// +x), rad. The mesh is not rotated (it is a solid of revolution); only the
  /// ring-fixed fields `azimuth` and `marker` move with it.
  double spin_angle = 0.0;
  int marker_lobes = 6;   ///< marker = cos(lobes · azimuth), ≥ 1
  void validate() const;  ///< throws InputError
};

/// The cutter's ring as a closed, triangulated surface of revolution at its
/// current pivot: the profile's boundary walked from the axle on the −y side
/// along the hub side, flank, fillet, tip, fillet, flank and hub side back to the
/// axle, revolved about the axle (y through pivot()). Every vertex lies on the
/// profile; the triangles wind counter-clockwise seen from outside (outward
/// normals). Vertices are shared where the surface is smooth and doubled at its
/// edges (the hub corners, a sharp tip corner), so shading with the Normals keeps
/// the edges crisp. One ring of vertices runs through the lowest point of the
/// tip, pivot − R ẑ. Point data:
///   Normals  Float64×3  unit outward normal of the profile piece
///   azimuth  Float64    ring-fixed angle about +y from +z, rad in [0, 2π):
///                       (angle in space − spin_angle); 0 on the axle
///   marker   Float64    cos(marker_lobes · azimuth): colour by it to see the spin
void write_cutter_vtk(const std::filesystem::path& path, const DiscCutterTool& cutter,
                      const CutterMeshOptions& options = {});

/// One frame of a collection.
struct SeriesEntry {
  double time = 0.0;           ///< s
  std::filesystem::path file;  ///< relative paths are read relative to the .pvd's folder
  int part = 0;                ///< datasets of one time with different parts load as one multiblock
};

/// A ParaView collection (.pvd): ParaView opens it as one source whose frames
/// play as an animation. An absolute `file` inside the .pvd's folder is written
/// relative to it (the folder can be moved); others as given. Throws InputError
/// for a non-finite time or an empty file name.
void write_series(const std::filesystem::path& path_pvd, const std::vector<SeriesEntry>& entries);

/// Frames written into one folder: `particles_NNNNNN.vtp`, `cracks_NNNNNN.vtp`
/// and (when a cutter is given) `cutter_NNNNNN.vtp`, with particles.pvd,
/// cracks.pvd and cutter.pvd rewritten after every frame, so a killed run leaves
/// collections of the frames that exist.
class VtkFrameSeries {
 public:
  VtkFrameSeries(std::filesystem::path directory, ParticleFieldsReference reference);

  /// Writes frame number frames() at sim.time(). `cutter_spin_angle`: see CutterMeshOptions.
  void write(const Simulation& sim, const DiscCutterTool* cutter = nullptr, double cutter_spin_angle = 0.0);

  std::size_t frames() const { return frames_; }
  const std::filesystem::path& directory() const { return directory_; }
  const ParticleFieldsReference& reference() const { return reference_; }

 private:
  std::filesystem::path directory_;
  ParticleFieldsReference reference_;
  std::size_t frames_ = 0;
  std::vector<SeriesEntry> particles_, cracks_, cutter_;
};

}  // namespace tbmdem::dem
