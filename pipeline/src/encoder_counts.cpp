#include "encoder_counts.hpp"

#include <cmath>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/fields.hpp"

namespace gyrorig::pipeline {

using core::InputError;

namespace {

// 2^53: every whole number up to it is exact in a double (and in recording.csv's text).
constexpr double kMaxExactCount = 9007199254740992.0;

std::string at_line(const std::string& where, const std::vector<long>& line, Eigen::Index i,
                    const std::string& column) {
  return where + " line " + std::to_string(line[static_cast<std::size_t>(i)]) + ", column '" +
         column + "'";
}

}  // namespace

long max_count_step(double max_line_Hz, double fs_Hz) {
  return static_cast<long>(std::floor(4.0 * max_line_Hz * 1.01 / fs_Hz)) + 1;
}

calib::EncoderCounts encoder_counts(const std::string& where, const std::vector<long>& line,
                                    const EncoderPlan& plan, const Eigen::VectorXd& counts,
                                    const Eigen::VectorXd& flags, const Eigen::VectorXd& t_s) {
  const Eigen::Index n = counts.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double c = counts(i);
    if (!(std::abs(c) <= kMaxExactCount) || c != std::floor(c)) {
      throw InputError(at_line(where, line, i, plan.column) + ": " + core::format_number(c) +
                       " is not a whole number of encoder counts");
    }
  }
  for (Eigen::Index i = 0; i < flags.size(); ++i) {
    if (flags(i) != 0.0 && flags(i) != 1.0) {
      throw InputError(at_line(where, line, i, plan.overspeed_column) + ": " +
                       core::format_number(flags(i)) + " is not 0 or 1 (the decoder's flag)");
    }
    if (flags(i) == 1.0) {
      throw InputError(at_line(where, line, i, plan.overspeed_column) +
                       ": the encoder's decoder missed counts here (it turned faster than its "
                       "largest count frequency): its angle is not the pendulum's; calibrate "
                       "against the potentiometer alone, without the encoder channel");
    }
  }
  if (plan.max_count_frequency_Hz && n > 1) {
    const double fs = static_cast<double>(n - 1) / (t_s(n - 1) - t_s(0));
    const long limit = max_count_step(*plan.max_count_frequency_Hz, fs);
    for (Eigen::Index i = 1; i < n; ++i) {
      const double step = std::abs(counts(i) - counts(i - 1));
      if (step > static_cast<double>(limit)) {
        throw InputError(
            at_line(where, line, i, plan.column) + ": the count moves by " +
            core::format_number(step) + " from the line before, more than the " +
            std::to_string(limit) + " counts a sample that " + plan.key +
            ".max_count_frequency_Hz = " + core::format_number(*plan.max_count_frequency_Hz) +
            " Hz allows: a corrupted count, or samples missing between the lines");
      }
    }
  }
  return {counts, plan.counts_per_rev, plan.eccentricity_arcsec};
}

}  // namespace gyrorig::pipeline
