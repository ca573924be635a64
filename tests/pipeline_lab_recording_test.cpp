// A trial's recording in memory (pipeline::lab_recording) maps to the very calib input that
// its files, written and read back, map to (load_calibration_inputs): every sample, the
// static table, the rest periods, the release and the datasheet values.
#include <gtest/gtest.h>
#include <unistd.h>

#include "gyrorig/io/atomic_file.hpp"
#include "gyrorig/io/recording_files.hpp"
#include "gyrorig/pipeline/trial.hpp"

namespace gyrorig::pipeline {
namespace {

namespace fs = std::filesystem;

TEST(LabRecording, MapsAsItsFilesDo) {
  const auto dir = fs::path(scene::default_scene_path()).parent_path();
  const scene::Scene s =
      scene::load_scene((dir / "paper_idg500.yaml").string(), {"trial.max_duration_s=20"});
  TrialOptions o;
  o.calibrate = false;
  const TrialResult r = run_trial(s, o);
  const fs::path out = fs::temp_directory_path() / ("gyrorig_lab_" + std::to_string(::getpid()));
  io::ensure_directory(out);
  io::write_file_atomic(out / "recording.csv", io::recording_csv(r.sensors.recording));
  io::write_file_atomic(out / "recording.json",
                        io::recording_json(s, r.sensors.recording).dump(2) + "\n");
  io::write_file_atomic(out / "pot_static.csv", io::pot_static_csv(r.sensors.pot_static));
  const LoadedInputs files = load_calibration_inputs(out, {});
  const LoadedInputs memory = calibration_inputs(lab_recording(s, r.sensors), {});
  fs::remove_all(out);

  const calib::CalibrationInput &a = files.input, &b = memory.input;
  EXPECT_EQ(a.t_s, b.t_s);
  EXPECT_EQ(a.pot_V, b.pot_V);
  ASSERT_EQ(a.gyros.size(), b.gyros.size());
  ASSERT_GE(a.gyros.size(), 1u);
  for (std::size_t k = 0; k < a.gyros.size(); ++k) {
    EXPECT_EQ(a.gyros[k].name, b.gyros[k].name);
    EXPECT_EQ(a.gyros[k].V, b.gyros[k].V);
    EXPECT_EQ(a.gyros[k].datasheet.nominal_scale_V_per_dps,
              b.gyros[k].datasheet.nominal_scale_V_per_dps);
    EXPECT_EQ(a.gyros[k].datasheet.part, b.gyros[k].datasheet.part);
  }
  ASSERT_TRUE(a.pot_static && b.pot_static);
  EXPECT_EQ(a.pot_static->pot_V, b.pot_static->pot_V);
  EXPECT_EQ(a.pot_static->angle_deg, b.pot_static->angle_deg);
  EXPECT_EQ(a.pot_static->pot_std_V, b.pot_static->pot_std_V);
  ASSERT_EQ(a.rest_periods.size(), b.rest_periods.size());
  EXPECT_EQ(a.rest_periods[0].end_s, b.rest_periods[0].end_s);
  EXPECT_EQ(a.release_t_s, b.release_t_s);
  EXPECT_EQ(a.gyro_lsb_V, b.gyro_lsb_V);
  EXPECT_EQ(files.sources.rows, memory.sources.rows);
  EXPECT_EQ(files.sources.gyro_columns, memory.sources.gyro_columns);
  EXPECT_EQ(files.sources.metadata, memory.sources.metadata);
}

}  // namespace
}  // namespace gyrorig::pipeline
