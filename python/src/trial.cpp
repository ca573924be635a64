// gyrorig.simulate, gyrorig.run_trial and the Trial and TrialResult classes: one trial of
// pipeline::run_trial, its recording and truth as numpy arrays, truth.json as a dict.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "gyrorig/core/fields.hpp"
#include "gyrorig/core/outcomes.hpp"
#include "gyrorig/core/units.hpp"
#include "gyrorig/io/truth_files.hpp"
#include "gyrorig/pipeline/comparison_fields.hpp"
#include "handles.hpp"
#include "released.hpp"

namespace gyrorig::python {

namespace {

// run_trial's physics, shared by every call for the same rig design: a loop over seeds
// simulates the pendulum once. Bounded, so a loop over many designs does not hold them all.
pipeline::PhysicsCache& physics_cache() {
  static pipeline::PhysicsCache cache(8);
  return cache;
}

struct TrialResultHandle : TrialHandle {};

// truth.json's keys that are the rig's constants (sim::RigConstants).
const char* const kConstantKeys[] = {
    "mass_kg",       "com_distance_m", "inertia_pivot_kg_m2", "gravity_effective_m_s2",
    "omega_n_rad_s", "zeta",           "damped_period_s",     "rest_angle_deg"};

std::shared_ptr<const pipeline::TrialResult> run(const scene::Scene& scene,
                                                 pipeline::TrialOptions options, bool cache) {
  if (cache) options.cache = &physics_cache();
  return run_released([&](const Cancel& cancel) {
    // The physics' progress points are where Ctrl-C is heard (the sensors and the
    // calibration take a fraction of a second).
    options.progress = [&cancel](double) { cancel.poll(); };
    return std::make_shared<const pipeline::TrialResult>(pipeline::run_trial(scene, options));
  });
}

std::optional<std::uint64_t> sensor_seed(py::handle seed) {
  if (seed.is_none()) return std::nullopt;
  if (py::isinstance<py::bool_>(seed) || !py::isinstance<py::int_>(seed) ||
      seed.cast<py::int_>() < py::int_(0)) {
    input_error("sensor_seed", "expected a whole number >= 0");
  }
  return seed.cast<std::uint64_t>();
}

py::dict recording_dict(py::object self) {
  const sensors::SuiteRecording& r = self.cast<const TrialHandle&>().trial->sensors.recording;
  py::dict out;
  out["t_s"] = array_view(r.t_s.data(), r.t_s.size(), self);
  // Eigen is column-major: each channel's samples are contiguous, so each is a view.
  for (std::size_t c = 0; c < r.channels.size(); ++c) {
    out[py::str(r.channels[c].name + "_V")] =
        array_view(r.V.col(static_cast<Eigen::Index>(c)).data(), r.V.rows(), self);
  }
  return out;
}

// truth.csv's columns at the logger's rate, in its units (degrees): a copy, since the trace
// is kept in radians at the internal rate.
py::dict truth_dict(const TrialHandle& h) {
  const pipeline::TrialResult& t = *h.trial;
  const sim::TruthTrace tr = sim::resample(t.physics->trace, t.scene.sensors.logger.sample_rate_Hz);
  const auto n = static_cast<Eigen::Index>(tr.size());
  const auto column = [&](auto value) {
    py::array_t<double> a(n);
    double* p = a.mutable_data();
    for (Eigen::Index k = 0; k < n; ++k) p[k] = value(static_cast<std::size_t>(k)) + 0.0;
    return a;
  };
  const auto deg = [](double rad) { return rad * core::kDegPerRad; };
  py::dict out;
  out["t_s"] = array_copy(tr.t_s.data(), n);
  out["theta_deg"] = column([&](std::size_t k) { return deg(tr.theta_rad[k]); });
  out["omega_dps"] = column([&](std::size_t k) { return deg(tr.omega_rad_s[k]); });
  out["alpha_dps2"] = column([&](std::size_t k) { return deg(tr.alpha_rad_s2[k]); });
  const char* axes[] = {"x", "y", "z"};
  for (std::size_t i = 0; i < 3; ++i) {
    out[py::str(std::string("imu_w") + axes[i] + "_dps")] =
        column([&](std::size_t k) { return deg(tr.imu_w_I_rad_s[k][i]); });
  }
  for (std::size_t i = 0; i < 3; ++i) {
    out[py::str(std::string("imu_f") + axes[i] + "_m_s2")] =
        column([&](std::size_t k) { return tr.imu_f_I_m_s2[k][i]; });
  }
  return out;
}

nlohmann::json truth_json(const TrialHandle& h) {
  const pipeline::TrialResult& t = *h.trial;
  const pipeline::Physics& p = *t.physics;
  nlohmann::json sensors = io::sensors_truth_json(
      t.scene, t.sensors.recording, t.sensors.pot_static, t.sensors.gyro_truth, p.motion.rate_Hz);
  return io::truth_json(t.scene, p.trace, t.scene.sensors.logger.sample_rate_Hz, p.constants,
                        p.second_order(), std::move(sensors));
}

py::dict methods_dict(const std::vector<pipeline::MethodComparison>& ms) {
  py::dict methods;
  for (const auto& m : ms) {
    py::dict d;
    for (const auto& f : pipeline::kMethodNumbers) d[f.name] = m.*f.member;
    d[pipeline::kCoversField] = m.covers;
    methods[py::str(m.method)] = d;
  }
  return methods;
}

py::dict comparison_dict(const pipeline::TruthComparison& c) {
  py::dict out;
  for (const auto& ch : c.channels) {
    py::dict d;
    if (!ch.encoder_methods.empty())
      d[pipeline::kEncoderMethodsField] = methods_dict(ch.encoder_methods);
    if (!ch.all_references_methods.empty())
      d[pipeline::kAllReferencesMethodsField] = methods_dict(ch.all_references_methods);
    for (const auto& f : pipeline::kChannelNumbers) d[f.name] = ch.*f.member;
    d[pipeline::kVerdictField] = core::to_string(ch.verdict);
    d[pipeline::kPolarityField] = core::to_string(ch.polarity);
    d[pipeline::kMethodsField] = methods_dict(ch.methods);
    out[py::str(ch.channel)] = d;
  }
  return out;
}

std::string trial_repr(const TrialHandle& h, const char* cls) {
  const pipeline::TrialResult& t = *h.trial;
  return std::string("<gyrorig.") + cls + " " + t.scene.name + " seed " +
         std::to_string(t.scene.seed) + ": " + std::to_string(t.sensors.recording.t_s.size()) +
         " samples, " + std::to_string(t.sensors.recording.channels.size()) + " channels>";
}

}  // namespace

void bind_trial(py::module_& m) {
  py::class_<TrialHandle, std::shared_ptr<TrialHandle>>(
      m, "Trial", "One simulated trial: the recording a lab would have and the truth behind it.")
      .def_property_readonly("scene", [](const TrialHandle& h) { return h.trial->scene; })
      .def_property_readonly("recording", &recording_dict,
                             "recording.csv's columns (t_s, <channel>_V): read-only numpy views "
                             "of the trial's memory, no copy.")
      .def_property_readonly("truth", &truth_dict,
                             "truth.csv's columns (t_s, theta_deg, omega_dps, alpha_dps2, "
                             "imu_w*_dps, imu_f*_m_s2) at the logger's rate, full precision.")
      .def_property_readonly(
          "truth_params", [](const TrialHandle& h) { return json_to_python(truth_json(h)); },
          "truth.json's content: the rig's constants, the linear model, every sensor's truth.")
      .def_property_readonly(
          "constants",
          [](const TrialHandle& h) {
            const nlohmann::json t = truth_json(h);
            nlohmann::json c;
            for (const char* key : kConstantKeys) c[key] = t.at(key);
            return json_to_python(c);
          },
          "The rig's constants: truth.json's mass_kg, com_distance_m, inertia_pivot_kg_m2, "
          "gravity_effective_m_s2, omega_n_rad_s, zeta, damped_period_s, rest_angle_deg.")
      .def_property_readonly(
          "sample_rate_Hz",
          [](const TrialHandle& h) { return h.trial->scene.sensors.logger.sample_rate_Hz; })
      .def("_recording", [](const TrialHandle& h) { return trial_recording(*h.trial); })
      .def("__repr__", [](const TrialHandle& h) { return trial_repr(h, "Trial"); });

  py::class_<TrialResultHandle, TrialHandle, std::shared_ptr<TrialResultHandle>>(
      m, "TrialResult", "A trial with its recording calibrated and compared with the truth.")
      .def_property_readonly("calibration",
                             [](const TrialResultHandle& h) { return *h.calibration; })
      .def_property_readonly(
          "compare_with_truth",
          [](const TrialResultHandle& h) { return comparison_dict(*h.trial->comparison); },
          "Per channel: the truth, and per method the Kc error, relative error (%) and whether "
          "the 95 % interval covers the truth; the ZB error.")
      .def("__repr__", [](const TrialResultHandle& h) { return trial_repr(h, "TrialResult"); });

  m.def(
      "simulate",
      [](const scene::Scene& scene, py::handle seed, bool cache) {
        pipeline::TrialOptions o;
        o.calibrate = false;
        o.sensor_seed = sensor_seed(seed);
        auto h = std::make_shared<TrialHandle>();
        h->trial = run(scene, o, cache);
        return h;
      },
      py::arg("scene"), py::kw_only(), py::arg("sensor_seed") = py::none(), py::arg("cache") = true,
      R"(Simulates a scene: the physics, the sensors and the logger (no calibration).

sensor_seed: the sensors' seed (default the scene's); cache: share the physics of equal rig
designs between calls (the same numbers, computed once). Releases the GIL; Ctrl-C raises
KeyboardInterrupt.)");
  m.def(
      "run_trial",
      [](const scene::Scene& scene, py::handle seed, bool cache, const py::kwargs& options) {
        pipeline::TrialOptions o;
        o.calibration = calibration_options(options, "run_trial");
        o.sensor_seed = sensor_seed(seed);
        auto h = std::make_shared<TrialResultHandle>();
        h->trial = run(scene, o, cache);
        h->calibration = calibration_of(h->trial, o.calibration);
        return h;
      },
      py::arg("scene"), py::kw_only(), py::arg("sensor_seed") = py::none(), py::arg("cache") = true,
      R"(One whole trial: simulate, calibrate (options as calibrate's), compare with the truth.)");
}

}  // namespace gyrorig::python
