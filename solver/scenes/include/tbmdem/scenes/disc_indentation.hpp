#pragma once
// Static indentation of the disc cutter into the cutting block: the disc, not turning,
// pressed straight down on the first groove's line at mid-length, at a constant slow
// speed, to the penetration p. It is what the rock gives the disc without the pass —
// no rock removed ahead, no rolling, no chips flung forward: the bearing resistance of
// the rock under the tip, to set against the rolling cut's F_N at the same p (the
// disc's contact then spans the chord on both sides of its lowest point, twice the
// rolling cut's front half).
//
// The block, the disc's contact law, the damping, sleeping and Δt are the cut's
// (cutting_block.hpp), so that only the motion differs.

#include <tbb/task_arena.h>

#include <functional>
#include <vector>

#include "tbmdem/scenes/linear_cutting.hpp"

namespace tbmdem::dem {

/// Where an indentation stands, for a progress line.
struct IndentationProgress {
  double depth;         ///< of the disc's lowest point below z = 0 now, m
  double final_depth;   ///< p, m
  double start_depth;   ///< where the disc started (negative: above the top face), m
  double wall_seconds;  ///< since the start
};

struct DiscIndentationOptions {
  LinearCuttingOptions scene;     ///< block, damping, sleeping, Δt, seed; scene.penetration is the final depth
  double speed = 0.05;            ///< downward speed of the disc, m/s
  std::size_t sample_every = 20;  ///< steps per sample (the force is averaged over them)
  std::function<void(const IndentationProgress&)> progress;  ///< called every few thousand steps, if set
  void validate(const models::DiscCutter& cutter) const;
};

struct IndentationSample {
  double depth;          ///< of the disc's lowest point below the top face z = 0, m
  double force;          ///< vertical reaction on the disc, N (up positive)
  std::size_t contacts;  ///< spheres touching the disc
  std::size_t broken_bonds;
};

struct DiscIndentationResult {
  std::vector<IndentationSample> curve;
  double force_at_depth = 0.0;  ///< mean force over the last 5 % of the depth, N
  double peak_force = 0.0;      ///< N
  /// force_at_depth over the nominal footprint 2 √(2Rp − p²) × T (the chord both sides
  /// of the lowest point times the tip width), Pa.
  double mean_pressure = 0.0;
  std::size_t broken_bonds = 0, broken_bonds_outside_band = 0;
  std::uint64_t ejected = 0;
  std::size_t particles = 0, bonds = 0, steps = 0;
  double time_step = 0.0;     ///< s
  double wall_seconds = 0.0;  ///< packing included
  CuttingBlockGeometry geometry;
};

DiscIndentationResult run_disc_indentation(const LabMaterial& material, const models::DiscCutter& cutter,
                                           const DiscIndentationOptions& options, tbb::task_arena* arena = nullptr);

}  // namespace tbmdem::dem
