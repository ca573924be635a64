#include "gyrorig/dataset/trial_record.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "chunk_codec.hpp"

namespace gyrorig::dataset {

std::string unit_of_key(const std::string& name) {
  // gyrorig's names end in their unit (scenes/README.md); the longest suffix that matches wins,
  // so scale_V_per_dps is V/(deg/s), not deg/s.
  static const std::pair<const char*, const char*> kSuffixes[] = {
      {"_V_per_dps", "V/(deg/s)"},
      {"_dps_per_rtHz", "deg/s/sqrt(Hz)"},
      {"_dps_per_rts", "(deg/s)/sqrt(s)"},
      {"_dps_per_g", "(deg/s)/g"},
      {"_dps_per_C", "(deg/s)/degC"},
      {"_pct_per_C", "%/degC"},
      {"_g_per_rtHz", "g/sqrt(Hz)"},
      {"_V_per_rtHz", "V/sqrt(Hz)"},
      {"_V_per_g", "V/g"},
      {"_V_per_deg", "V/deg"},
      {"_Nms_per_rad", "N m s/rad"},
      {"_C_per_s", "degC/s"},
      {"_kg_m2", "kg m^2"},
      {"_m_s2", "m/s^2"},
      {"_rad_s2", "rad/s^2"},
      {"_rad_s", "rad/s"},
      {"_dps2", "deg/s^2"},
      {"_pct_fs", "% of full scale"},
      {"_Nm", "N m"},
      {"_dps", "deg/s"},
      {"_deg", "deg"},
      {"_rad", "rad"},
      {"_Hz", "Hz"},
      {"_kg", "kg"},
      {"_mV", "mV"},
      {"_dB", "dB"},
      {"_ppm", "ppm"},
      {"_pct", "%"},
      {"_ns", "ns"},
      {"_mm", "mm"},
      {"_V", "V"},
      {"_s", "s"},
      {"_m", "m"},
      {"_g", "g"},
      {"_C", "degC"},
      {"_bits", "bit"}};
  std::size_t best = 0;
  std::string unit = "1";
  for (const auto& [suffix, u] : kSuffixes) {
    const std::string s = suffix;
    if (s.size() > best && name.size() > s.size() &&
        name.compare(name.size() - s.size(), s.size(), s) == 0) {
      best = s.size();
      unit = u;
    }
  }
  return unit;
}

std::vector<std::int64_t> nanoseconds(const std::vector<double>& t_s, const std::string& what) {
  std::vector<std::int64_t> ns(t_s.size());
  for (std::size_t k = 0; k < t_s.size(); ++k) {
    ns[k] = static_cast<std::int64_t>(std::llround(t_s[k] * 1e9));
    // Tools that take nanoseconds (rosbag, Kalibr, EuRoC's layout) need a strict order.
    if (k > 0 && ns[k] <= ns[k - 1]) {
      throw std::runtime_error(what + ": time stamps " + std::to_string(ns[k - 1]) + " and " +
                               std::to_string(ns[k]) + " ns are not strictly increasing");
    }
  }
  return ns;
}

Column nanoseconds_column(const Column& t_s, const std::string& what) {
  Column c{"t_ns", "ns", {}, nanoseconds(t_s.values, what), {}};
  return c;
}

void compress_record(TrialRecord& r) {
  for (auto* columns : {&r.recording, &r.truth, &r.frames.columns}) {
    for (auto& c : *columns) {
      if (!c.chunks.empty() || c.size() == 0) continue;
      c.chunks = c.is_int() ? codec::encode(c.ints.data(), c.ints.size(), 8, true)
                            : codec::encode(c.values.data(), c.values.size(), 8, true);
    }
  }
  auto& f = r.frames;
  if (f.chunks.empty()) f.chunks = codec::encode_frames(f.rgb.data(), f.count(), f.frame_bytes());
}

}  // namespace gyrorig::dataset
