#pragma once
// A criterion judged over a case's seeds. Numeric criteria read the sweep's per-case metric
// (case_metrics) of the case's channel: abs_max and max on the largest |x| or x over the
// seeds, min on the smallest, rate_min on the mean (for 0/1 metrics such as covers: the
// coverage rate). polarity and verdict hold when every seed has the word. The NEES of a
// method: per seed ((estimate - truth) / sigma)^2 with sigma the 95 % interval's half-width
// / 1.96; summed over N seeds an honest interval gives chi-square with N degrees of freedom, so
// the mean NEES must lie in [q((1 - p) / 2) / N, q((1 + p) / 2) / N] (p the band, 0.95). An
// interval too tight fails above the band even when every estimate is close; one too wide
// fails below it. Any seed that did not finish fails every criterion of its case.
#include <string>
#include <vector>

#include "gyrorig/sweep/engine.hpp"
#include "gyrorig/validate/suite_file.hpp"

namespace gyrorig::validate {

struct CriterionResult {
  std::string label;     // Criterion::label()
  std::string measured;  // the value judged, as text
  std::string limit;     // what it was judged against, as text ("<= 0.5", "in [0.48, 1.71]")
  bool pass = false;
  std::string detail;  // per-seed values, or why it could not be judged
};

// The NEES band's limits on the mean NEES over `seeds` seeds for probability p.
struct NeesBand {
  double lo = 0.0, hi = 0.0;
};
NeesBand nees_band(std::size_t seeds, double p);

// ((estimate - truth) / (half-width / 1.96))^2 of one seed's method; +inf for a zero width.
double nees_of(const pipeline::MethodComparison& m);

// Judges `c` over the seeds (one CaseResult each) of `channel`.
CriterionResult judge(const Criterion& c, const std::vector<sweep::CaseResult>& seeds,
                      const std::string& channel);

// Shortest text of a number with at most 4 significant digits (tables and messages).
std::string short_number(double v);

}  // namespace gyrorig::validate
