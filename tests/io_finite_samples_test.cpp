// No CSV writer writes nan or inf (issue 9: rate_random_walk_dps_per_rts=1e308 wrote -nan into
// recording.csv with exit 0): a non-finite sample is an InputError naming the file, the line
// and the channel.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "gyrorig/core/error.hpp"
#include "gyrorig/io/camera_files.hpp"
#include "gyrorig/io/recording_files.hpp"
#include "support/scene_error_of.hpp"

namespace gyrorig::io {
namespace {

using gyrorig::testing::scene_error_of;

TEST(FiniteSamples, RecordingCsvRefusesANanNamingTheChannel) {
  sensors::SuiteRecording r;
  r.channels = {{"pot", sensors::ChannelKind::kPotentiometer, 0, 0},
                {"idg300_gyro_y", sensors::ChannelKind::kGyro, 1, 2}};
  r.t_s = Eigen::VectorXd::LinSpaced(4, 0.0, 0.015);
  r.V = Eigen::MatrixXd::Constant(4, 2, 1.5);
  EXPECT_EQ(recording_csv(r).substr(0, 26), "t_s,pot_V,idg300_gyro_y_V\n");
  r.V(2, 1) = -std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(scene_error_of([&] { recording_csv(r); }),
            "recording.csv:4: idg300_gyro_y_V: the value is -nan, not a finite number; a parameter "
            "drives this channel beyond double range (a noise or drift term far above any real "
            "sensor's): nothing is written");
  r.V(2, 1) = 1.5;
  r.V(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_NE(
      scene_error_of([&] { recording_csv(r); }).find("recording.csv:2: pot_V: the value is inf"),
      std::string::npos);
}

TEST(FiniteSamples, PotStaticCsvRefusesANan) {
  std::vector<sensors::PotStaticRow> rows(3);
  rows[1].pot_std_V = std::nan("");
  EXPECT_NE(
      scene_error_of([&] { pot_static_csv(rows); }).find("pot_static.csv:3: pot_std_V: the value"),
      std::string::npos);
}

TEST(FiniteSamples, FramesCsvRefusesANanTime) {
  std::vector<FrameRow> rows(2);
  rows[1].frame = 1;
  rows[1].t_s = std::nan("");
  EXPECT_NE(scene_error_of([&] { frames_csv(rows); }).find("frames.csv:3: t_s: the value is nan"),
            std::string::npos);
  EXPECT_NE(scene_error_of([&] { frames_truth_csv(rows); }).find("frames_truth.csv:3: t_s"),
            std::string::npos);
}

}  // namespace
}  // namespace gyrorig::io
