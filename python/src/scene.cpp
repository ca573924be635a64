// gyrorig.Scene and gyrorig.load_scene: a scene file with "key=value" overrides, as the
// command line's --set and --seed give them.
#include <pybind11/stl.h>

#include <limits>

#include "bindings.hpp"
#include "gyrorig/scene/scene.hpp"

namespace gyrorig::python {

namespace {

// A Python value as the YAML text of an override: the scene reader then checks its type and
// range exactly as it checks --set, so a wrong type is refused with the key's path.
std::string override_text(const std::string& key, py::handle value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value)) return py::str(value);
  // repr of a float is its shortest round-trip text; nan and inf reach the reader, which
  // refuses them naming the key.
  if (py::isinstance<py::float_>(value)) return py::repr(value);
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string out = "[";
    for (py::handle item : value) {
      out += (out.size() > 1 ? ", " : "") + override_text(key, item);
    }
    return out + "]";
  }
  input_error(key, "set: a value must be a number, a bool, a string or a list, not " +
                       std::string(py::str(py::type::handle_of(value).attr("__name__"))));
}

std::uint64_t seed_value(py::handle seed) {
  if (py::isinstance<py::bool_>(seed) || !py::isinstance<py::int_>(seed)) {
    input_error("seed", "expected a whole number, got " +
                            std::string(py::str(py::type::handle_of(seed).attr("__name__"))));
  }
  if (seed.cast<py::int_>() < py::int_(0) ||
      seed.cast<py::int_>() > py::int_(std::numeric_limits<std::int64_t>::max())) {
    input_error("seed", std::string(py::str(seed)) + " is out of range: 0 to 2^63 - 1");
  }
  return seed.cast<std::uint64_t>();
}

std::shared_ptr<scene::Scene> load(const std::optional<std::string>& path, py::handle set,
                                   py::handle seed) {
  std::vector<std::string> overrides;
  if (!set.is_none()) {
    if (!py::isinstance<py::dict>(set)) input_error("set", "expected a dict of key: value");
    for (auto [k, v] : set.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k)) input_error("set", "every key must be a string");
      const std::string key = k.cast<std::string>();
      overrides.push_back(key + "=" + override_text(key, v));
    }
  }
  // As the command line: the seed goes in as an override, so resolved_yaml records it.
  if (!seed.is_none()) overrides.push_back("seed=" + std::to_string(seed_value(seed)));
  const std::string file = path.value_or(scene::default_scene_path());
  py::gil_scoped_release release;
  return std::make_shared<scene::Scene>(scene::load_scene(file, overrides));
}

}  // namespace

void bind_scene(py::module_& m) {
  py::class_<scene::Scene, std::shared_ptr<scene::Scene>>(
      m, "Scene", "A loaded, validated scene: every number downstream comes from it.")
      .def_readonly("file", &scene::Scene::file, "The file it was read from.")
      .def_readonly("name", &scene::Scene::name)
      .def_readonly("description", &scene::Scene::description)
      .def_readonly("seed", &scene::Scene::seed, "The seed of every sensor stream.")
      .def_readonly("resolved_yaml", &scene::Scene::resolved_yaml,
                    "Every key with the value used (what scene.yaml holds).")
      .def_property_readonly(
          "sample_rate_Hz", [](const scene::Scene& s) { return s.sensors.logger.sample_rate_Hz; },
          "The logger's sample rate.")
      .def("__repr__", [](const scene::Scene& s) {
        return "<gyrorig.Scene " + s.name + " seed=" + std::to_string(s.seed) + " from " + s.file +
               ">";
      });
  m.def("load_scene", &load, py::arg("path") = py::none(), py::kw_only(),
        py::arg("set") = py::none(), py::arg("seed") = py::none(),
        R"(Loads and validates a scene (YAML).

path: the scene file; None: the paper's rig with the IDG-300 board.
set: overrides as {"rig.pivot.viscous_Nms_per_rad": 0, ...}, like the command line's --set.
seed: the seed of every random stream (overrides the scene's), like --seed.
Raises InputError (file, line, key) for any bad key or value.)");
  m.def("default_scene_path", &scene::default_scene_path,
        "The path of the default scene (the paper's rig with the IDG-300 board).");
}

}  // namespace gyrorig::python
