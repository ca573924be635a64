#include "gyrorig/calib/verdict.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gyrorig::calib {
namespace {

std::string fmt_mV(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", v * 1e3);
  return buf;
}

}  // namespace

Verdict judge(const ScaleEstimate& kc, const Estimate& zb, const GyroDatasheet& sheet) {
  Verdict v;
  v.method = kc.method;
  const double nominal = sheet.nominal_scale_V_per_dps;
  if (!std::isfinite(nominal) || nominal == 0.0) {
    v.polarity = core::Polarity::kUnknown;
    v.verdict = core::Verdict::kNoDatasheet;
    v.reason = "no nominal scale factor to compare with";
    return v;
  }
  v.polarity =
      (kc.value > 0.0) == (nominal > 0.0) ? core::Polarity::kNormal : core::Polarity::kInverted;
  const double mag = std::abs(kc.value);
  v.scale_deviation_pct = 100.0 * (mag / std::abs(nominal) - 1.0);
  if (std::isfinite(sheet.nominal_zero_rate_V) && std::isfinite(zb.value)) {
    v.zero_bias_deviation_V = zb.value - sheet.nominal_zero_rate_V;
    v.zero_bias_deviation_dps = v.zero_bias_deviation_V / mag;
  }
  std::string what = "|Kc| = " + fmt_mV(mag) + " mV/(deg/s) against " + fmt_mV(std::abs(nominal));
  const double tol = sheet.scale_tolerance_pct;
  if (!std::isfinite(tol)) {
    v.verdict = core::Verdict::kNoDatasheet;
    v.reason = what + " nominal, no tolerance stated";
  } else {
    // The interval of |Kc|: |.| of an interval that does not straddle zero.
    const double a = std::abs(kc.ci95_lo), b = std::abs(kc.ci95_hi);
    const bool straddles = (kc.ci95_lo < 0.0) != (kc.ci95_hi < 0.0);
    const double lo = straddles ? 0.0 : std::min(a, b), hi = std::max(a, b);
    const double band_lo = std::abs(nominal) * (1.0 - tol / 100.0);
    const double band_hi = std::abs(nominal) * (1.0 + tol / 100.0);
    char pct[64];
    std::snprintf(pct, sizeof pct, " +- %.1f %% (%+.1f %%)", tol, v.scale_deviation_pct);
    what += pct;
    if (lo >= band_lo && hi <= band_hi) {
      v.verdict = core::Verdict::kInSpec;
    } else if (hi < band_lo || lo > band_hi) {
      v.verdict = core::Verdict::kOutOfSpec;
    } else {
      v.verdict = core::Verdict::kInconclusive;
      what += ", 95 % interval crosses the tolerance edge";
    }
    v.reason = what;
  }
  if (v.polarity == core::Polarity::kInverted) v.reason += "; output inverted";
  return v;
}

}  // namespace gyrorig::calib
