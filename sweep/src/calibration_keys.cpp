#include "gyrorig/sweep/calibration_keys.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "gyrorig/core/error.hpp"
#include "gyrorig/sweep/number_text.hpp"

namespace gyrorig::sweep {

const std::vector<std::string>& calibration_option_names() {
  static const std::vector<std::string> names = {"cutoff_Hz",       "stop_Hz",
                                                 "attenuation_dB",  "min_rate_dps",
                                                 "pot_order",       "bootstrap_replicates",
                                                 "max_delay_s",     "compensate_delay",
                                                 "zero_rate_scale", "clock_tolerance_ppm"};
  return names;
}

namespace {

enum class Low { kOpen, kClosed };

// A finite number in (min, max] or [min, max].
double number(const std::string& text, double min, Low low, double max) {
  double v = 0.0;
  if (!YAML::convert<double>::decode(YAML::Node(text), v) || !std::isfinite(v)) {
    throw core::InputError("expected a finite number, got '" + text + "'");
  }
  if ((low == Low::kOpen ? !(v > min) : v < min) || v > max) {
    throw core::InputError("value " + text + " is out of range: must be " +
                           (low == Low::kOpen ? "greater than " : "at least ") + number_text(min) +
                           " and at most " + number_text(max));
  }
  return v;
}

int whole(const std::string& text, int min, int max) {
  int v = 0;
  if (!YAML::convert<int>::decode(YAML::Node(text), v) || v < min || v > max) {
    throw core::InputError("expected a whole number from " + std::to_string(min) + " to " +
                           std::to_string(max) + ", got '" + text + "'");
  }
  return v;
}

bool boolean(const std::string& text) {
  bool v = false;
  if (!YAML::convert<bool>::decode(YAML::Node(text), v)) {
    throw core::InputError("expected true or false, got '" + text + "'");
  }
  return v;
}

}  // namespace

void set_calibration_option(calib::CalibrationOptions& o, const std::string& name,
                            const std::string& text) {
  if (name == "cutoff_Hz") {
    o.cutoff_Hz = number(text, 0.0, Low::kOpen, 1e6);
  } else if (name == "stop_Hz") {
    o.stop_Hz = number(text, 0.0, Low::kOpen, 1e6);
  } else if (name == "attenuation_dB") {
    o.attenuation_dB = number(text, 0.0, Low::kOpen, 300.0);
  } else if (name == "min_rate_dps") {
    o.min_rate_dps = number(text, 0.0, Low::kClosed, 1e6);
  } else if (name == "pot_order") {
    o.pot_order = whole(text, 0, 5);  // as gyrorig calibrate --pot-order
  } else if (name == "bootstrap_replicates") {
    o.bootstrap_replicates = whole(text, 20, 100000);  // as --bootstrap
  } else if (name == "max_delay_s") {
    o.max_delay_s = number(text, 0.0, Low::kClosed, 10.0);
  } else if (name == "compensate_delay") {
    o.compensate_delay = boolean(text);
  } else if (name == "zero_rate_scale") {
    o.zero_rate_scale = boolean(text);
  } else if (name == "clock_tolerance_ppm") {
    o.clock_tolerance_ppm = number(text, 0.0, Low::kClosed, 1e5);  // as --clock-tolerance-ppm
  } else {
    std::string list;
    for (const auto& n : calibration_option_names()) list += (list.empty() ? "" : ", ") + n;
    throw core::InputError("unknown calibration option: use one of " + list);
  }
}

}  // namespace gyrorig::sweep
