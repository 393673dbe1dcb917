#include "tbmdem/calibration/lab_objective.hpp"

#include <tbb/parallel_for.h>

#include <cstring>
#include <type_traits>

#include "tbmdem/distributed/case_distribution.hpp"
#include "tbmdem/scenes/material.hpp"

namespace tbmdem::calibration {

static_assert(std::is_trivially_copyable_v<dem::LabProperties>, "lab results travel between ranks as their bytes");

std::vector<dem::LabProperties> run_lab_batch(std::size_t n,
                                              const std::function<dem::LabProperties(std::size_t)>& simulate,
                                              tbb::task_arena& arena, const distributed::RankGroup* ranks) {
  std::vector<dem::LabProperties> results(n);
  if (ranks == nullptr || ranks->size() <= 1) {
    // One task per point; each lab test's own parallel loops share the same arena, so
    // the arena's thread count bounds everything (no oversubscription).
    arena.execute([&] { tbb::parallel_for(std::size_t(0), n, [&](std::size_t k) { results[k] = simulate(k); }); });
    return results;
  }
  const auto texts = distributed::evaluate_cases(*ranks, n, [&](std::size_t k) {
    dem::LabProperties r;
    arena.execute([&] { r = simulate(k); });
    std::string bytes(sizeof r, '\0');
    std::memcpy(bytes.data(), &r, sizeof r);
    return bytes;
  });
  for (std::size_t k = 0; k < n; ++k) std::memcpy(&results[k], texts[k].data(), sizeof results[k]);
  return results;
}

LabObjective::LabObjective(MicroParameters parameters, dem::LabPropertiesOptions lab, tbb::task_arena& arena,
                           const distributed::RankGroup* ranks)
    : parameters_(std::move(parameters)), lab_(lab), arena_(arena), ranks_(ranks) {}

std::vector<dem::LabProperties> LabObjective::evaluate(const std::vector<std::vector<double>>& points) {
  std::vector<dem::LabProperties> out(points.size());
  std::vector<std::size_t> missing;  // first occurrence of each point not in the cache
  {
    std::lock_guard lock(mutex_);
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (const auto it = cache_.find(points[i]); it != cache_.end()) {
        out[i] = it->second;
        ++cache_hits_;
        continue;
      }
      bool repeated = false;
      for (const std::size_t j : missing) repeated = repeated || points[j] == points[i];
      if (!repeated) missing.push_back(i);
    }
  }
  // Materials are built (and validated) before any simulation starts.
  std::vector<dem::LabMaterial> materials;
  for (const std::size_t i : missing) materials.push_back(dem::make_lab_material(parameters_.material(points[i])));
  const std::vector<dem::LabProperties> results = run_lab_batch(
      missing.size(), [&](std::size_t k) { return dem::measure_lab_properties(materials[k], lab_); }, arena_, ranks_);
  std::lock_guard lock(mutex_);
  for (std::size_t k = 0; k < missing.size(); ++k) {
    cache_.emplace(points[missing[k]], results[k]);
    ++simulations_;
    simulation_seconds_ += results[k].wall_seconds;
  }
  for (std::size_t i = 0; i < points.size(); ++i) out[i] = cache_.at(points[i]);
  return out;
}

std::vector<dem::LabProperties> measure_on_seeds(const models::DemMaterial& material,
                                                 const dem::LabPropertiesOptions& lab,
                                                 const std::vector<std::uint64_t>& seeds, tbb::task_arena& arena,
                                                 const distributed::RankGroup* ranks) {
  const dem::LabMaterial lab_material = dem::make_lab_material(material);
  return run_lab_batch(
      seeds.size(),
      [&](std::size_t k) {
        dem::LabPropertiesOptions o = lab;
        o.seed = seeds[k];
        return dem::measure_lab_properties(lab_material, o);
      },
      arena, ranks);
}

}  // namespace tbmdem::calibration
