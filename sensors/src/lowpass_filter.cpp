#include "gyrorig/sensors/lowpass_filter.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>
#include <unsupported/Eigen/MatrixFunctions>

#include "gyrorig/core/units.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::sensors {

namespace {

using core::kPi;

[[noreturn]] void fail(const std::string& path, const std::string& key, const std::string& what) {
  throw core::InputError(path + "." + key + ": " + what);
}

}  // namespace

LowPassFilter::LowPassFilter(const FilterSpec& spec, double rate_Hz, const std::string& path)
    : spec_(spec) {
  if (spec.order < 0 || spec.order > 4) {
    fail(path, "order", "must be 0 (no filter) to 4, got " + std::to_string(spec.order));
  }
  if (spec.order == 0) return;
  if (!(spec.corner_Hz > 0.0) || !std::isfinite(spec.corner_Hz)) {
    std::ostringstream os;
    os << "must be above 0 Hz when the order is above 0, got " << spec.corner_Hz;
    fail(path, "corner_Hz", os.str());
  }
  if (!(spec.corner_Hz < 0.5 * rate_Hz)) {
    std::ostringstream os;
    os << spec.corner_Hz << " Hz is at or above the Nyquist frequency " << 0.5 * rate_Hz
       << " Hz of the internal rate " << rate_Hz << " Hz";
    fail(path, "corner_Hz", os.str());
  }
  const double wc = 2.0 * kPi * spec.corner_Hz;
  const double dt = 1.0 / rate_Hz;
  // Butterworth: pole pairs with damping sin(pi (2k - 1) / (2n)), one real pole if n is odd.
  std::vector<double> zetas;
  for (int k = 1; k <= spec.order / 2; ++k) {
    zetas.push_back(std::sin(kPi * (2 * k - 1) / (2.0 * spec.order)));
  }
  if (spec.order % 2 == 1) zetas.push_back(-1.0);  // marks the first-order section
  for (const double zeta : zetas) {
    Section s;
    s.wc = wc;
    s.zeta = zeta;
    s.n = zeta < 0.0 ? 1 : 2;
    Eigen::MatrixXd a(s.n, s.n);
    Eigen::VectorXd b(s.n);
    if (s.n == 1) {
      a << -wc;
      b << wc;
    } else {
      a << 0.0, 1.0, -wc * wc, -2.0 * zeta * wc;
      b << 0.0, wc * wc;
    }
    // First-order hold: with u(t) = u_k + (u_{k+1} - u_k) t / dt on the step, the augmented
    // system z = [x, u, du/dt] has z' = M z, and one step is exp(M dt) exactly.
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(s.n + 2, s.n + 2);
    m.topLeftCorner(s.n, s.n) = a;
    m.block(0, s.n, s.n, 1) = b;
    m(s.n, s.n + 1) = 1.0;
    const Eigen::MatrixXd e = (m * dt).exp();
    const Eigen::MatrixXd phi = e.topLeftCorner(s.n, s.n);
    const Eigen::VectorXd x_ss =
        (Eigen::MatrixXd::Identity(s.n, s.n) - phi).partialPivLu().solve(e.block(0, s.n, s.n, 1));
    for (int r = 0; r < s.n; ++r) {
      for (int c = 0; c < s.n; ++c) s.phi[r][c] = phi(r, c);
      s.g0[r] = e(r, s.n);
      s.g1[r] = e(r, s.n + 1) / dt;
      s.x_ss[r] = x_ss[r];
    }
    sections_.push_back(s);
  }
}

void LowPassFilter::apply(Eigen::Ref<Eigen::VectorXd> x) const {
  const Eigen::Index n = x.size();
  if (n == 0) return;
  for (const Section& s : sections_) {
    if (s.n == 1) {
      const double phi = s.phi[0][0], g0 = s.g0[0], g1 = s.g1[0];
      double state = s.x_ss[0] * x[0];
      for (Eigen::Index k = 0; k + 1 < n; ++k) {
        const double u = x[k], du = x[k + 1] - x[k];
        x[k] = state;
        state = phi * state + g0 * u + g1 * du;
      }
      x[n - 1] = state;
    } else {
      const double p00 = s.phi[0][0], p01 = s.phi[0][1], p10 = s.phi[1][0], p11 = s.phi[1][1];
      const double a0 = s.g0[0], a1 = s.g0[1], b0 = s.g1[0], b1 = s.g1[1];
      double s0 = s.x_ss[0] * x[0], s1 = s.x_ss[1] * x[0];
      for (Eigen::Index k = 0; k + 1 < n; ++k) {
        const double u = x[k], du = x[k + 1] - x[k];
        x[k] = s0;
        const double n0 = p00 * s0 + p01 * s1 + a0 * u + b0 * du;
        const double n1 = p10 * s0 + p11 * s1 + a1 * u + b1 * du;
        s0 = n0;
        s1 = n1;
      }
      x[n - 1] = s0;
    }
  }
}

std::complex<double> LowPassFilter::response(double f_Hz) const {
  const std::complex<double> s(0.0, 2.0 * kPi * f_Hz);
  std::complex<double> h(1.0, 0.0);
  for (const Section& sec : sections_) {
    if (sec.n == 1) {
      h *= sec.wc / (s + sec.wc);
    } else {
      h *= sec.wc * sec.wc / (s * s + 2.0 * sec.zeta * sec.wc * s + sec.wc * sec.wc);
    }
  }
  return h;
}

}  // namespace gyrorig::sensors
