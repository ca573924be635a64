#pragma once
// The suite file (docs/validate.md):
//
//   suite: {name: paper, description: ...}          # name required, a plain file name
//   cases:                                          # at least one
//     - name: idg500_inverted                       # required, unique, a plain file name
//       scene: ../paper_idg500.yaml                 # relative to the suite file
//       set: {trial.release_deg: -40}               # scene keys or calibrate.<option>
//       seeds: 20                                   # 1 ... 10000 (default 1)
//       channel: idg500_gyro_y                      # needed when the scene calibrates several
//       expect:                                     # criteria over the case's seeds
//         least_squares.scale_err_pct: {abs_max: 0.5}
//         least_squares.covers: {rate_min: 0.9}
//         least_squares.nees: {chi2_band: 0.95}
//         polarity: inverted
//         verdict: out_of_spec
//       known_failure: false                        # true: an expected failure
//
// Metrics are the sweep's results.csv columns without the channel prefix. Everything is
// checked before any case runs (each case's keys on its scene, as a sweep's grid); a bad file
// is a core::InputError "FILE:LINE: key: message".
#include <cstddef>
#include <string>
#include <vector>

#include "gyrorig/sweep/sweep_file.hpp"

namespace gyrorig::validate {

enum class CriterionKind { kAbsMax, kMax, kMin, kRateMin, kNees, kPolarity, kVerdict };
std::string to_string(CriterionKind k);  // the word the file uses (nees: chi2_band)

struct Criterion {
  std::string metric;  // as written: least_squares.scale_err_pct, least_squares.nees, verdict
  CriterionKind kind = CriterionKind::kAbsMax;
  double limit = 0.0;    // abs_max, max, min, rate_min; kNees: the band's probability
  std::string expected;  // kPolarity, kVerdict: the word (inverted, out_of_spec, ...)
  int line = 0;
  std::string label() const;  // "least_squares.scale_err_pct abs_max" (a JUnit testcase name)
};

struct SuiteCase {
  std::string name;
  int line = 0;
  std::string scene;    // resolved against the suite file's folder
  std::string channel;  // the calibrated channel the criteria read
  bool known_failure = false;
  std::vector<Criterion> criteria;
  sweep::SweepSpec sweep;  // one design point (the set keys), `seeds` seeds
};

struct SuiteSpec {
  std::string file;
  std::string name, description;
  std::vector<SuiteCase> cases;
};

inline constexpr std::size_t kMaxSuiteSeeds = 10000;

// Reads and checks a suite file. Throws core::InputError naming the file, line and key.
SuiteSpec read_suite_file(const std::string& path);

// The metrics a criterion may name for one case: metric_columns of its channel without the
// channel prefix, and <method>.nees.
std::vector<std::string> suite_metrics();

}  // namespace gyrorig::validate
