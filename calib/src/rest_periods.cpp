#include "rest_periods.hpp"

#include <cmath>
#include <string>

#include "gyrorig/core/error.hpp"
#include "message_format.hpp"

namespace gyrorig::calib {

using Eigen::Index;

std::vector<std::vector<Index>> shrink(const std::vector<std::vector<Index>>& windows,
                                       Index margin) {
  std::vector<std::vector<Index>> out;
  for (const auto& w : windows) {
    if (static_cast<Index>(w.size()) > 2 * margin + 1) {
      out.emplace_back(w.begin() + margin, w.end() - margin);
    }
  }
  return out;
}

namespace {

std::vector<std::vector<Index>> window_samples(const CalibrationInput& in) {
  if (in.rest_periods.empty()) {
    throw core::InputError(
        "no rest period: say when the pendulum was still (before the release, "
        "after the stop), e.g. --rest 0:4.9");
  }
  const Index n = in.t_s.size();
  std::vector<std::vector<Index>> rest;
  for (const auto& w : in.rest_periods) {
    std::vector<Index> idx = samples_in_windows(in.t_s, {w});
    if (idx.size() < 10) {
      throw core::InputError("rest period " + window_text(w) + " holds " +
                             std::to_string(idx.size()) +
                             " samples; at least 10 are needed (the recording spans " +
                             num(in.t_s(0), "%.3f") + "-" + num(in.t_s(n - 1), "%.3f") + " s)");
    }
    rest.push_back(std::move(idx));
  }
  return rest;
}

// Only the inner samples count: at a window's edge the filter already smears in the swing.
void require_still(const CalibrationInput& in, const Eigen::VectorXd& omega_dps,
                   const std::vector<std::vector<Index>>& inner, double min_rate_dps) {
  for (const auto& w : inner) {
    for (Index i : w) {
      if (std::abs(omega_dps(i)) > 0.5 * min_rate_dps) {
        throw core::InputError("the pendulum moves during the rest period (its speed reaches " +
                               num(std::abs(omega_dps(i)), "%.1f") +
                               " deg/s at t = " + num(in.t_s(i), "%.3f") +
                               " s): give a rest period when it was still");
      }
    }
  }
}

}  // namespace

RestSamples rest_samples(const CalibrationInput& in, const Eigen::VectorXd& omega_dps,
                         Index kernel_half, double min_rate_dps) {
  RestSamples rest;
  rest.windows = window_samples(in);
  rest.inner = shrink(rest.windows, kernel_half);
  require_still(in, omega_dps, rest.inner, min_rate_dps);
  rest.at_rest.assign(static_cast<std::size_t>(in.t_s.size()), 0);
  for (const auto& w : rest.windows) {
    for (Index i : w) rest.at_rest[static_cast<std::size_t>(i)] = 1;
  }
  return rest;
}

}  // namespace gyrorig::calib
