#include "camera_stage.hpp"

#include "commands.hpp"
#include "gyrorig/core/error.hpp"
#include "render_stage.hpp"

namespace gyrorig::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* const kHowToMake =
    "--camera needs the frames of the swing: run `gyrorig simulate --frames` or "
    "`gyrorig render` on this folder first";

}  // namespace

void require_camera_files(const fs::path& dir) {
  for (const fs::path& p : {dir / "frames.csv", dir / "camera.json"}) {
    if (!fs::is_regular_file(p)) throw InputError(p.string() + " not found; " + kHowToMake);
  }
  if (!fs::is_directory(dir / "frames")) {
    throw InputError((dir / "frames").string() + "/ not found; " + kHowToMake);
  }
}

std::vector<CameraCalibration> calibrate_against_camera(const fs::path& dir,
                                                        const pipeline::LoadedInputs& li,
                                                        const calib::CalibrationResult& r) {
  require_camera_files(dir);
  OpticalTrack track;
  try {
    track = track_frames(dir);
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) + " (" + kHowToMake + ")");
  }
  const auto nf = static_cast<Eigen::Index>(track.t_s.size());
  calib::CameraReferenceInput in;
  in.frame_t_s = Eigen::Map<const Eigen::VectorXd>(track.t_s.data(), nf);
  in.theta_deg = Eigen::Map<const Eigen::VectorXd>(track.theta_deg.data(), nf);
  in.gyro_t_s = li.input.t_s;
  std::vector<CameraCalibration> out;
  for (std::size_t k = 0; k < r.gyros.size(); ++k) {
    const auto& g = r.gyros[k];
    in.gyro_V = li.input.gyros[k].V;
    in.zero_bias_V = g.zero_bias_V.value;
    in.delay_s = g.delay_s;
    try {
      out.push_back({g.name, calib::camera_scale(in)});
    } catch (const core::InputError& e) {
      throw InputError((dir / "frames.csv").string() + ": " + e.what());
    }
  }
  return out;
}

json camera_json(const calib::CameraScale& s) {
  return {{"frames_used", s.frames_used},
          {"frames_rejected", s.frames_rejected},
          {"frames_outside_recording", s.frames_outside},
          {"intervals", s.intervals},
          {"zero_bias_offset_V", s.zero_bias_offset_V},
          {"residual_rms_Vs", s.residual_rms_Vs},
          {"gyro_noise_V2s", s.gyro_noise_V2s},
          {"optical_noise_Vs", s.optical_noise_Vs},
          {"tau_intervals", s.tau_intervals}};
}

}  // namespace gyrorig::app
