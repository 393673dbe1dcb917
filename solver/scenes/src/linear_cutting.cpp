#include "tbmdem/scenes/linear_cutting.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "tbmdem/engine/checkpoint.hpp"
#include "tbmdem/engine/checkpoint_fields.hpp"
#include "tbmdem/engine/cpu_time.hpp"
#include "tbmdem/laws/contact_laws.hpp"
#include "tbmdem/models/validation.hpp"
#include "tbmdem/scenes/linear_cutting_identity.hpp"
#include "tbmdem/tools/disc_cutter_tool.hpp"

namespace tbmdem::dem {

namespace {
using Clock = std::chrono::steady_clock;

constexpr double kDefaultSideMargin = 0.04;  // m, at least, beyond each outer groove edge
constexpr double kDefaultDepthFactor = 5.0;  // default margin below the cut: 5 p ...
// ... but at least 45 mm. The edge-effect check at the paper's case (2.7 mm spheres,
// S 80 / p 6 mm, docs/studies/2026-12-12-cut-shortcuts/README.md): with 30 mm (the old max(5p, 25 mm)) the fixed
// base props the cut, relieved F_N +14 % against the paper's 0.4 x 0.2 x 0.05 m block;
// with 44 mm (that block's depth under the cut) +3.5 % F_N and F_R, inside the means'
// standard errors. At 4 mm spheres 30 to 80 mm moved nothing beyond the seed scatter.
constexpr double kDefaultDepthMargin = 0.045;
constexpr double kSteadyLevel = 0.8;          // steady part: moving average ≥ 80 % of its median
constexpr std::size_t kProgressSteps = 2000;  // steps between progress reports

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// Where a cut stands between samples: what a checkpoint adds to the engine's state.
struct CuttingState {
  int pass = 1;
  bool pass_started = false;
  std::uint64_t step0 = 0;
  double work0 = 0.0;
  std::size_t bonds0_tension = 0, bonds0_shear = 0, detached0 = 0, outside0 = 0;
  std::size_t debris_cleared = 0;  // before the pass under way
  double volume0 = 0.0;
  std::size_t first_sample = 0;
  double next_frame = 0.0;
  double pass_wall = 0.0, wall = 0.0;  // wall time spent in the pass and in the run before the checkpoint
  double cpu = 0.0;                    // process CPU seconds spent in the run before the checkpoint
  PassResult pass1{};
  std::vector<ForceSample> history;
};

/// The cut state's fields, in file order (one list for writing and reading): the
/// scene state a cut's checkpoint carries beside the engine's, under its checksum.
template <class State, class Visit>
void visit_cutting_state(State& st, Visit& visit) {
  visit(st.pass);
  visit(st.pass_started);
  visit(st.step0);
  visit(st.work0);
  visit(st.bonds0_tension);
  visit(st.bonds0_shear);
  visit(st.detached0);
  visit(st.volume0);
  visit(st.first_sample);
  visit(st.next_frame);
  visit(st.pass_wall);
  visit(st.wall);
  visit(st.cpu);
  visit(st.outside0);
  visit(st.debris_cleared);
  visit(st.pass1);
  visit.list(st.history);
}

void write_cutting_checkpoint(const std::filesystem::path& file, const RunIdentity& identity, const Simulation& sim,
                              const CuttingState& st) {
  std::string scene_state;
  CheckpointWriter writer(scene_state);
  visit_cutting_state(st, writer);
  write_checkpoint(sim, file, identity.text(), scene_state);
}

void read_cutting_checkpoint(const std::filesystem::path& file, const RunIdentity& identity, Simulation& sim,
                             CuttingState& st) {
  const std::string name = file.string();
  try {
    // Length and checksum over every byte, the identity and the engine's state first;
    // then the cut's own state, which the checksum covered.
    const std::string scene_state = read_checkpoint(sim, file, identity.text());
    CuttingState s;
    CheckpointReader reader(scene_state.data(), scene_state.size());
    visit_cutting_state(s, reader);
    reader.finish();
    if (s.pass < 1 || s.pass > 2 || s.first_sample > s.history.size())
      refuse_malformed("holds pass " + std::to_string(s.pass) + " from sample " + std::to_string(s.first_sample) +
                       " of " + std::to_string(s.history.size()));
    st = std::move(s);
  } catch (const InputError& e) {
    throw InputError("cut checkpoint " + name + " cannot be resumed (delete it to start the cut again): " + e.what());
  }
}
}  // namespace

void BlockMargins::validate() const {
  require_in_range("steady length (m)", steady_length, 0.005, 10.0);
  require_in_range("exit margin (m)", exit, 0.0, 10.0);
  require_in_range("side margin (m)", side, 0.0, 10.0);
  require_in_range("margin below the cut (m)", below, 0.0, 10.0);
}

void LinearCuttingOptions::validate(const models::DiscCutter& cutter) const {
  const double R = cutter.radius();
  require_in_range("penetration (m)", penetration, 1e-4, 0.1 * R);
  require_in_range("spacing (m)", spacing, cutter.tip_width, 2.0 * R);
  require_in_range("cutter speed (m/s)", speed, 1e-3, 50.0);
  require_non_negative("cutter Young's modulus (Pa)", cutter_youngs_modulus);
  require_in_range("cutter friction", cutter_friction, 0.0, 10.0);
  require_in_range("sample every (steps)", double(sample_every), 1.0, 1e6);
  require_in_range("safety factor", safety_factor, 0.0, 1.0, false, true);
  require_non_negative("frame every (m)", frame_every);
  if (local_damping >= 0.0) require_in_range("local damping", local_damping, 0.0, 1.0, true, false);
  margins.validate();
  graded.validate();
  require_non_negative("disc spin inertia (kg m^2)", spin_inertia);
  if (paper_block) {
    require_positive("block length (m)", paper.length);
    require_positive("block width (m)", paper.width);
    require_in_range("block depth (m)", paper.depth, penetration * 1.5, 10.0);
    if (spacing + cutter.tip_width >= paper.width)
      throw InputError("spacing = " + format_number(spacing) + " m does not fit the " + format_number(paper.width) +
                       " m wide paper block: two grooves need S + T < the width; use a scene-sized block.");
  }
}

BlockMargins effective_margins(const LinearCuttingOptions& o, const models::DiscCutter& cutter) {
  const double R = DiscCutterTool::profile_from(cutter).max_radius(), p = o.penetration;
  const double chord = std::sqrt(2.0 * R * p - p * p);  // contact length at depth p
  BlockMargins m = o.margins;
  if (!(m.side > 0.0)) m.side = std::max(o.spacing, kDefaultSideMargin);
  if (!(m.exit > 0.0)) m.exit = 0.5 * chord;
  if (!(m.below > 0.0)) m.below = std::max(kDefaultDepthFactor * p, kDefaultDepthMargin);
  return m;
}

ForceStatistics force_statistics(std::vector<double> v, std::size_t batch_samples) {
  ForceStatistics s;
  if (v.empty()) return s;
  const double n = double(v.size());
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
  double var = 0.0;
  for (double x : v) var += (x - s.mean) * (x - s.mean);
  s.standard_deviation = v.size() > 1 ? std::sqrt(var / (n - 1.0)) : 0.0;
  // Batch means: consecutive samples are correlated, so sd/√n would understate the error.
  batch_samples = std::max<std::size_t>(batch_samples, 1);
  const std::size_t batches = v.size() / batch_samples;
  if (batches >= 2) {
    std::vector<double> means(batches, 0.0);
    for (std::size_t b = 0; b < batches; ++b)
      means[b] = std::accumulate(v.begin() + std::ptrdiff_t(b * batch_samples),
                                 v.begin() + std::ptrdiff_t((b + 1) * batch_samples), 0.0) /
                 double(batch_samples);
    const double m = std::accumulate(means.begin(), means.end(), 0.0) / double(batches);
    double bvar = 0.0;
    for (double x : means) bvar += (x - m) * (x - m);
    s.standard_error = std::sqrt(bvar / double(batches - 1) / double(batches));
    s.batches = batches;
  }
  std::sort(v.begin(), v.end());
  s.maximum = v.back();
  // Nearest-rank 95th percentile.
  const std::size_t rank = std::size_t(std::ceil(0.95 * n));
  s.percentile95 = v[std::min(v.size(), std::max<std::size_t>(rank, 1)) - 1];
  return s;
}

std::pair<std::size_t, std::size_t> find_steady_part(const std::vector<ForceSample>& samples, double chord,
                                                     double block_length) {
  const std::size_t n = samples.size();
  if (n < 3) return {0, n};
  // Moving average of F_N over one contact chord of travel (centred): sample q is in sample
  // k's window when |x_q - x_k| <= chord/2. In the order of x (a pass's samples already are
  // in it; any other order is sorted, stably) every window is one run of samples, found by
  // binary search with that same predicate (the rounded x_q - x_k grows with x_q), and summed
  // from prefix sums: O(n log n). The direct double loop it replaces was O(n^2): the 3.7 M
  // samples of the 100x slow cut (docs/studies/2026-12-12-fidelity/README.md "A slower cutter") took hours in it.
  // Prefix sums in long double: the difference of two sums of up to millions of forces keeps
  // about the precision of a direct sum.
  const double half_chord = 0.5 * chord;
  std::vector<std::size_t> by_x(n);
  std::iota(by_x.begin(), by_x.end(), std::size_t{0});
  const auto x_less = [&](std::size_t a, std::size_t b) { return samples[a].cutter_x < samples[b].cutter_x; };
  if (!std::is_sorted(by_x.begin(), by_x.end(), x_less)) std::stable_sort(by_x.begin(), by_x.end(), x_less);
  std::vector<long double> prefix(n + 1, 0.0L);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + samples[by_x[i]].normal;
  std::vector<double> average(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const double x = samples[k].cutter_x;
    const auto lo = std::partition_point(by_x.begin(), by_x.end(),
                                         [&](std::size_t q) { return samples[q].cutter_x - x < -half_chord; });
    const auto hi =
        std::partition_point(lo, by_x.end(), [&](std::size_t q) { return samples[q].cutter_x - x <= half_chord; });
    const std::size_t a = std::size_t(lo - by_x.begin()), b = std::size_t(hi - by_x.begin());  // k is in [a, b)
    average[k] = double((prefix[b] - prefix[a]) / (long double)(b - a));
  }
  // The cutter is wholly in the block while its lowest point is past x = 0 and its
  // front (a chord ahead) short of the far end.
  std::vector<double> inside;
  for (std::size_t k = 0; k < n; ++k)
    if (samples[k].cutter_x >= 0.0 && samples[k].cutter_x + chord <= block_length) inside.push_back(average[k]);
  if (inside.empty()) return {0, 0};
  std::nth_element(inside.begin(), inside.begin() + inside.size() / 2, inside.end());
  const double level = kSteadyLevel * inside[inside.size() / 2];
  std::size_t first = n, last = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (samples[k].cutter_x < 0.0 || samples[k].cutter_x + chord > block_length) continue;
    if (average[k] >= level) {
      first = std::min(first, k);
      last = k + 1;
    }
  }
  if (first >= last) return {0, 0};
  return {first, last};
}

namespace {

/// Spheres that lost their last bond since the start, and their solid volume: the rock
/// a pass detached.
class DetachmentCounter {
 public:
  explicit DetachmentCounter(const Simulation& sim) : sim_(sim), initial_bonds_(sim.intact_bonds_per_sphere()) {}
  /// Detached spheres; `volume` their solid volume, m³.
  std::size_t count(double& volume) const {
    const std::vector<std::uint32_t> bonds_now = sim_.intact_bonds_per_sphere();
    std::size_t n = 0;
    volume = 0.0;
    for (std::size_t k = 0; k < sim_.size(); ++k)
      if (initial_bonds_[k] > 0 && bonds_now[k] == 0) {
        ++n;
        volume += 4.0 / 3.0 * kPi * std::pow(sim_.radius(k), 3);
      }
    return n;
  }

 private:
  const Simulation& sim_;
  std::vector<std::uint32_t> initial_bonds_;  ///< bonds per sphere at the start
};

/// The block's size and make-up, as the result reports them.
void record_block(const CuttingBlock& block, LinearCuttingResult& result) {
  const CuttingBlockGeometry& geometry = block.geometry;
  result.geometry = geometry;
  result.block_length = geometry.length;
  result.block_width = geometry.width;
  result.block_depth = geometry.depth;
  result.first_cut_y = geometry.first_cut_y;
  result.second_cut_y = geometry.second_cut_y;
  result.packing_seconds = block.packing_seconds;
  result.zones = block.zones;
  result.loose_removed = block.loose_removed;
}

/// The disc: its own stiffness and friction, set down at the start of the first groove,
/// rolling at ω = v/R or turning freely.
DiscCutterTool& add_cutter(Simulation& sim, const LabMaterial& material, const models::DiscCutter& cutter,
                           const LinearCuttingOptions& o, const DiscCutterProfile& profile, double x_start, double y) {
  const double R = profile.max_radius(), p = o.penetration;
  auto& tool = static_cast<DiscCutterTool&>(sim.add_boundary(std::make_unique<DiscCutterTool>(
      "cutter", make_cutter_contact_law(material, o), Eigen::Vector3d(x_start, y, R - p), profile)));
  tool.set_rolling(Eigen::Vector3d(o.speed, 0, 0));
  if (o.spin == DiscSpin::Free)
    tool.set_free_spin(o.spin_inertia > 0.0 ? o.spin_inertia : DiscCutterTool::ring_inertia(profile),
                       cutter.bearing_rolling_resistance);
  return tool;
}

/// Samples per standard-error batch: a quarter chord of travel (samples are evenly spaced).
std::size_t standard_error_batch(const std::vector<ForceSample>& samples, std::size_t a, std::size_t b, double chord) {
  std::size_t batch = 1;
  if (b > a + 1) {
    const double travel_per_sample = (samples[b - 1].cutter_x - samples[a].cutter_x) / double(b - a - 1);
    if (travel_per_sample > 0.0)
      batch = std::size_t(std::max(1.0, std::round(kStandardErrorBatchChords * chord / travel_per_sample)));
  }
  return batch;
}

/// One linear cutting test under way: the block, the disc, where the run stands, and a
/// phase per member — a pass set up, a sample taken, a checkpoint written, a pass summed.
class CutRun {
 public:
  CutRun(const LabMaterial& material, const models::DiscCutter& cutter, const LinearCuttingOptions& o,
         const CuttingBlock& block, LinearCuttingResult& result)
      : o_(o),
        geometry_(block.geometry),
        profile_(DiscCutterTool::profile_from(cutter)),
        travel_(cutting_pass_travel(cutter, o, block)),
        sim_(block.spheres, material.law, cutting_simulation_options(material, cutter, o, block.geometry)),
        result_(result),
        identity_(linear_cutting_identity(material, cutter, o)) {
    result_.bonds = material.law->can_bond() ? sim_.bond_pairs_within(material.assembly.bond_range) : 0;  // sand
    result_.particles = sim_.size();
    detachment_ = std::make_unique<DetachmentCounter>(sim_);
    tool_ = &add_cutter(sim_, material, cutter, o, profile_, travel_.start, geometry_.first_cut_y);
    if (o_.frame) o_.frame(sim_, *tool_, 0);
    cutter_index_ = sim_.boundary_count() - 1;
  }

  /// Restores where a killed run stood; returns the wall and CPU time it had spent, s.
  void resume_if_asked(double& resumed_wall, double& resumed_cpu) {
    if (checkpointing() && o_.checkpoint.resume && std::filesystem::exists(o_.checkpoint.file)) {
      read_cutting_checkpoint(o_.checkpoint.file, identity_, sim_, state_);
      result_.resumed = true;
      resumed_wall = state_.wall;
      resumed_cpu = state_.cpu;
    }
  }

  /// Runs the passes left; false when stopped at the checkpoint's stop step.
  bool run_passes(Clock::time_point t0, double cpu0,
                  const std::function<void(const LinearCuttingProgress&)>& progress) {
    const int passes = o_.second_pass ? 2 : 1;
    auto last_checkpoint = Clock::now();
    for (int pass = state_.pass; pass <= passes; ++pass) {
      const auto pass_clock = Clock::now();
      if (!state_.pass_started) begin_pass(pass);  // once, also across a resume
      std::size_t since_progress = 0;
      while (tool_->lowest_point().x() < travel_.end) {
        take_sample(pass);
        since_progress += o_.sample_every;
        if (progress && since_progress >= kProgressSteps) {
          since_progress = 0;
          report_progress(progress, pass, passes, pass_clock, t0);
        }
        // Checkpoints between samples (where an uninterrupted run also ends a run() call).
        const bool stop_here = o_.checkpoint.stop_after_step > 0 && sim_.step() >= o_.checkpoint.stop_after_step &&
                               tool_->lowest_point().x() < travel_.end;
        if (checkpointing() && (stop_here || seconds_since(last_checkpoint) >= o_.checkpoint.every_seconds)) {
          write_checkpoint(pass_clock, t0, cpu0);
          last_checkpoint = Clock::now();
        }
        if (stop_here) {
          result_.interrupted = true;
          result_.history = state_.history;
          return false;
        }
      }
      if (o_.frame) o_.frame(sim_, *tool_, pass);
      finish_pass(pass, pass_clock);
    }
    return true;
  }

  /// The whole run's figures, once every pass is in.
  void finish() {
    result_.pass1 = state_.pass1;
    result_.history = state_.history;
    result_.state_hash = sim_.state_hash();
    result_.broken_bonds = sim_.broken_bonds();
    result_.steps = std::size_t(sim_.step());
    const auto& st = sim_.statistics();
    result_.awake_fraction = st.free_sphere_steps > 0.0 ? st.awake_sphere_steps / st.free_sphere_steps : 1.0;
    result_.ejected = st.ejected;
    result_.engine_seconds = st.seconds;
    result_.time_step = sim_.time_step();
  }

 private:
  bool checkpointing() const { return !o_.checkpoint.file.empty(); }

  void begin_pass(int pass) {
    if (pass == 2) {
      // As on a linear cutting machine, the first pass's debris is cleared before the
      // disc is set down for the second: it would lie in the second groove's path, and
      // a chip in the air where the disc comes down would be inside it.
      state_.debris_cleared = sim_.remove_spheres(debris_spheres(sim_));
      tool_->move_to(Eigen::Vector3d(travel_.start, geometry_.second_cut_y, profile_.max_radius() - o_.penetration));
    }
    state_.pass = pass;
    state_.pass_started = true;
    state_.step0 = sim_.step();
    state_.work0 = tool_->loads().work;
    state_.bonds0_tension = sim_.bond_counts().broken_tension;
    state_.bonds0_shear = sim_.bond_counts().broken_shear;
    state_.outside0 = broken_bonds_outside_band(sim_, geometry_);
    state_.detached0 = detachment_->count(state_.volume0);
    state_.first_sample = state_.history.size();
    state_.next_frame = travel_.start + o_.frame_every;
    state_.pass_wall = 0.0;
  }

  /// Runs sample_every steps and appends their mean loads to the history (and a frame when due).
  void take_sample(int pass) {
    DiscCutterTool& tool = *tool_;
    const std::size_t cutter_index = cutter_index_;
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
    double weight = 0.0, spin_torque = 0.0, spin = 0.0;
    std::size_t contacts = 0;
    sim_.run(o_.sample_every, [&](const Simulation& s) {
      force += tool.loads().force;
      spin_torque += tool.loads().torque.y();
      spin += tool.angular_velocity().y();
      contacts = tool.loads().contacts;
      // Where the cutter touches: contact points weighted by their force.
      const auto& bp = s.boundary_pairs();
      const Eigen::Vector3d low = tool.lowest_point();
      for (std::size_t q = 0; q < bp.size(); ++q) {
        if (bp.boundary[q] != cutter_index) continue;
        const double f = std::sqrt(bp.fx[q] * bp.fx[q] + bp.fy[q] * bp.fy[q] + bp.fz[q] * bp.fz[q]);
        moment += f * (Eigen::Vector3d(bp.cx[q], bp.cy[q], bp.cz[q]) - Eigen::Vector3d(low.x(), 0, 0));
        weight += f;
      }
    });
    force /= double(o_.sample_every);
    spin_torque /= double(o_.sample_every);
    spin /= double(o_.sample_every);
    const Eigen::Vector3d centroid = weight > 0.0 ? Eigen::Vector3d(moment / weight) : Eigen::Vector3d::Zero();
    const BondCounts b = sim_.bond_counts();
    state_.history.push_back(
        {pass, sim_.time(), tool.lowest_point().x() - 0.5 * o_.speed * sim_.time_step() * double(o_.sample_every),
         force.z(), -force.x(), force.y(), b.broken(), contacts, centroid.x(), centroid.z(), spin_torque, spin});
    if (o_.frame && o_.frame_every > 0.0 && tool.lowest_point().x() >= state_.next_frame) {
      o_.frame(sim_, tool, pass);
      state_.next_frame += o_.frame_every;
    }
  }

  void report_progress(const std::function<void(const LinearCuttingProgress&)>& progress, int pass, int passes,
                       Clock::time_point pass_clock, Clock::time_point t0) const {
    const double x = tool_->lowest_point().x();
    const double done = (x - travel_.start) / (travel_.end - travel_.start);
    const double pass_wall = state_.pass_wall + seconds_since(pass_clock);
    const double eta = done > 0.0 ? pass_wall * (1.0 - done) / done + (pass < passes ? pass_wall / done : 0.0) : 0.0;
    progress({pass, x, travel_.end, sim_.time(), state_.wall + seconds_since(t0), eta, std::size_t(sim_.step())});
  }

  void write_checkpoint(Clock::time_point pass_clock, Clock::time_point t0, double cpu0) {
    CuttingState saved = state_;
    saved.pass_wall += seconds_since(pass_clock);
    saved.wall += seconds_since(t0);
    saved.cpu += process_cpu_seconds() - cpu0;
    write_cutting_checkpoint(o_.checkpoint.file, identity_, sim_, saved);
    ++result_.checkpoints_written;
  }

  /// The pass's results: forces over the steady part, work, damage, detached rock.
  void finish_pass(int pass, Clock::time_point pass_clock) {
    PassResult& r = pass == 1 ? state_.pass1 : result_.pass2;
    const std::vector<ForceSample> samples(state_.history.begin() + std::ptrdiff_t(state_.first_sample),
                                           state_.history.end());
    const auto [a, b] = find_steady_part(samples, geometry_.chord, geometry_.length);
    std::vector<double> fn, fr, fs, fe;
    for (std::size_t k = a; k < b; ++k) {
      fn.push_back(samples[k].normal);
      fr.push_back(samples[k].rolling);
      fs.push_back(samples[k].side);
      // The moment's share of the work, T_y·ω per v of travel: ω = v/R when prescribed.
      fe.push_back(tool_->free_spin() ? samples[k].rolling - samples[k].spin_torque * samples[k].spin / o_.speed
                                      : samples[k].rolling - samples[k].spin_torque / tool_->radius());
    }
    const std::size_t batch = standard_error_batch(samples, a, b, geometry_.chord);
    r.normal = force_statistics(fn, batch);
    r.rolling = force_statistics(fr, batch);
    r.side = force_statistics(fs, batch);
    r.rolling_equivalent = force_statistics(fe, batch);
    r.steady_samples = b - a;
    if (b > a) {
      r.steady_from = samples[a].cutter_x;
      r.steady_to = samples[b - 1].cutter_x;
    }
    r.specific_energy = r.rolling.mean / (o_.penetration * o_.spacing);
    r.cutter_work = tool_->loads().work - state_.work0;
    double volume1 = 0.0;
    r.detached_particles = detachment_->count(volume1) - state_.detached0;
    r.excavated_volume = volume1 - state_.volume0;
    r.specific_energy_by_volume = r.excavated_volume > 0.0 ? r.cutter_work / r.excavated_volume : 0.0;
    const BondCounts bonds1 = sim_.bond_counts();
    r.broken_bonds_tension = bonds1.broken_tension - state_.bonds0_tension;
    r.broken_bonds_shear = bonds1.broken_shear - state_.bonds0_shear;
    r.broken_bonds_outside_band = broken_bonds_outside_band(sim_, geometry_) - state_.outside0;
    r.debris_cleared = pass == 2 ? state_.debris_cleared : 0;
    r.steps = std::size_t(sim_.step() - state_.step0);
    r.wall_seconds = state_.pass_wall + seconds_since(pass_clock);
    state_.pass_started = false;
    state_.pass = pass + 1;
  }

  const LinearCuttingOptions& o_;
  const CuttingBlockGeometry& geometry_;
  const DiscCutterProfile profile_;
  const PassTravel travel_;
  Simulation sim_;
  LinearCuttingResult& result_;
  const RunIdentity identity_;
  std::unique_ptr<DetachmentCounter> detachment_;
  DiscCutterTool* tool_ = nullptr;
  std::size_t cutter_index_ = 0;
  CuttingState state_;
};

}  // namespace

LinearCuttingResult run_linear_cutting_test(const LabMaterial& material, const models::DiscCutter& cutter,
                                            const LinearCuttingOptions& o, tbb::task_arena* arena,
                                            const std::function<void(const LinearCuttingProgress&)>& progress) {
  material.validate();
  cutter.validate("cutter");
  o.validate(cutter);
  const auto t0 = Clock::now();
  const double cpu0 = process_cpu_seconds();
  LinearCuttingResult result;
  double resumed_wall = 0.0, resumed_cpu = 0.0;  // wall and CPU time spent before the checkpoint a run resumed from
  auto body = [&] {
    // The block (packed, carved, loose grains left out, base fixed) and the two cut lines.
    const CuttingBlock block = make_cutting_block(material, cutter, o);
    record_block(block, result);
    CutRun run(material, cutter, o, block, result);
    run.resume_if_asked(resumed_wall, resumed_cpu);
    if (run.run_passes(t0, cpu0, progress)) run.finish();
  };
  if (arena)
    arena->execute(body);
  else
    body();
  result.wall_seconds = resumed_wall + seconds_since(t0);  // a resumed run counts the time before the kill too
  result.cpu_seconds = resumed_cpu + (process_cpu_seconds() - cpu0);
  return result;
}

}  // namespace tbmdem::dem
