// gyrorig.design: the rig design advisor (as `gyrorig design`, without writing files), its
// result as design.json holds it.
#include <nlohmann/json.hpp>

#include "bindings.hpp"
#include "gyrorig/design/advisor.hpp"
#include "gyrorig/design/report.hpp"
#include "released.hpp"

namespace gyrorig::python {

namespace {

py::object design(py::handle path_or_dict, int threads) {
  const design::DesignSpec spec = read_path_or_dict<design::DesignSpec>(
      path_or_dict, "design", design::read_design_text, design::read_design_file);
  const std::string json = run_released([&](const Cancel& cancel) {
    design::AdvisorOptions o;
    o.threads = threads;
    // Ctrl-C is heard between the search's evaluations; the Monte Carlo's cases then finish.
    o.progress = [&cancel](const std::string& stage, std::size_t, std::size_t) {
      if (stage == "search") cancel.poll();
    };
    return design::design_json(design::run_design(spec, o));
  });
  return json_to_python(nlohmann::json::parse(json));
}

}  // namespace

void bind_design(py::module_& m) {
  m.def("design", &design, py::arg("path_or_dict"), py::kw_only(), py::arg("threads") = 0,
        R"(The rig design advisor (as `gyrorig design`, without writing files; docs/design.md).

path_or_dict: the design file's path, or its content as a dict (the same keys; a relative
base scene is then taken under the working folder).

Returns what design.json holds, as dicts and lists. threads: the Monte Carlo's, 0 for one per
core. Bad input raises InputError naming the file, line and key. Releases the GIL; Ctrl-C stops
the search before its next evaluation and raises KeyboardInterrupt.)");
}

}  // namespace gyrorig::python
