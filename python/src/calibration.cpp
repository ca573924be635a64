// gyrorig.calibrate and gyrorig.Calibration: calib::calibrate on a recording, its results as
// attributes and calibration.json's content as a dict.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "gyrorig/calib/method_scales.hpp"
#include "gyrorig/calib/scale_estimate.hpp"
#include "gyrorig/core/fields.hpp"
#include "gyrorig/core/outcomes.hpp"
#include "gyrorig/io/calibration_json.hpp"
#include "handles.hpp"
#include "released.hpp"

namespace gyrorig::python {

RecordingHandle trial_recording(const pipeline::TrialResult& trial) {
  RecordingHandle r;
  r.lab = pipeline::lab_recording(trial.scene, trial.sensors);
  r.describe = "of " + trial.scene.name + " seed " + std::to_string(trial.scene.seed) + ", " +
               std::to_string(r.lab.line.size()) + " samples";
  return r;
}

CalibrationHandle calibrate_recording(const RecordingHandle& recording,
                                      const calib::CalibrationOptions& options) {
  return run_released([&](const Cancel&) {
    const pipeline::LoadedInputs in =
        pipeline::calibration_inputs(recording.lab, recording.mapping);
    CalibrationHandle h;
    h.result =
        std::make_shared<const calib::CalibrationResult>(calib::calibrate(in.input, options));
    h.json = io::calibration_json(in.sources, *h.result, options);
    h.output_unit = in.sources.output_unit;
    return h;
  });
}

CalibrationHandle calibration_of(const std::shared_ptr<const pipeline::TrialResult>& trial,
                                 const calib::CalibrationOptions& options) {
  CalibrationHandle h;
  // Aliasing: the result lives inside the trial, which the handle keeps alive.
  h.result = std::shared_ptr<const calib::CalibrationResult>(trial, &*trial->calibration);
  h.json = io::calibration_json(trial->inputs->sources, *h.result, options);
  h.output_unit = trial->inputs->sources.output_unit;
  return h;
}

namespace {

std::string estimate_repr(const calib::Estimate& e) {
  return "<gyrorig.Estimate " + core::format_number(e.value) + " [" +
         core::format_number(e.ci95_lo) + ", " + core::format_number(e.ci95_hi) + "] (95 %)>";
}

void bind_estimates(py::module_& m) {
  py::class_<calib::Estimate>(m, "Estimate",
                              "One calibrated number with its standard uncertainty and 95 % "
                              "interval, in the unit of the attribute that holds it.")
      .def_readonly("value", &calib::Estimate::value)
      .def_readonly("std_error", &calib::Estimate::std_error)
      .def_readonly("ci95_lo", &calib::Estimate::ci95_lo)
      .def_readonly("ci95_hi", &calib::Estimate::ci95_hi)
      .def_property_readonly(
          "ci95", [](const calib::Estimate& e) { return std::pair(e.ci95_lo, e.ci95_hi); })
      .def_readonly("uncertainty", &calib::Estimate::uncertainty,
                    "How std_error was obtained, e.g. 'moving-block bootstrap'.")
      .def_readonly("dof", &calib::Estimate::dof)
      .def("__repr__", &estimate_repr);
  py::class_<calib::ScaleEstimate, calib::Estimate>(m, "ScaleEstimate",
                                                    "A scale factor Kc (V/(deg/s)) and its method.")
      .def_property_readonly("method", [](const calib::ScaleEstimate& s) {
        return std::string(calib::scale_method_name(s.method));
      });
}

void bind_output_filter(py::module_& m) {
  using F = calib::OutputFilter;
  py::class_<F>(m, "OutputFilter",
                "The gyro's output filter as the delay shows it, and the gain correction every "
                "scale factor carries (docs/calibrate.md).")
      .def_readonly("filtered_channel", &F::filtered_channel, "'gyro', 'reference' or 'none'.")
      .def_readonly("delay_s", &F::delay_s)
      .def_readonly("swing_frequency_Hz", &F::swing_frequency_Hz)
      .def_readonly("phase_deg", &F::phase_deg)
      .def_readonly("corner_Hz_first_order", &F::corner_Hz_first_order,
                    "The corner if the filter is one pole (0: no filter seen).")
      .def_readonly("corner_Hz_second_order", &F::corner_Hz_second_order,
                    "The corner if it is a second-order Butterworth (0: no filter seen).")
      .def_readonly("gain_correction", &F::gain_correction, "Kc at DC / Kc at the swing.")
      .def_readonly("gain_correction_rel_std", &F::gain_correction_rel_std)
      .def_readonly("gain_correction_min", &F::gain_correction_min)
      .def_readonly("gain_correction_max", &F::gain_correction_max);
}

// One gyro of a Calibration, with the unit its numbers are in: calib's numbers are the gyro's
// own unit (V, or a digital gyro's deg/s), so only the view knows which name is true.
struct GyroView {
  std::shared_ptr<const calib::CalibrationResult> result;  // keeps *gyro alive
  const calib::GyroCalibration* gyro = nullptr;
  std::string unit;  // "V" or "dps"
};

std::string scale_unit(const std::string& unit) {
  return unit == "dps" ? "(deg/s)/(deg/s)" : "V/(deg/s)";
}

template <class T>
auto member(const T calib::GyroCalibration::*field) {
  return [field](py::object self) {
    const auto& v = self.cast<const GyroView&>();
    return py::cast(&(v.gyro->*field), py::return_value_policy::reference_internal, self);
  };
}

// zero_bias_V for an analog gyro, zero_bias_dps for a digital one; the other name is absent
// (AttributeError, so hasattr says False) rather than a number in the wrong unit.
auto zero_bias_in(const std::string& unit) {
  return [unit](py::object self) {
    const auto& v = self.cast<const GyroView&>();
    if (v.unit != unit) {
      throw py::attribute_error("zero_bias_" + unit + ": this gyro's output is in " + v.unit +
                                "; read zero_bias_" + v.unit);
    }
    return py::cast(&v.gyro->zero_bias_V, py::return_value_policy::reference_internal, self);
  };
}

void bind_gyro(py::module_& m) {
  using G = calib::GyroCalibration;
  py::class_<GyroView>(m, "GyroCalibration",
                       "One gyro axis's calibration (units in the names; output_unit says "
                       "whether its output is V or a digital gyro's deg/s).")
      .def_property_readonly("name", [](const GyroView& v) { return v.gyro->name; })
      .def_property_readonly(
          "output_unit", [](const GyroView& v) { return v.unit; },
          "'V' (an analog gyro) or 'dps' (a digital gyro's own deg/s).")
      .def_property_readonly(
          "scale_unit", [](const GyroView& v) { return scale_unit(v.unit); },
          "The unit of every Kc: 'V/(deg/s)' or '(deg/s)/(deg/s)'.")
      .def_property_readonly("histogram_mode", member(&G::histogram_mode),
                             "Kc (output_unit per deg/s), the paper's method.")
      .def_property_readonly("least_squares", member(&G::least_squares),
                             "Kc (output_unit per deg/s), joint fit.")
      .def_property_readonly("total_least_squares", member(&G::total_least_squares),
                             "Kc (output_unit per deg/s), Deming.")
      .def_property_readonly("integrated", member(&G::integrated),
                             "Kc (output_unit per deg/s), no differentiation.")
      .def_property_readonly("anharmonic", member(&G::anharmonic),
                             "Kc (output_unit per deg/s) with no angle reference; NaN when absent.")
      .def_property_readonly(
          "anharmonic_absent_reason",
          [](const GyroView& v) {
            const auto& f = v.gyro->anharmonic_fit;
            return f.estimated ? std::string() : f.absent_reason;
          },
          "Why the anharmonic Kc is absent ('' when it was estimated).")
      .def_property_readonly("zero_bias_V", zero_bias_in("V"),
                             "ZB (V) with its 95 % interval; an analog gyro's only.")
      .def_property_readonly("zero_bias_dps", zero_bias_in("dps"),
                             "ZB (deg/s) with its 95 % interval; a digital gyro's only.")
      .def_property_readonly(
          "delay_s", [](const GyroView& v) { return v.gyro->delay_s; },
          "The gyro's lag behind the reference.")
      .def_property_readonly("output_filter", member(&G::output_filter),
                             "The output filter's gain correction (each Kc is at DC).")
      .def_property_readonly(
          "polarity", [](const GyroView& v) { return core::to_string(v.gyro->verdict.polarity); })
      .def_property_readonly(
          "verdict", [](const GyroView& v) { return core::to_string(v.gyro->verdict.verdict); })
      .def_property_readonly("verdict_reason",
                             [](const GyroView& v) { return v.gyro->verdict.reason; })
      .def_property_readonly("methods",
                             [](const GyroView&) {
                               return std::vector<std::string>(calib::kScaleMethods.begin(),
                                                               calib::kScaleMethods.end());
                             })
      .def("__repr__", [](const GyroView& v) {
        const G& g = *v.gyro;
        const std::string zb = v.unit == "dps" ? "deg/s" : "V";
        return "<gyrorig.GyroCalibration " + g.name +
               ": Kc = " + core::format_number(g.least_squares.value) + " " + scale_unit(v.unit) +
               " (least squares), ZB = " + core::format_number(g.zero_bias_V.value) + " " + zb +
               ", " + core::to_string(g.verdict.verdict) + ">";
      });
}

py::object calibration_gyros(py::object self) {
  const auto& h = self.cast<const CalibrationHandle&>();
  py::dict out;
  for (const auto& g : h.result->gyros) {
    // The view keeps the parent alive as the attributes' references did before.
    out[py::str(g.name)] = py::cast(GyroView{h.result, &g, h.output_unit});
  }
  return out;
}

void bind_calibration_class(py::module_& m) {
  using H = CalibrationHandle;
  const auto view = [](Eigen::VectorXd calib::CalibrationResult::*field) {
    return [field](py::object self) {
      const Eigen::VectorXd& v = (*self.cast<const H&>().result).*field;
      return array_view(v.data(), v.size(), self);
    };
  };
  py::class_<H>(m, "Calibration",
                "The calibration of a recording: gyros[name] with the four methods' Kc, ZB, "
                "delay, polarity and verdict; to_dict() is calibration.json's content.")
      .def_property_readonly("gyros", &calibration_gyros, "GyroCalibration by channel name.")
      .def("__getitem__",
           [](py::object self, const std::string& name) -> py::object {
             const py::dict gyros = calibration_gyros(self);
             if (!gyros.contains(name)) throw py::key_error("no gyro " + name);
             return gyros[py::str(name)];
           })
      .def_property_readonly("sample_rate_Hz", [](const H& h) { return h.result->sample_rate_Hz; })
      .def_property_readonly("release_t_s", [](const H& h) { return h.result->release_t_s; })
      .def_property_readonly("peak_rate_dps", [](const H& h) { return h.result->peak_rate_dps; })
      .def_property_readonly("t_s", view(&calib::CalibrationResult::t_s))
      .def_property_readonly("angle_deg", view(&calib::CalibrationResult::angle_deg),
                             "The angle from the potentiometer (step 2).")
      .def_property_readonly("omega_dps", view(&calib::CalibrationResult::omega_dps),
                             "The reference rate: differentiated, ZPLP-filtered (steps 3-4).")
      .def(
          "to_dict", [](const H& h) { return json_to_python(h.json); },
          "calibration.json's content (as `gyrorig calibrate --no-figures` writes it, less "
          "the figures list).")
      .def("__repr__", [](const H& h) {
        std::string s = "<gyrorig.Calibration";
        for (const auto& g : h.result->gyros) {
          s += " " + g.name + ": Kc = " + core::format_number(g.least_squares.value) + " " +
               scale_unit(h.output_unit);
        }
        return s + ">";
      });
}

}  // namespace

void bind_calibration(py::module_& m) {
  bind_estimates(m);
  bind_output_filter(m);
  bind_gyro(m);
  bind_calibration_class(m);
  m.def(
      "calibrate",
      [](const py::object& recording, const py::kwargs& options) {
        const calib::CalibrationOptions o = calibration_options(options, "calibrate");
        if (py::isinstance<RecordingHandle>(recording)) {
          return calibrate_recording(recording.cast<const RecordingHandle&>(), o);
        }
        if (py::hasattr(recording, "_recording")) {
          return calibrate_recording(recording.attr("_recording")().cast<const RecordingHandle&>(),
                                     o);
        }
        input_error("calibrate(recording)",
                    "expected a gyrorig.Recording or a gyrorig.Trial, got " +
                        std::string(py::str(py::type::handle_of(recording).attr("__name__"))));
      },
      py::arg("recording"),
      R"(Calibrates every gyro of a recording (a Recording, or a Trial's recording).

Options, as the command line's: cutoff_Hz=4.0, stop_Hz=8.0, attenuation_dB=60.0,
min_rate_dps=20.0, pot_order=0 (0 auto, 1..5), bootstrap_replicates=400, seed=1,
compensate_delay=True, max_delay_s=0.05, pot_slope_rel_std=0.0, zero_rate_scale=False,
clock_tolerance_ppm=50.0.
Releases the GIL; raises InputError for options or a recording it cannot use.)");
}

}  // namespace gyrorig::python
