// A fidelity study killed in the middle of a cut and started again resumes that cut
// from its checkpoint, to the bits of a study that was never stopped (the
// paper-case table takes hours).
#include <gtest/gtest.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/small_cutting_scene.hpp"
#include "tbmdem/models/validation.hpp"
#include "tbmdem/scenes/linear_cutting.hpp"
#include "tbmdem/studies/cutting_fidelity_study.hpp"

using namespace tbmdem::dem;

namespace {

/// The reference alone (no knob, one seed): the small scene with a short steady part.
CuttingFidelityOptions small_study() {
  CuttingFidelityOptions o;
  LinearCuttingOptions& ref = o.reference;
  ref.spacing = 0.03;
  ref.penetration = 0.003;
  ref.speed = 10.0;
  ref.margins.steady_length = 0.01;
  ref.margins.side = 0.02;
  ref.margins.below = 0.02;
  o.reference_radius = 3e-3;
  o.seeds = 1;
  o.vary_sleeping = false;
  return o;
}

FidelityTable study(const CuttingFidelityOptions& o) {
  const MaterialForRadius material = [](double) {
    return ResolutionMaterial{tbmdem::test::small_scene_rock(), "small-scene granite", ""};
  };
  tbb::task_arena arena(2);
  return run_cutting_fidelity_study(material, tbmdem::test::small_cutter(), o, &arena);
}

}  // namespace

TEST(FidelityStudy, KilledStudyResumedFromItsCheckpointEqualsTheStraightStudy) {
  const FidelityTable straight = study(small_study());
  ASSERT_EQ(straight.runs().size(), 1u);
  const FidelityRun& whole = straight.runs()[0];

  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("tbmdem_fidelity_resume_" + std::to_string(::getpid()));
  CuttingFidelityOptions killed = small_study();
  killed.checkpoint_dir = dir;
  killed.checkpoint_every_seconds = 1e9;  // only the stop below writes one
  killed.reference.checkpoint.stop_after_step = whole.steps / 2;
  EXPECT_THROW(study(killed), tbmdem::SimulationError);
  const auto checkpoint = dir / "run-0.checkpoint";
  ASSERT_TRUE(std::filesystem::exists(checkpoint)) << "the stopped cut left its checkpoint";

  CuttingFidelityOptions resumed = killed;
  resumed.reference.checkpoint.stop_after_step = 0;
  resumed.resume_checkpoints = true;
  const FidelityTable again = study(resumed);
  ASSERT_EQ(again.runs().size(), 1u);
  const FidelityRun& second = again.runs()[0];
  EXPECT_EQ(second.steps, whole.steps);
  ASSERT_EQ(second.values.size(), whole.values.size());
  for (std::size_t k = 0; k < whole.values.size(); ++k) EXPECT_EQ(second.values[k], whole.values[k]) << k;
  EXPECT_FALSE(std::filesystem::exists(checkpoint)) << "a finished cut's checkpoint is removed";
  std::filesystem::remove_all(dir);
}

// A checkpoint of another format (an older program's) cannot be resumed: `tbm cut
// --resume` refuses it with a sentence, and a resumed study starts that run again
// instead of stopping, to the same values as a study never stopped.
TEST(FidelityStudy, CheckpointOfAnotherFormatIsRunAgainNotResumed) {
  const FidelityTable straight = study(small_study());
  const FidelityRun& whole = straight.runs()[0];
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("tbmdem_fidelity_format_" + std::to_string(::getpid()));
  CuttingFidelityOptions killed = small_study();
  killed.checkpoint_dir = dir;
  killed.checkpoint_every_seconds = 1e9;
  killed.reference.checkpoint.stop_after_step = whole.steps / 2;
  EXPECT_THROW(study(killed), tbmdem::SimulationError);
  const auto checkpoint = dir / "run-0.checkpoint";
  {  // the format version follows the 8-byte magic: make it 2
    std::fstream f(checkpoint, std::ios::in | std::ios::out | std::ios::binary);
    ASSERT_TRUE(f.good());
    const std::uint32_t old_version = 2;
    f.seekp(8);
    f.write(reinterpret_cast<const char*>(&old_version), sizeof old_version);
  }
  LinearCuttingOptions cut = killed.reference;
  cut.checkpoint.file = checkpoint;
  cut.checkpoint.resume = true;
  cut.checkpoint.stop_after_step = 0;
  try {
    tbb::task_arena arena(2);
    run_linear_cutting_test(tbmdem::test::small_scene_rock(), tbmdem::test::small_cutter(), cut, &arena);
    ADD_FAILURE() << "a checkpoint of format 2 was resumed";
  } catch (const tbmdem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has format version 2 but this build reads version"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("delete it to start the cut again"), std::string::npos) << e.what();
  }

  CuttingFidelityOptions resumed = killed;
  resumed.reference.checkpoint.stop_after_step = 0;
  resumed.resume_checkpoints = true;
  const FidelityTable again = study(resumed);
  ASSERT_EQ(again.runs().size(), 1u);
  EXPECT_EQ(again.runs()[0].steps, whole.steps);
  for (std::size_t k = 0; k < whole.values.size(); ++k) EXPECT_EQ(again.runs()[0].values[k], whole.values[k]) << k;
  EXPECT_FALSE(std::filesystem::exists(checkpoint));
  std::filesystem::remove_all(dir);
}

TEST(FidelityStudy, CheckpointIntervalMustBePositive) {
  CuttingFidelityOptions o = small_study();
  o.checkpoint_dir = "somewhere";
  o.checkpoint_every_seconds = 0.0;
  EXPECT_THROW(o.validate(tbmdem::test::small_cutter()), tbmdem::InputError);
}
