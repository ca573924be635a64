// Keyword arguments checked as the command line checks its options.
#include <cmath>
#include <functional>
#include <map>

#include "handles.hpp"
#include "released.hpp"

namespace gyrorig::python {

namespace {

std::string type_name(py::handle v) { return py::str(py::type::handle_of(v).attr("__name__")); }

long whole_argument(py::handle value, const std::string& key, long lo, long hi) {
  if (py::isinstance<py::bool_>(value) || !py::isinstance<py::int_>(value)) {
    input_error(key, "expected a whole number, got " + type_name(value));
  }
  const py::int_ v = value.cast<py::int_>();
  if (v < py::int_(lo) || v > py::int_(hi)) {
    input_error(key, std::string(py::str(value)) + " is out of range: must be " +
                         std::to_string(lo) + " to " + std::to_string(hi));
  }
  return value.cast<long>();
}

}  // namespace

double number_argument(py::handle value, const std::string& key, const io::Domain& domain) {
  if (py::isinstance<py::bool_>(value) ||
      !(py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value))) {
    input_error(key, "expected a number, got " + type_name(value));
  }
  return io::checked(value.cast<double>(), domain, core::Where{"", 0, key});
}

std::optional<double> optional_number(py::handle value, const std::string& key,
                                      const io::Domain& domain) {
  if (value.is_none()) return std::nullopt;
  return number_argument(value, key, domain);
}

calib::CalibrationOptions calibration_options(const py::kwargs& options,
                                              const std::string& function) {
  using Set = std::function<void(calib::CalibrationOptions&, py::handle, const std::string&)>;
  const auto number = [](double calib::CalibrationOptions::*field, const io::Domain& d) {
    return Set(
        [field, domain = &d](calib::CalibrationOptions& o, py::handle v, const std::string& key) {
          o.*field = number_argument(v, key, *domain);
        });
  };
  static const io::Domain kRelStd{core::Range::between(0.0, 1.0), false, false,
                                  "a relative standard uncertainty, 0 for none"};
  // The command line's --cutoff-Hz ... --max-delay-s, with --no-delay as compensate_delay.
  const std::map<std::string, Set> setters{
      {"cutoff_Hz", number(&calib::CalibrationOptions::cutoff_Hz, io::domain::kFilterEdgeHz)},
      {"stop_Hz", number(&calib::CalibrationOptions::stop_Hz, io::domain::kFilterEdgeHz)},
      {"attenuation_dB",
       number(&calib::CalibrationOptions::attenuation_dB, io::domain::kAttenuationDb)},
      {"min_rate_dps", number(&calib::CalibrationOptions::min_rate_dps, io::domain::kMinRateDps)},
      {"max_delay_s", number(&calib::CalibrationOptions::max_delay_s, io::domain::kMaxDelayS)},
      {"clock_tolerance_ppm",
       number(&calib::CalibrationOptions::clock_tolerance_ppm, io::domain::kClockTolerancePpm)},
      {"pot_slope_rel_std", number(&calib::CalibrationOptions::pot_slope_rel_std, kRelStd)},
      {"pot_order",
       [](auto& o, py::handle v, const auto& key) {
         o.pot_order = static_cast<int>(whole_argument(v, key, 0, 5));
       }},
      {"bootstrap_replicates",
       [](auto& o, py::handle v, const auto& key) {
         o.bootstrap_replicates = static_cast<int>(whole_argument(v, key, 20, 100000));
       }},
      {"seed",
       [](auto& o, py::handle v, const auto& key) {
         o.seed = static_cast<std::uint64_t>(
             whole_argument(v, key, 0, std::numeric_limits<long>::max()));
       }},
      {"compensate_delay",
       [](auto& o, py::handle v, const auto& key) {
         if (!py::isinstance<py::bool_>(v)) input_error(key, "expected True or False");
         o.compensate_delay = v.cast<bool>();
       }},
      {"zero_rate_scale",
       [](auto& o, py::handle v, const auto& key) {
         if (!py::isinstance<py::bool_>(v)) input_error(key, "expected True or False");
         o.zero_rate_scale = v.cast<bool>();
       }},
  };
  calib::CalibrationOptions out;
  for (auto [k, v] : options) {
    const std::string name = k.cast<std::string>();
    const auto it = setters.find(name);
    if (it == setters.end()) {
      std::string known;
      for (const auto& [n, s] : setters) known += (known.empty() ? "" : ", ") + n;
      input_error(function + "(" + name + ")", "unknown option; the options are " + known);
    }
    it->second(out, v, function + "(" + name + ")");
  }
  return out;
}

}  // namespace gyrorig::python
