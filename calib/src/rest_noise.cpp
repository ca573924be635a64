// A gyro's angle random walk and bias instability from a rest window, by the overlapping
// Allan deviation (docs/campaigns.md, "Figures of merit").
#include "gyrorig/calib/rest_noise.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>

#include "gyrorig/calib/distributions.hpp"
#include "gyrorig/core/error.hpp"
#include "gyrorig/core/fields.hpp"

namespace gyrorig::calib {

namespace {

constexpr int kClustersPerDecade = 10;
constexpr double kFlickerFloor = 0.664;  // sqrt(2 ln 2 / pi)
constexpr double kSqrtSecondsPerSqrtHour = 60.0;

// The equivalent degrees of freedom of an overlapping Allan variance at cluster size m from
// n samples (n + 1 points of their running integral), by its noise (NIST SP 1065, table 5;
// Howe, Allan and Barnes 1981): white rate noise, where the ARW is read, and flicker, at
// the floor.
double white_edf(double n, double m) {
  const double N = n + 1.0;
  return (3.0 * (N - 1.0) / (2.0 * m) - 2.0 * (N - 2.0) / N) * (4.0 * m * m / (4.0 * m * m + 5.0));
}

double flicker_edf(double n, double m) {
  const double N = n + 1.0;
  if (m == 1.0) return 2.0 * (N - 2.0) * (N - 2.0) / (2.3 * N - 4.9);
  return 5.0 * N * N / (4.0 * m * (N + 3.0 * m));
}

// The floor: the lowest point among the taus the rest holds kMinClusters clusters of; beyond,
// a handful of clusters scatter by 20 % and more, and a random dip would pass for a floor.
constexpr double kMinClusters = 10.0;

double cluster_of(const core::AllanPoint& p, double rate_Hz) {
  return std::round(p.tau_s * rate_Hz);
}

std::size_t lowest_point(const std::vector<core::AllanPoint>& curve, double n, double rate_Hz) {
  std::size_t low = 0;
  for (std::size_t i = 1; i < curve.size(); ++i) {
    if (n / cluster_of(curve[i], rate_Hz) < kMinClusters) break;
    if (curve[i].adev < curve[low].adev) low = i;
  }
  return low;
}

// Whether the curve turns up after `low`: a later point above it by more than twice their
// combined standard error (flicker degrees of freedom), so that the scatter of a curve
// still falling at the rest's end does not read as a floor.
bool turns_up_after(const std::vector<core::AllanPoint>& curve, std::size_t low, double n,
                    double rate_Hz) {
  const double var_low = 1.0 / (2.0 * flicker_edf(n, cluster_of(curve[low], rate_Hz)));
  for (std::size_t j = low + 1; j < curve.size(); ++j) {
    const double var_j = 1.0 / (2.0 * flicker_edf(n, cluster_of(curve[j], rate_Hz)));
    const double rise = curve[j].adev / curve[low].adev - 1.0;
    if (rise > 2.0 * std::sqrt(var_low + var_j)) return true;
  }
  return false;
}

// sigma with its chi-square interval: edf s^2 / sigma^2 is chi-square with edf degrees of
// freedom, so sigma lies in s sqrt(edf / q) for q at 0.975 and 0.025; the standard error is
// the large-sample s / sqrt(2 edf). Scaled by `factor` into the figure's unit.
Estimate chi_square_estimate(double s, double edf, double factor, const char* how) {
  Estimate e;
  e.value = s * factor;
  e.std_error = s * factor / std::sqrt(2.0 * edf);
  e.ci95_lo = s * factor * std::sqrt(edf / chi_square_quantile(0.975, edf));
  e.ci95_hi = s * factor * std::sqrt(edf / chi_square_quantile(0.025, edf));
  e.dof = edf;
  e.uncertainty = how;
  return e;
}

// The white term beside the floor (IEEE Std 952, annex C): white rate noise N and a flicker
// floor give the Allan variance N^2 / tau + floor(tau), and a weighted least-squares fit of that
// sum separates N from the floor that one point at 1 s holds with it. The floor is fitted as
// F^2 + G ln tau: a flicker band that starts near the fit's taus (the sensors' bank of
// Gauss-Markov terms from 0.1 s) still rises there, nearly linearly in ln tau (0.31, 0.50,
// 0.69, 0.86 of its floor at 0.05, 0.1, 0.2, 0.5 s), and a constant would take that rise from
// the white term: N read 2 % (fit from 3 samples) to 6 % (from 10) low over 5 s rests with a
// floor twice the white term at 1 s; with G, within 1 %. The fit spans kFitSpan in tau from
// its start, less if the curve's lowest point comes first (a rate random walk or a drift bends
// the curve up beyond it; no K^2 tau / 3 term is fitted): far enough for three terms, near
// enough for the ln tau form; a span of 60 read N 2 % low beside the bank and its interval
// covered 0.98 on 5 s rests, 20 holds both (within 1 %, 0.95 ... 0.965).
constexpr std::size_t kMinFitPoints = 4;
constexpr double kFitSpan = 20.0;

// The fit's shortest cluster. The gyro's output filter correlates neighbouring samples; for a
// lag-one correlation r (one pole: e^(-2 pi f_c / f_s)) the Allan variance at m samples falls
// short of N^2 / tau by 3 r / (m (1 - r^2)). r is read from the first differences (lag-one
// correlation -(1 - r) / 2), which the floor's slow terms do not reach; its scatter is
// sqrt(2 / n), 0.045 over a 5 s rest at 200 Hz. An r within three of those is taken as none and
// the fit starts at kMinWhiteCluster samples: the IDG-300's 140 Hz on a 200 Hz logger has
// r = 0.012, 3.6 % short at one sample, 1.2 % at three (N read 1 % low). A larger r moves the
// start to where the shortfall is under kShapingTolerance. Starting later costs: over 5 s the
// white term's scatter grows by half from 3 to 5 samples and doubles again to 10; starting at
// one would halve it but read the IDG-300's N 2 % low. The ADC's quantisation adds lsb^2 / 12
// a sample, white once the noise spans an lsb: part of the white term at every tau, no tau
// separates it (under an lsb the samples are not white either, and the start at three keeps
// the shortest clusters out).
constexpr double kMinWhiteCluster = 3.0;
constexpr double kShapingTolerance = 0.01;

double neighbour_correlation(const Eigen::VectorXd& y) {
  double lag0 = 0.0, lag1 = 0.0, prev = 0.0;
  for (Eigen::Index i = 1; i < y.size(); ++i) {
    const double d = y(i) - y(i - 1);
    lag0 += d * d;
    if (i > 1) lag1 += d * prev;
    prev = d;
  }
  return lag0 > 0.0 ? std::clamp(1.0 + 2.0 * lag1 / lag0, 0.0, 0.999) : 0.0;
}

double shortest_white_cluster(double r, double n) {
  if (r <= 3.0 * std::sqrt(2.0 / n)) return kMinWhiteCluster;
  return std::max(kMinWhiteCluster, std::ceil(3.0 * r / ((1.0 - r * r) * kShapingTolerance)));
}

// The running sum of the Allan kernel of m samples (-1 on [0, m), +1 on [m, 2m)) below x.
double kernel_below(double x, double m) {
  if (x <= 0.0 || x >= 2.0 * m) return 0.0;
  return x <= m ? -x : x - 2.0 * m;
}

// The covariance of the overlapping Allan variances at a and b samples of unit white noise
// over their means (1 / a, 1 / b): each is a sum of squared kernel outputs, and by Isserlis'
// theorem Cov(u^2, v^2) = 2 E[u v]^2, with E[u v] the kernels' overlap at their offset. The
// points share samples, so they are correlated (over a 5 s rest at 200 Hz, 3 samples against 5:
// 0.67): weighing them as independent would make N^2's standard error 18 % too small there.
double white_relative_covariance(double n, double a, double b) {
  const double Ja = n - 2.0 * a + 1.0, Jb = n - 2.0 * b + 1.0;
  double sum = 0.0;
  for (double d = 1.0 - 2.0 * b; d < 2.0 * a; d += 1.0) {
    const double pairs = std::min(Ja, Jb - d) - std::max(0.0, -d);
    if (pairs <= 0.0) continue;
    const double c =
        kernel_below(2.0 * a - d, b) - 2.0 * kernel_below(a - d, b) + kernel_below(-d, b);
    sum += pairs * c * c;
  }
  return sum / (2.0 * a * b * Ja * Jb);
}

struct WhiteFit {
  double white_var = 0.0;      // N^2, (deg/s)^2 s
  double white_var_var = 0.0;  // its variance
  std::size_t first = 0, last = 0;
};

// X' W X by dot products in a fixed order (normal_equations.hpp says why).
Eigen::Matrix3d gram_of(const Eigen::MatrixXd& X, const Eigen::MatrixXd& WX) {
  Eigen::Matrix3d G;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) G(i, j) = X.col(i).dot(WX.col(j));
  }
  return G;
}

// Weighted least squares of avar on [1 / tau, 1, ln tau], each point weighted by its variance
// as white noise alone would have it ((1 / tau)^2 times its exact relative variance). The
// weights so hold no datum: the estimate is a fixed linear combination a . avar, and its
// variance a' C a is as exact as the covariance C. Weights from the fitted model (reweighting)
// tie them to the data and made the 5 s rests' interval 7 % too wide; the cost of not
// reweighting is a few % of spread. C: the points' white-noise correlations, each point's
// standard error its model value (N^2 / tau + floor, the floor as fitted: clipping its noise at
// zero would bias C up) times its white relative standard error; the floor's fewer degrees
// of freedom are left out, as the fit leans on the short taus where white noise rules.
WhiteFit fit_white(const std::vector<core::AllanPoint>& curve, std::size_t first, std::size_t last,
                   double n, double rate_Hz) {
  const auto k = static_cast<Eigen::Index>(last - first + 1);
  Eigen::VectorXd tau(k), m(k), avar(k), rel_var(k), w(k);
  Eigen::MatrixXd X(k, 3);
  for (Eigen::Index i = 0; i < k; ++i) {
    const core::AllanPoint& p = curve[first + std::size_t(i)];
    tau(i) = p.tau_s;
    m(i) = cluster_of(p, rate_Hz);
    avar(i) = p.adev * p.adev;
    rel_var(i) = white_relative_covariance(n, m(i), m(i));
    w(i) = tau(i) * tau(i) / rel_var(i);
    X.row(i) << 1.0 / tau(i), 1.0, std::log(tau(i) / tau(0));
  }
  const Eigen::MatrixXd WX = X.array().colwise() * w.array();
  const Eigen::MatrixXd S = gram_of(X, WX).inverse() * WX.transpose();  // 3 x k: c = S avar
  const Eigen::Vector3d c = S * avar;
  const Eigen::VectorXd a = S.row(0).transpose();
  const double N2 = c(0);
  Eigen::VectorXd sd(k);
  for (Eigen::Index i = 0; i < k; ++i) {
    const double model = std::max(0.0, std::max(N2, 0.0) / tau(i) + c(1) + c(2) * X(i, 2));
    sd(i) = model * std::sqrt(rel_var(i));
  }
  double var = 0.0;
  for (Eigen::Index i = 0; i < k; ++i) {
    var += a(i) * a(i) * sd(i) * sd(i);
    for (Eigen::Index j = i + 1; j < k; ++j) {
      const double rho =
          white_relative_covariance(n, m(i), m(j)) / std::sqrt(rel_var(i) * rel_var(j));
      var += 2.0 * a(i) * a(j) * rho * sd(i) * sd(j);
    }
  }
  return {N2, var, first, last};
}

// The fit's points: from the shortest cluster the samples' correlation allows over kFitSpan in
// tau or to the curve's lowest point if that comes first, at least kMinFitPoints, all with
// kMinClusters clusters in the rest.
WhiteFit white_term(const Eigen::VectorXd& rate_dps, const std::vector<core::AllanPoint>& curve,
                    std::size_t low, double rate_Hz) {
  const double n = double(rate_dps.size());
  const double r = neighbour_correlation(rate_dps), m_lo = shortest_white_cluster(r, n);
  std::size_t first = 0;
  while (first < curve.size() && cluster_of(curve[first], rate_Hz) < m_lo) ++first;
  std::size_t end = first;
  while (end + 1 < curve.size() && cluster_of(curve[end + 1], rate_Hz) <= kFitSpan * m_lo &&
         n / cluster_of(curve[end + 1], rate_Hz) >= kMinClusters) {
    ++end;
  }
  const std::size_t last = std::max(std::min(low, end), first + kMinFitPoints - 1);
  if (last >= curve.size() || n / cluster_of(curve[last], rate_Hz) < kMinClusters) {
    throw core::InputError(
        "rest noise: " + std::to_string(rate_dps.size()) + " samples at rest hold fewer than " +
        std::to_string(kMinFitPoints) + " cluster sizes of " + core::format_number(kMinClusters) +
        " clusters from " + core::format_number(m_lo) + " samples (the neighbours' correlation " +
        core::format_number(r) + ") for the white term beside the floor");
  }
  return fit_white(curve, first, last, n, rate_Hz);
}

// N in deg/sqrt(h) from the fit: N^2's variance as Satterthwaite's degrees of freedom
// 2 N^4 / var, its chi-square interval like a single point's. A white term the fit cannot
// tell from zero (N^2 <= 0) is reported as 0, its interval's upper end N^2 + 2 sd(N^2)
// and half of that as its standard error.
Estimate white_estimate(const WhiteFit& f) {
  const char* how =
      "weighted least squares of the Allan variance to N^2 / tau + F^2 + G ln tau, its variance "
      "under the "
      "points' overlapping-sample covariance, Satterthwaite degrees of freedom";
  if (f.white_var > 0.0) {
    const double edf = 2.0 * f.white_var * f.white_var / f.white_var_var;
    return chi_square_estimate(std::sqrt(f.white_var), edf, kSqrtSecondsPerSqrtHour, how);
  }
  Estimate e;
  e.value = e.ci95_lo = 0.0;
  e.ci95_hi = std::sqrt(std::max(0.0, f.white_var + 2.0 * std::sqrt(f.white_var_var))) *
              kSqrtSecondsPerSqrtHour;
  e.std_error = e.ci95_hi / 2.0;
  e.uncertainty = std::string(how) + "; the white term not resolved, an upper bound";
  return e;
}

// The cluster size of 1 s, after the checks: a rate beyond the rest's length is refused
// before it becomes an index.
Eigen::Index checked_cluster_of_1s(const Eigen::Ref<const Eigen::VectorXd>& V, double rate_Hz,
                                   double scale) {
  if (!std::isfinite(rate_Hz) || !(rate_Hz > 0.0)) {
    throw core::InputError("rest noise: the sample rate " + core::format_number(rate_Hz) +
                           " Hz is not finite and > 0");
  }
  if (!std::isfinite(scale) || scale == 0.0) {
    throw core::InputError("rest noise: the scale factor " + core::format_number(scale) +
                           " V/(deg/s) is not finite and nonzero");
  }
  const double m = std::max(1.0, std::round(rate_Hz));
  if (double(V.size()) < 3.0 * m) {
    throw core::InputError("rest noise: " + std::to_string(V.size()) +
                           " samples at rest, at least " + core::format_number(3.0 * m) +
                           " needed (three clusters of 1 s for the Allan deviation)");
  }
  for (Eigen::Index i = 0; i < V.size(); ++i) {
    if (!std::isfinite(V(i))) {
      throw core::InputError("rest noise: sample " + std::to_string(i) + " is not finite");
    }
  }
  return static_cast<Eigen::Index>(m);
}

}  // namespace

RestNoise rest_noise(const Eigen::Ref<const Eigen::VectorXd>& V, double rate_Hz,
                     double scale_V_per_dps) {
  const Eigen::Index m = checked_cluster_of_1s(V, rate_Hz, scale_V_per_dps);
  const Eigen::VectorXd rate_dps = V / scale_V_per_dps;
  const double n = double(rate_dps.size());
  RestNoise out;
  const core::AllanPoint at_1s = core::allan_deviation(rate_dps, rate_Hz, {m}).at(0);
  out.sigma_1s_deg_per_rth = chi_square_estimate(
      at_1s.adev, white_edf(n, double(m)), std::sqrt(at_1s.tau_s) * kSqrtSecondsPerSqrtHour,
      "overlapping Allan deviation at 1 s, white-noise degrees of freedom");
  out.allan_dps = core::allan_deviation(
      rate_dps, rate_Hz, core::log_cluster_sizes(rate_dps.size(), kClustersPerDecade));
  const std::size_t low = lowest_point(out.allan_dps, n, rate_Hz);
  const WhiteFit white = white_term(rate_dps, out.allan_dps, low, rate_Hz);
  out.angle_random_walk_deg_per_rth = white_estimate(white);
  out.angle_random_walk_tau_lo_s = out.allan_dps[white.first].tau_s;
  out.angle_random_walk_tau_hi_s = out.allan_dps[white.last].tau_s;
  const core::AllanPoint& floor = out.allan_dps[low];
  out.floor_reached = turns_up_after(out.allan_dps, low, n, rate_Hz);
  out.bias_instability_tau_s = floor.tau_s;
  out.bias_instability_dps = chi_square_estimate(
      floor.adev, flicker_edf(n, cluster_of(floor, rate_Hz)), 1.0 / kFlickerFloor,
      "the Allan floor over 0.664, flicker-noise degrees of freedom");
  return out;
}

}  // namespace gyrorig::calib
