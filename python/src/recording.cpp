// gyrorig.Recording: a user's lab data from numpy arrays, as calibrate reads a logger's files.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "handles.hpp"

namespace gyrorig::python {

namespace {

const char* const kRecordingDoc = R"(A recording to calibrate, from numpy arrays of a lab's logger.

Recording(t_s=None, pot_V=..., gyros={"lab_gyro_y": V, ...}, rest_periods=[(0.0, 4.9)], ...)

t_s: the logger's time stamps (s), uniform and increasing; None: give sample_rate_Hz.
pot_V: the potentiometer (V), one value per sample.
gyros: one array of volts per gyro axis to calibrate, by the name calibration.json uses.
gyros_dps: instead of gyros, a digital gyro's own deg/s (one array per axis) beside the analog
  pot; its scale factor is then dimensionless, its zero bias in deg/s, and its calibration says
  output_unit "dps" (GyroCalibration.zero_bias_dps, to_dict()'s scale_dps_per_dps).
gyro_lsb_dps: with gyros_dps, the gyro's output step (deg/s per LSB; None: unknown, and the
  budget says so).
rest_periods: (start_s, end_s) windows where the pendulum is still (at least one).
release_t_s: the release (s); None: found from the swing.
pot_static: the static table {"angle_deg": ..., "pot_V": ..., "pot_std_V": ..., "trial": ...}
  (pot_std_V and trial optional), or pot_slope_V_per_deg with pot_offset_V instead.
part, nominal_scale_V_per_dps, scale_tolerance_pct, nominal_zero_rate_V: the datasheet to
  judge every gyro by (optional: without them the verdict is no_datasheet). With gyros_dps the
  nominal scale is 1 by its definition: nominal_scale_V_per_dps and nominal_zero_rate_V are
  refused, scale_tolerance_pct still judges.
Every array is copied; every value is checked (finite, one per sample) and InputError names
the argument (an error in a sample: line is the sample's number, from 1).)";

std::string arg(const std::string& name) { return "Recording(" + name + ")"; }

void add_column(RecordingHandle& r, const std::string& name, py::handle values,
                const std::string& key) {
  Eigen::VectorXd v = to_vector(values, key);
  const auto first = r.lab.columns.begin();
  if (!r.lab.columns.empty() && first->second.size() != v.size()) {
    input_error(key, "has " + std::to_string(v.size()) + " values, " + first->first + " has " +
                         std::to_string(first->second.size()) +
                         ": every column needs one value per sample");
  }
  if (r.lab.columns.count(name)) input_error(key, "the column name " + name + " is given twice");
  r.lab.header.push_back(name);
  r.lab.columns.emplace(name, std::move(v));
}

std::vector<calib::TimeWindow> rest_windows(py::handle rests) {
  std::vector<calib::TimeWindow> out;
  if (!py::isinstance<py::sequence>(rests) || py::isinstance<py::str>(rests)) {
    input_error(arg("rest_periods"), "expected a list of (start_s, end_s)");
  }
  for (py::handle w : rests) {
    const std::string key = arg("rest_periods[" + std::to_string(out.size()) + "]");
    if (!py::isinstance<py::sequence>(w) || py::len(w) != 2) {
      input_error(key, "expected (start_s, end_s)");
    }
    const auto s = w.cast<py::sequence>();
    calib::TimeWindow t;
    t.start_s = number_argument(s[0], key, io::domain::kTimeS);
    t.end_s = number_argument(s[1], key, io::domain::kTimeS);
    t.what = "given";
    out.push_back(t);
  }
  return out;
}

calib::PotStaticTable pot_table(py::handle table) {
  if (!py::isinstance<py::dict>(table)) {
    input_error(arg("pot_static"),
                "expected a dict of arrays: angle_deg, pot_V[, pot_std_V, trial]");
  }
  const auto d = table.cast<py::dict>();
  for (auto [k, v] : d) {
    const std::string name = py::str(k);
    if (name != "angle_deg" && name != "pot_V" && name != "pot_std_V" && name != "trial") {
      input_error(arg("pot_static[" + name + "]"),
                  "unknown; give angle_deg, pot_V, pot_std_V, trial");
    }
  }
  const auto get = [&](const char* name) {
    if (!d.contains(name)) return Eigen::VectorXd();
    return to_vector(d[name], arg(std::string("pot_static[") + name + "]"));
  };
  if (!d.contains("angle_deg") || !d.contains("pot_V")) {
    input_error(arg("pot_static"), "needs angle_deg and pot_V");
  }
  const Eigen::VectorXd angle = get("angle_deg"), pot = get("pot_V"), sd = get("pot_std_V"),
                        trial = get("trial");
  for (const auto* other : {&pot, &sd, &trial}) {
    if (other->size() != 0 && other->size() != angle.size()) {
      input_error(arg("pot_static"), "its arrays differ in length: one value per hold");
    }
  }
  calib::PotStaticTable t;
  t.angle_deg.assign(angle.begin(), angle.end());
  t.pot_V.assign(pot.begin(), pot.end());
  t.pot_std_V.assign(sd.begin(), sd.end());
  for (Eigen::Index i = 0; i < angle.size(); ++i) {
    t.trial.push_back(trial.size() ? static_cast<int>(trial[i]) : 1);
  }
  return t;
}

// gyros (V) or gyros_dps (a digital gyro's own deg/s): exactly one, each a dict of arrays.
void add_gyros(RecordingHandle& r, py::handle gyros_V, py::handle gyros_dps,
               py::handle gyro_lsb_dps) {
  io::InputMapping& m = r.mapping;
  if (gyros_V.is_none() == gyros_dps.is_none()) {
    input_error(arg(gyros_V.is_none() ? "gyros" : "gyros_dps"),
                "give gyros (V, an analog gyro) or gyros_dps (a digital gyro's deg/s), one of "
                "the two");
  }
  const bool digital = !gyros_dps.is_none();
  const std::string key = digital ? "gyros_dps" : "gyros";
  const py::handle gyros = digital ? gyros_dps : gyros_V;
  if (!py::isinstance<py::dict>(gyros) || py::len(gyros) == 0) {
    input_error(arg(key), digital ? "expected a dict {name: deg/s}, at least one gyro"
                                  : "expected a dict {name: volts}, at least one gyro");
  }
  for (auto [k, v] : gyros.cast<py::dict>()) {
    if (!py::isinstance<py::str>(k)) input_error(arg(key), "every name must be a string");
    const std::string name = k.cast<std::string>();
    add_column(r, name, v, arg(key + "[" + name + "]"));
    m.gyros.push_back(io::GyroColumn{name, name, {}, {}, {}, {}, {}});
  }
  if (!gyro_lsb_dps.is_none() && !digital) {
    input_error(arg("gyro_lsb_dps"),
                "a digital gyro's output step, only with gyros_dps; an analog gyro's step is "
                "the logger's ADC");
  }
  if (!digital) return;
  // As a mapping's "units": "dps" with "pot": {"units": "V"}: the pot stays the logger's volts.
  m.units = "dps";
  m.pot_units = "V";
  m.gyro_lsb_dps = optional_number(gyro_lsb_dps, arg("gyro_lsb_dps"), io::domain::kGyroLsbDps);
}

void read_datasheet(io::InputMapping& m, py::handle part, py::handle nominal_scale_V_per_dps,
                    py::handle scale_tolerance_pct, py::handle nominal_zero_rate_V) {
  const bool digital = m.units == "dps";
  for (const auto& [value, name] : {std::pair{nominal_scale_V_per_dps, "nominal_scale_V_per_dps"},
                                    std::pair{nominal_zero_rate_V, "nominal_zero_rate_V"}}) {
    if (digital && !value.is_none()) {
      input_error(arg(name),
                  "with gyros_dps the nominal scale is 1 (deg/s)/(deg/s) by its definition and "
                  "the zero rate is in deg/s: drop it (scale_tolerance_pct still judges)");
    }
  }
  if (!part.is_none()) m.part = py::str(part).cast<std::string>();
  m.nominal_scale_V_per_dps = optional_number(
      nominal_scale_V_per_dps, arg("nominal_scale_V_per_dps"), io::domain::kNominalScaleVPerDps);
  m.scale_tolerance_pct = optional_number(scale_tolerance_pct, arg("scale_tolerance_pct"),
                                          io::domain::kScaleTolerancePct);
  m.nominal_zero_rate_V = optional_number(nominal_zero_rate_V, arg("nominal_zero_rate_V"),
                                          io::domain::kNominalZeroRateV);
}

void read_pot(RecordingHandle& r, py::handle pot_static, py::handle pot_slope_V_per_deg,
              py::handle pot_offset_V) {
  io::InputMapping& m = r.mapping;
  m.pot_slope_V_per_deg = optional_number(pot_slope_V_per_deg, arg("pot_slope_V_per_deg"),
                                          io::domain::kPotSlopeVPerDeg);
  m.pot_offset_V = optional_number(pot_offset_V, arg("pot_offset_V"), io::domain::kLoggerVoltageV);
  if (!pot_static.is_none()) {
    r.lab.pot_static = pot_table(pot_static);
    r.lab.pot_static_name = "pot_static";
  }
  r.lab.pot_static_where = arg("pot_static");
  if (pot_static.is_none() && (!m.pot_slope_V_per_deg || !m.pot_offset_V)) {
    input_error(arg("pot_static"),
                "give the static table, or pot_slope_V_per_deg with pot_offset_V");
  }
}

std::shared_ptr<RecordingHandle> make_recording(
    py::handle t_s, py::handle pot_V, py::handle gyros, py::handle gyros_dps,
    py::handle gyro_lsb_dps, py::handle rest_periods, py::handle release_t_s,
    py::handle sample_rate_Hz, py::handle pot_static, py::handle pot_slope_V_per_deg,
    py::handle pot_offset_V, py::handle part, py::handle nominal_scale_V_per_dps,
    py::handle scale_tolerance_pct, py::handle nominal_zero_rate_V) {
  auto r = std::make_shared<RecordingHandle>();
  r->lab.csv_where = r->lab.csv_name = "Recording";
  io::InputMapping& m = r->mapping;
  m.no_recording_json = true;
  add_column(*r, "pot_V", pot_V, arg("pot_V"));
  if (!t_s.is_none()) {
    add_column(*r, "t_s", t_s, arg("t_s"));
  } else {
    m.time_column = "";
    if (sample_rate_Hz.is_none()) input_error(arg("sample_rate_Hz"), "give it when t_s is None");
    m.sample_rate_Hz =
        number_argument(sample_rate_Hz, arg("sample_rate_Hz"), io::domain::kSampleRateHz);
  }
  add_gyros(*r, gyros, gyros_dps, gyro_lsb_dps);
  const Eigen::Index rows = r->lab.columns.at("pot_V").size();
  // A "line" of an array is its sample number from 1, as a file's first data row is its 1st.
  for (Eigen::Index i = 0; i < rows; ++i) r->lab.line.push_back(static_cast<long>(i + 1));
  // What a logger's recording.json would say has no other source here: asked for now, in
  // the keywords' own names, rather than as the command line's options at calibrate.
  m.rest_periods =
      rest_periods.is_none() ? std::vector<calib::TimeWindow>{} : rest_windows(rest_periods);
  if (m.rest_periods->empty()) {
    input_error(arg("rest_periods"),
                "give at least one (start_s, end_s) where the pendulum is still, e.g. "
                "[(0.0, 4.9)]");
  }
  m.release_t_s = optional_number(release_t_s, arg("release_t_s"), io::domain::kTimeS);
  read_pot(*r, pot_static, pot_slope_V_per_deg, pot_offset_V);
  read_datasheet(m, part, nominal_scale_V_per_dps, scale_tolerance_pct, nominal_zero_rate_V);
  r->describe = std::to_string(rows) + " samples, gyros " + std::to_string(m.gyros.size()) +
                (m.units == "dps" ? " (deg/s)" : "");
  return r;
}

py::dict recording_columns(const RecordingHandle& r, py::handle self) {
  py::dict out;
  for (const auto& name : r.lab.header) {
    const Eigen::VectorXd& v = r.lab.columns.at(name);
    out[py::str(name)] = array_view(v.data(), v.size(), self);
  }
  return out;
}

}  // namespace

void bind_recording(py::module_& m) {
  py::class_<RecordingHandle, std::shared_ptr<RecordingHandle>>(m, "Recording", kRecordingDoc)
      .def(py::init(&make_recording), py::kw_only(), py::arg("t_s") = py::none(), py::arg("pot_V"),
           py::arg("gyros") = py::none(), py::arg("gyros_dps") = py::none(),
           py::arg("gyro_lsb_dps") = py::none(), py::arg("rest_periods") = py::none(),
           py::arg("release_t_s") = py::none(), py::arg("sample_rate_Hz") = py::none(),
           py::arg("pot_static") = py::none(), py::arg("pot_slope_V_per_deg") = py::none(),
           py::arg("pot_offset_V") = py::none(), py::arg("part") = py::none(),
           py::arg("nominal_scale_V_per_dps") = py::none(),
           py::arg("scale_tolerance_pct") = py::none(), py::arg("nominal_zero_rate_V") = py::none())
      .def_property_readonly(
          "columns",
          [](py::object self) {
            return recording_columns(self.cast<const RecordingHandle&>(), self);
          },
          "The columns by name (read-only views, no copy).")
      .def("__len__", [](const RecordingHandle& r) { return r.lab.line.size(); })
      .def("__repr__",
           [](const RecordingHandle& r) { return "<gyrorig.Recording " + r.describe + ">"; });
}

}  // namespace gyrorig::python
