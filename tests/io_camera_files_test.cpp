// The camera's files (io/src/camera_files.cpp): camera.json read back is what the drawing's
// own tracker parameters say, frames.csv reads back what was written, and a bad line is
// refused with the file and line.
#include "gyrorig/io/camera_files.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "gyrorig/core/error.hpp"
#include "gyrorig/renders/pinhole.hpp"
#include "gyrorig/scene/scene.hpp"
#include "gyrorig/sim/rig_model.hpp"

namespace gyrorig::io {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("gyrorig_io_cam_" + std::to_string(::getpid()) + name);
}

TEST(CameraFiles, CameraJsonReadsBackThePinholeAndTheMarkers) {
  const scene::Scene s = scene::load_scene(scene::default_scene_path());
  const sim::RigModel model(s.rig, s.trial.release_deg);
  const renders::RigDrawing drawing(model, s.camera);
  const renders::PinholeCamera pin = renders::pinhole_camera(s.camera);
  // Through text, as a lab would have the file.
  const calib::OpticalTrackerParams t =
      tracker_params(nlohmann::json::parse(camera_json(drawing).dump(2)), "camera.json");
  EXPECT_EQ(t.camera.fx_px, pin.fx_px);
  EXPECT_EQ(t.camera.cy_px, pin.cy_px);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(t.camera.p_GC[i], pin.X_GC.p[static_cast<std::size_t>(i)]);
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(t.camera.R_GC(i, j), pin.X_GC.R[static_cast<std::size_t>(3 * i + j)]);
    }
  }
  EXPECT_EQ(t.arm.plane_offset_m, drawing.markers().arm_B[2]);
  EXPECT_EQ(t.pivot.radius_m, drawing.markers().radius_m);
  EXPECT_EQ(t.arm.color_rgb[0], s.camera.markers.arm_color_rgb[0]);
}

TEST(CameraFiles, CameraJsonMissingKeysAndShortListsAreRefused) {
  nlohmann::json j = {{"fx_px", 1.0}};
  try {
    tracker_params(j, "x/camera.json");
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x/camera.json: "), std::string::npos) << e.what();
  }
}

TEST(CameraFiles, FramesCsvRoundTripAndBadLines) {
  std::vector<FrameRow> rows(3);
  for (int k = 0; k < 3; ++k) rows[static_cast<std::size_t>(k)] = {k, 0.1 * k + 5.0};
  const fs::path f = scratch("frames.csv");
  std::ofstream(f) << frames_csv(rows);
  const auto back = read_frames_csv(f);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[2].frame, 2);
  EXPECT_DOUBLE_EQ(back[2].t_s, 5.2);
  // The truth file carries the angle beside each frame, not in frames.csv.
  rows[1].theta_deg = -12.5;
  EXPECT_NE(frames_truth_csv(rows).find("1,5.100000,-12.5,"), std::string::npos);
  EXPECT_EQ(frames_csv(rows).find("-12.5"), std::string::npos);
  std::ofstream(f) << "frame,t_s\n0,1.0\n1.5,1.1\n";
  try {
    read_frames_csv(f);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":3: frame must be a whole number"), std::string::npos)
        << e.what();
  }
  fs::remove(f);
}

// A frame number past int (found fuzzing frames.csv): the cast to int was undefined
// behaviour (UBSan: "1e+10 is outside the range of representable values of type 'int'");
// now it is refused like any other frame number that is not a whole number >= 0.
TEST(CameraFiles, FramesCsvFrameNumberPastIntIsRefused) {
  const fs::path f = scratch("frames_big.csv");
  for (const char* big : {"1e10", "2147483648", "1000000001", "1e300"}) {
    std::ofstream(f) << "frame,t_s\n0,1.0\n" << big << ",1.1\n";
    try {
      read_frames_csv(f);
      ADD_FAILURE() << big << ": no error";
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(":3: frame must be a whole number from 0 to 10^9"),
                std::string::npos)
          << e.what();
    }
  }
  // The largest frame number (10^9: over 100 days of frames at 100 Hz) is still one.
  std::ofstream(f) << "frame,t_s\n1000000000,1.0\n";
  EXPECT_EQ(read_frames_csv(f).at(0).frame, 1000000000);
  fs::remove(f);
}

// The input fuzz_camera_json found: an R_GC entry of -0.7386e1903, past double, made the
// JSON parser throw out_of_range (not parse_error), which escaped as an internal error.
TEST(CameraFiles, CameraJsonNumberPastDoubleIsInvalidJson) {
  const fs::path f = scratch("camera_big.json");
  std::ofstream(f) << R"({"R_GC": [0.8, 0.2, -0.7386362444091e1903], "fx_px": 785.0})";
  try {
    read_camera_json(f);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(f.string() + ": not valid JSON (", 0), 0u) << e.what();
  }
  fs::remove(f);
}

}  // namespace
}  // namespace gyrorig::io
