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

CameraEvidence camera_evidence(const fs::path& dir, const pipeline::LoadedInputs& li) {
  require_camera_files(dir);
  CameraEvidence out;
  try {
    out.track = track_frames(dir);
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) + " (" + kHowToMake + ")");
  }
  const auto nf = static_cast<Eigen::Index>(out.track.t_s.size());
  calib::ClockFitInput in;
  in.frame_t_s = Eigen::Map<const Eigen::VectorXd>(out.track.t_s.data(), nf);
  in.theta_deg = Eigen::Map<const Eigen::VectorXd>(out.track.theta_deg.data(), nf);
  in.t_s = li.input.t_s;
  in.pot_V = li.input.pot_V;
  try {
    out.clock = calib::fit_logger_clock(in);
  } catch (const core::InputError& e) {
    throw InputError((dir / "frames.csv").string() + ": the logger's clock: " + e.what());
  }
  return out;
}

std::vector<CameraCalibration> calibrate_against_camera(const fs::path& dir,
                                                        const OpticalTrack& track,
                                                        const pipeline::LoadedInputs& li,
                                                        const calib::CalibrationResult& r) {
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
          {"tau_intervals", s.tau_intervals},
          {"kc_gyro_std_V_per_dps", s.kc_gyro_std_V_per_dps},
          {"kc_optical_std_V_per_dps", s.kc_optical_std_V_per_dps},
          {"zero_rate",
           {{"kc_V_per_dps", s.zero_rate_kc_V_per_dps.value},
            {"std_error", s.zero_rate_kc_V_per_dps.std_error},
            {"dof", s.zero_rate_kc_V_per_dps.dof},
            {"kc_gyro_std_V_per_dps", s.zero_rate_kc_gyro_std_V_per_dps},
            {"kc_optical_std_V_per_dps", s.zero_rate_kc_optical_std_V_per_dps},
            {"cubic_V_per_dps3", s.cubic_V_per_dps3}}}};
}

json logger_clock_json(const calib::LoggerClock& c) {
  return {{"reference", "the camera's frame times (frames.csv), through the pot's angle"},
          {"rate_error_ppm", c.rate_error_ppm()},
          {"rate_error_std_ppm", c.rate_std * 1e6},
          {"offset_s", c.offset_s},
          {"frames_used", c.frames_used},
          {"frames_rejected", c.frames_rejected},
          {"residual_rms_deg", c.residual_rms_deg},
          {"tau_frames", c.tau_frames},
          {"times_corrected", true}};
}

}  // namespace gyrorig::app
