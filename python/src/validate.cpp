// gyrorig.validate: a suite file's cases and seeds run and judged (as `gyrorig validate`,
// without writing files), the outcome as plain dicts and lists.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "gyrorig/validate/junit.hpp"
#include "gyrorig/validate/run_suite.hpp"
#include "gyrorig/validate/suite_file.hpp"
#include "released.hpp"

namespace gyrorig::python {

namespace {

py::dict case_dict(const validate::CaseOutcome& c) {
  py::list criteria;
  for (const auto& r : c.criteria) {
    py::dict d;
    d["criterion"] = r.label;
    d["measured"] = r.measured;
    d["limit"] = r.limit;
    d["passed"] = r.pass;
    d["detail"] = r.detail;
    criteria.append(d);
  }
  py::dict d;
  d["name"] = c.name;
  d["verdict"] = validate::to_string(c.verdict());
  d["known_failure"] = c.known_failure;
  d["seeds"] = c.seeds.size();
  d["wall_s"] = c.wall_s;
  d["criteria"] = criteria;
  return d;
}

py::dict run_validate(const std::string& path, int threads) {
  if (threads < 0) input_error("validate(threads)", "must be 0 (one per core) or more");
  const auto outcome = run_released([&](const Cancel& cancel) {
    const validate::SuiteSpec suite = validate::read_suite_file(path);
    validate::SuiteRunOptions o;
    o.threads = threads;
    // Ctrl-C stops between cases (a case is a second or so).
    o.progress = [&](std::size_t, std::size_t) { cancel.poll(); };
    return validate::run_suite(suite, o);
  });
  py::list cases;
  for (const auto& c : outcome.cases) cases.append(case_dict(c));
  py::dict d;
  d["name"] = outcome.name;
  d["description"] = outcome.description;
  d["passed"] = outcome.passed();
  d["failed_cases"] = outcome.failed_cases();
  d["wall_s"] = outcome.wall_s;
  d["cases"] = cases;
  d["table"] = validate::suite_table(outcome);
  d["junit_xml"] = validate::junit_xml(outcome);
  return d;
}

}  // namespace

void bind_validate(py::module_& m) {
  m.def("validate", &run_validate, py::arg("path"), py::kw_only(), py::arg("threads") = 0,
        R"(Runs a validation suite file (as `gyrorig validate`, without writing files).

Returns a dict: name, description, passed (no case failed; a known failure does not count),
failed_cases, wall_s, table (the text gyrorig validate prints), junit_xml, and cases: a list
of dicts (name, verdict: 'pass', 'FAIL', 'expected failure' or 'unexpected pass',
known_failure, seeds, wall_s, criteria: a list of dicts criterion, measured, limit, passed,
detail). A bad suite file raises gyrorig.InputError naming its file, line and key. threads: 0
for one per core. Releases the GIL; Ctrl-C stops before the next case.)");
}

}  // namespace gyrorig::python
