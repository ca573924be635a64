#include "gyrorig/campaign/combine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

#include "gyrorig/calib/distributions.hpp"
#include "gyrorig/calib/rate_figures.hpp"

namespace gyrorig::campaign {

namespace {
// The probability a normal's k = 2 interval holds, erf(sqrt(2)): 95.45 %.
const double kNormalLevelOfK2 = std::erf(std::sqrt(2.0));
}  // namespace

double Combined::dof() const {
  if (!(std_error_spread > std_error_fit) || count < 2) {
    return std::numeric_limits<double>::infinity();
  }
  return double(count - 1);
}

double coverage_factor_for(double dof) {
  return std::isfinite(dof) ? calib::student_t_quantile(0.5 + 0.5 * kNormalLevelOfK2, dof) : 2.0;
}

double Combined::coverage_factor() const { return coverage_factor_for(dof()); }

Combined combine(const std::vector<double>& values, const std::vector<double>& std_errors) {
  if (values.empty()) throw std::invalid_argument("combine: no values");
  const bool weighted = !std_errors.empty();
  if (weighted && std_errors.size() != values.size()) {
    throw std::invalid_argument("combine: values and standard errors differ in number");
  }
  double sw = 0.0, swv = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    double w = 1.0;
    if (weighted) {
      if (!(std_errors[i] > 0.0) || !std::isfinite(std_errors[i])) {
        throw std::invalid_argument("combine: a standard error not above zero");
      }
      w = 1.0 / (std_errors[i] * std_errors[i]);
    }
    sw += w;
    swv += w * values[i];
  }
  Combined c;
  c.count = values.size();
  c.value = swv / sw;
  c.std_error_fit = weighted ? 1.0 / std::sqrt(sw) : 0.0;
  if (values.size() > 1) {
    double ss = 0.0;
    for (std::size_t i = 0; i < values.size(); ++i) {
      const double w = weighted ? 1.0 / (std_errors[i] * std_errors[i]) : 1.0;
      ss += w * (values[i] - c.value) * (values[i] - c.value);
    }
    c.std_error_spread = std::sqrt(ss / (static_cast<double>(values.size() - 1) * sw));
  }
  return c;
}

Spread spread(const std::vector<double>& values) {
  Spread s;
  if (values.size() < 2) return s;
  double m = 0.0;
  for (double v : values) m += v;
  m /= static_cast<double>(values.size());
  double ss = 0.0;
  for (double v : values) ss += (v - m) * (v - m);
  s.dof = values.size() - 1;
  s.std = std::sqrt(ss / static_cast<double>(s.dof));
  return s;
}

double TableFigures::repeatability_ppm() const {
  return scale_V_per_dps.value != 0.0 ? 1e6 * repeat_V_per_dps.std / std::abs(scale_V_per_dps.value)
                                      : 0.0;
}

namespace {

const TableGyroFit* gyro_of(const TrialOutcome& t, const std::string& channel) {
  for (const auto& g : t.table) {
    if (g.channel == channel) return &g;
  }
  return nullptr;
}

int sign_of(const CampaignSpec& spec, const TrialOutcome& t) {
  return sim::table_axis_sign(spec.sessions[t.id.session].mounting);
}

// The trials of one session share their steps, so their fits' true standard errors are one;
// each trial's own is an estimate of few degrees of freedom (the IDG-300's 12 steps: 4), and
// weighting by it let an underestimated one take the mean (22 campaign seeds: the k = 2
// interval held the truth 18 times). Each is replaced by its session's pooled one,
// sqrt(sum dof se^2 / sum dof).
std::vector<double> pooled_in_sessions(const std::vector<calib::Estimate>& fits,
                                       const std::vector<std::size_t>& sessions) {
  std::map<std::size_t, std::pair<double, double>> sums;  // session: sum dof se^2, sum dof
  for (std::size_t i = 0; i < fits.size(); ++i) {
    const double dof = std::isfinite(fits[i].dof) ? fits[i].dof : 1.0;
    sums[sessions[i]].first += dof * fits[i].std_error * fits[i].std_error;
    sums[sessions[i]].second += dof;
  }
  std::vector<double> out;
  for (std::size_t s : sessions) out.push_back(std::sqrt(sums[s].first / sums[s].second));
  return out;
}

// Pooled over sessions: each session's repeats scatter about their own mean.
Spread pooled_repeats(const std::map<std::size_t, std::vector<double>>& by_session) {
  double ss = 0.0;
  std::size_t dof = 0;
  for (const auto& [session, k] : by_session) {
    const Spread s = spread(k);
    ss += static_cast<double>(s.dof) * s.std * s.std;
    dof += s.dof;
  }
  return {dof ? std::sqrt(ss / static_cast<double>(dof)) : 0.0, dof};
}

// The rests' angle random walk and bias instability, each trial's weighted by its own
// chi-square interval (a rest is its own record, not a share of a session's fit). A trial
// whose rest gave no figure (calib/rest_noise.hpp refused it: a 5 s rest whose samples read
// correlated, once in 600 rests of the shipped campaign) is left out, not the gyro's noise.
void rest_noise_figures(const std::vector<TrialOutcome>& outcomes, const std::string& channel,
                        const std::vector<std::size_t>& trials, TableFigures& f) {
  std::vector<double> arw, arw_se, bi, bi_se;
  std::vector<const TableGyroFit*> used;
  for (std::size_t i : trials) {
    const TableGyroFit& g = *gyro_of(outcomes[i], channel);
    if (!g.figures->angle_random_walk_deg_per_rth || !g.figures->bias_instability_dps) continue;
    bool usable = true;  // combine needs both standard errors
    for (const calib::Estimate* e :
         {&*g.figures->angle_random_walk_deg_per_rth, &*g.figures->bias_instability_dps}) {
      usable = usable && std::isfinite(e->std_error) && e->std_error > 0.0;
    }
    if (!usable) continue;
    arw.push_back(g.figures->angle_random_walk_deg_per_rth->value);
    arw_se.push_back(g.figures->angle_random_walk_deg_per_rth->std_error);
    bi.push_back(g.figures->bias_instability_dps->value);
    bi_se.push_back(g.figures->bias_instability_dps->std_error);
    f.bias_floors_reached += g.figures->bias_floor_reached ? 1 : 0;
    used.push_back(&g);
  }
  if (used.empty()) return;
  const double n = static_cast<double>(used.size());
  for (const TableGyroFit* g : used) {
    f.truth_angle_random_walk_deg_per_rth += g->truth_figures->angle_random_walk_deg_per_rth / n;
    f.truth_angle_random_walk_as_logged_deg_per_rth +=
        g->truth_figures->angle_random_walk_as_logged_deg_per_rth / n;
    f.truth_bias_instability_dps += g->truth_figures->bias_instability_dps / n;
  }
  f.angle_random_walk_deg_per_rth = combine(arw, arw_se);
  f.bias_instability_dps = combine(bi, bi_se);
}

// The trials' cubics' weighted mean (by the weights the trials' figures take, 1 / se^2)
// with covariance sum w^2 Cov / (sum w)^2; none when they were fitted over different rates
// or degrees, or given without their cubic.
std::optional<calib::RatePolynomial> mean_cubic(
    const std::vector<const calib::RatePolynomial*>& polys, const std::vector<double>& std_errors) {
  const calib::RatePolynomial& first = *polys.front();
  if (first.coefficients.size() == 0) return std::nullopt;
  const auto sorted = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  const std::vector<double> rates = sorted(first.rates_dps);
  for (const calib::RatePolynomial* p : polys) {
    if (p->coefficients.size() != first.coefficients.size() || sorted(p->rates_dps) != rates) {
      return std::nullopt;
    }
  }
  calib::RatePolynomial mean = first;
  mean.coefficients.setZero();
  mean.covariance.setZero();
  double w_sum = 0.0;
  for (std::size_t i = 0; i < polys.size(); ++i) {
    const double w = 1.0 / (std_errors[i] * std_errors[i]);
    mean.coefficients += w * polys[i]->coefficients;
    mean.covariance += w * w * polys[i]->covariance;
    w_sum += w;
  }
  mean.coefficients /= w_sum;
  mean.covariance /= w_sum * w_sum;
  mean.std_errors = mean.covariance.diagonal().cwiseSqrt();
  return mean;
}

// The campaign's nonlinearity is the one of its trials' mean cubic, and its truth the one of
// their noiseless cubics' mean with the same weights. The largest |deviation| is a folded
// statistic: each trial's noise in the even part raises its own figure, never lowers it, and
// a mean of n figures keeps that bias whole while its standard error falls by sqrt(n) (the
// shipped campaign's Y gyro: +37 ppm FS against a U of 63, covering 0.82 of 50 seeds); on the
// mean cubic the fold acts on noise sqrt(n) smaller. The even terms that flip with the
// mounting (the centripetal force on the g-sensitivity) average out of both alike. The
// trials' spread stays the standard error's other candidate. Without a common cubic, the
// mean of the trials' figures and of their truths, as before.
void combine_nonlinearity(const std::vector<const TableGyroFit*>& fits,
                          const std::vector<double>& std_errors, TableFigures& f) {
  std::vector<const calib::RatePolynomial*> polys, truths;
  for (const TableGyroFit* g : fits) {
    polys.push_back(&g->figures->polynomial);
    truths.push_back(&g->truth_figures->polynomial);
  }
  const auto mean = mean_cubic(polys, std_errors), truth = mean_cubic(truths, std_errors);
  if (!mean || !truth) return;
  const calib::Estimate n = calib::nonlinearity(*mean).ppm_fs;
  f.nonlinearity_ppm_fs.value = n.value;
  f.nonlinearity_ppm_fs.std_error_fit = n.std_error;
  f.truth_nonlinearity_ppm_fs = calib::nonlinearity(*truth).ppm_fs.value;
}

// The trials' own-axis figures, each weighted by its session's pooled error as the scale is
// (the same few degrees of freedom per trial); none when any trial lacks them.
void own_axis_figures(const std::vector<TrialOutcome>& outcomes, const std::string& channel,
                      const std::vector<std::size_t>& trials, TableFigures& f) {
  for (std::size_t i : trials) {
    const TableGyroFit& g = *gyro_of(outcomes[i], channel);
    if (!g.figures || !g.truth_figures) return;
  }
  std::vector<calib::Estimate> c1, nl, as;
  std::vector<const TableGyroFit*> fits;
  std::vector<std::size_t> sessions;
  for (std::size_t i : trials) {
    const TableGyroFit& g = *gyro_of(outcomes[i], channel);
    c1.push_back(g.figures->zero_rate_scale_V_per_dps);
    nl.push_back(g.figures->nonlinearity_ppm_fs);
    fits.push_back(&g);
    as.push_back(g.figures->asymmetry_ppm);
    sessions.push_back(outcomes[i].id.session);
    const double n = static_cast<double>(trials.size());
    f.truth_zero_rate_scale_V_per_dps += g.truth_figures->zero_rate_scale_V_per_dps / n;
    f.truth_nonlinearity_ppm_fs += g.truth_figures->nonlinearity_ppm_fs / n;
    f.truth_asymmetry_ppm += g.truth_figures->asymmetry_ppm / n;
  }
  const auto weighted = [&](const std::vector<calib::Estimate>& e) {
    std::vector<double> v;
    for (const auto& x : e) v.push_back(x.value);
    return combine(v, pooled_in_sessions(e, sessions));
  };
  f.zero_rate_scale_V_per_dps = weighted(c1);
  f.nonlinearity_ppm_fs = weighted(nl);
  combine_nonlinearity(fits, pooled_in_sessions(nl, sessions), f);
  f.asymmetry_ppm = weighted(as);
  rest_noise_figures(outcomes, channel, trials, f);
}

// The trials' rate-step lines of one channel, the slope in the board's own +axis sign (the
// mounting's taken out), with their sessions and the truth's mean slope.
struct Lines {
  std::vector<double> k, b;
  std::vector<calib::Estimate> ks, bs;
  std::vector<std::size_t> sessions;
  double truth_slope_V_per_dps = 0.0;
};

Lines lines_of(const CampaignSpec& spec, const std::vector<TrialOutcome>& outcomes,
               const std::string& channel, const std::vector<std::size_t>& trials) {
  Lines l;
  for (std::size_t i : trials) {
    const TableGyroFit& g = *gyro_of(outcomes[i], channel);
    const double sign = sign_of(spec, outcomes[i]);
    l.k.push_back(sign * g.fit.scale_V_per_dps.value);
    l.ks.push_back(g.fit.scale_V_per_dps);
    l.b.push_back(g.fit.bias_V.value);
    l.bs.push_back(g.fit.bias_V);
    l.sessions.push_back(outcomes[i].id.session);
    l.truth_slope_V_per_dps +=
        sign * g.truth_line_scale_V_per_dps / static_cast<double>(trials.size());
  }
  return l;
}

TableFigures table_figures(const CampaignSpec& spec, const std::vector<TrialOutcome>& outcomes,
                           const std::string& channel, const std::vector<std::size_t>& trials) {
  TableFigures f;
  f.trials = trials;
  const Lines l = lines_of(spec, outcomes, channel, trials);
  std::vector<double> res;
  std::map<std::size_t, std::vector<double>> by_session;
  for (std::size_t j = 0; j < trials.size(); ++j) {
    const TableGyroFit& g = *gyro_of(outcomes[trials[j]], channel);
    res.push_back(g.fit.max_residual_ppm_fs);
    by_session[l.sessions[j]].push_back(l.k[j]);
    f.truth_zero_rate_V += g.truth_zero_rate_V / static_cast<double>(trials.size());
  }
  f.truth_scale_V_per_dps = l.truth_slope_V_per_dps;
  f.scale_V_per_dps = combine(l.k, pooled_in_sessions(l.ks, l.sessions));
  f.bias_V = combine(l.b, pooled_in_sessions(l.bs, l.sessions));
  f.max_residual_ppm_fs = combine(res, {});
  f.repeat_V_per_dps = pooled_repeats(by_session);
  own_axis_figures(outcomes, channel, trials, f);
  return f;
}

CrossAxis cross_axis(const CampaignSpec& spec, const std::vector<TrialOutcome>& outcomes,
                     const std::string& channel, std::size_t session,
                     const std::vector<std::size_t>& trials) {
  CrossAxis c;
  c.session = session;
  const Lines l = lines_of(spec, outcomes, channel, trials);
  c.truth_slope_V_per_dps = l.truth_slope_V_per_dps;
  c.slope_V_per_dps = combine(l.k, pooled_in_sessions(l.ks, l.sessions));
  c.bias_V = combine(l.b, pooled_in_sessions(l.bs, l.sessions));
  return c;
}

GyroFigures gyro_figures(const CampaignSpec& spec, const std::vector<TrialOutcome>& outcomes,
                         const TableGyroFit& first) {
  GyroFigures g;
  g.channel = first.channel;
  g.axis = first.axis;
  std::map<std::size_t, std::vector<std::size_t>> by_session;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    if (gyro_of(outcomes[i], g.channel)) by_session[outcomes[i].id.session].push_back(i);
  }
  std::vector<std::size_t> own;
  for (const auto& [s, trials] : by_session) {
    if (sim::table_axis_index(spec.sessions[s].mounting) == g.axis) {
      g.own_sessions.push_back(s);
      g.per_session.push_back(table_figures(spec, outcomes, g.channel, trials));
      own.insert(own.end(), trials.begin(), trials.end());
    } else {
      g.cross_axis.push_back(cross_axis(spec, outcomes, g.channel, s, trials));
    }
  }
  if (!own.empty()) g.combined = table_figures(spec, outcomes, g.channel, own);
  return g;
}

// The position-mode trials of the gyro, weighted by their session's pooled fit error as the
// line is (the trials of a session share their moves and so their true error).
void position_figures(const std::vector<TrialOutcome>& outcomes, GyroFigures& g) {
  std::vector<double> k;
  std::vector<calib::Estimate> ks;
  std::vector<std::size_t> sessions;
  for (const auto& t : outcomes) {
    if (!t.turns || t.turns->channel != g.channel) continue;
    k.push_back(t.turns->own_scale_V_per_dps);
    ks.push_back(t.turns->fit.scale_V_per_dps);
    sessions.push_back(t.id.session);
    g.truth_position_scale_V_per_dps += t.turns->truth_position_scale_V_per_dps;
    if (std::find(g.position_sessions.begin(), g.position_sessions.end(), t.id.session) ==
        g.position_sessions.end()) {
      g.position_sessions.push_back(t.id.session);
    }
  }
  if (k.empty()) return;
  g.truth_position_scale_V_per_dps /= static_cast<double>(k.size());
  g.position_scale_V_per_dps = combine(k, pooled_in_sessions(ks, sessions));
}

// Kc's standard error from its 95 % interval; none when the method gives no interval.
double std_error_of(const pipeline::MethodComparison& m) {
  return (m.ci95_hi_V_per_dps - m.ci95_lo_V_per_dps) / (2.0 * 1.959963984540054);
}

Combined combine_methods(const std::vector<double>& k, const std::vector<double>& se) {
  const bool all =
      std::all_of(se.begin(), se.end(), [](double s) { return s > 0.0 && std::isfinite(s); });
  return combine(k, all ? se : std::vector<double>{});
}

std::vector<PendulumMethod> pendulum_figures(const std::vector<TrialOutcome>& outcomes) {
  struct Draws {
    std::map<std::size_t, std::vector<double>> k, se;
    std::vector<double> all_k, all_se;
    double truth = 0.0;
  };
  std::vector<std::pair<std::string, std::string>> order;
  std::map<std::pair<std::string, std::string>, Draws> draws;
  for (const auto& t : outcomes) {
    if (!t.pendulum) continue;
    for (const auto& ch : t.pendulum->channels) {
      for (const auto& m : ch.methods) {
        const auto key = std::make_pair(ch.channel, m.method);
        if (!draws.count(key)) order.push_back(key);
        Draws& d = draws[key];
        d.k[t.id.session].push_back(m.scale_V_per_dps);
        d.se[t.id.session].push_back(std_error_of(m));
        d.all_k.push_back(m.scale_V_per_dps);
        d.all_se.push_back(std_error_of(m));
        d.truth += ch.truth_scale_V_per_dps;
      }
    }
  }
  std::vector<PendulumMethod> out;
  for (const auto& key : order) {
    const Draws& d = draws[key];
    PendulumMethod p{key.first, key.second, {}, {}, {}, 0.0};
    for (const auto& [s, k] : d.k) {
      p.sessions.push_back(s);
      p.per_session.push_back(combine_methods(k, d.se.at(s)));
    }
    p.combined = combine_methods(d.all_k, d.all_se);
    p.truth_scale_V_per_dps = d.truth / static_cast<double>(d.all_k.size());
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace

CampaignFigures combine_campaign(const CampaignSpec& spec,
                                 const std::vector<TrialOutcome>& outcomes) {
  CampaignFigures f;
  for (const auto& t : outcomes) {
    for (const auto& g : t.table) {
      const bool seen = std::any_of(f.table.begin(), f.table.end(),
                                    [&](const GyroFigures& x) { return x.channel == g.channel; });
      if (!seen) f.table.push_back(gyro_figures(spec, outcomes, g));
    }
  }
  for (const auto& t : outcomes) {  // a gyro only position-mode sessions have along the table
    if (!t.turns) continue;
    const bool seen = std::any_of(f.table.begin(), f.table.end(), [&](const GyroFigures& x) {
      return x.channel == t.turns->channel;
    });
    if (!seen) {
      GyroFigures g;
      g.channel = t.turns->channel;
      g.axis = t.turns->axis;
      f.table.push_back(std::move(g));
    }
  }
  for (auto& g : f.table) position_figures(outcomes, g);
  f.pendulum = pendulum_figures(outcomes);
  if (!f.table.empty()) f.misalignment = misalignment_figures(spec, outcomes, f.table);
  return f;
}

}  // namespace gyrorig::campaign
