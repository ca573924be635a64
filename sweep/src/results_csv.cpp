#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "gyrorig/sweep/number_text.hpp"
#include "gyrorig/sweep/results.hpp"

namespace gyrorig::sweep {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

const pipeline::MethodComparison* find_method(const pipeline::ChannelComparison* ch,
                                              const std::string& key) {
  if (!ch) return nullptr;
  for (const auto& [prefix, methods] :
       {std::pair{std::string(kEncoderPrefix), &ch->encoder_methods},
        std::pair{std::string(kAllReferencesPrefix), &ch->all_references_methods}}) {
    if (key.rfind(prefix, 0) != 0) continue;
    for (const auto& m : *methods) {
      if (m.method == key.substr(prefix.size())) return &m;
    }
    return nullptr;
  }
  return ch->method(key);
}

std::vector<double> case_metrics(const CaseResult& c, const std::vector<std::string>& channels,
                                 bool encoder) {
  std::vector<double> v = {c.omega_n_rad_s, c.zeta, c.swing_s, c.peak_rate_dps};
  for (const auto& name : channels) {
    const pipeline::ChannelComparison* ch = nullptr;
    for (const auto& x : c.channels) {
      if (x.channel == name) ch = &x;
    }
    for (const auto& m : method_keys(encoder)) {
      const pipeline::MethodComparison* mc = find_method(ch, m);
      if (!mc) {
        v.insert(v.end(), 4, kNoValue);
        continue;
      }
      const double width_pct = 100.0 * (mc->ci95_hi_V_per_dps - mc->ci95_lo_V_per_dps) /
                               std::abs(ch->truth_scale_V_per_dps);
      v.insert(v.end(),
               {mc->scale_V_per_dps, mc->relative_error_pct, width_pct, mc->covers ? 1.0 : 0.0});
    }
    v.push_back(ch ? ch->truth_scale_V_per_dps : kNoValue);
    v.push_back(ch ? 1e3 * ch->zero_bias_error_V : kNoValue);
  }
  return v;
}

std::vector<std::string> results_header(const SweepPlan& plan) {
  std::vector<std::string> h = {"case", "point", "seed"};
  for (const auto& k : plan.design().keys) h.push_back(k);
  for (const auto& c : metric_columns(plan.spec().channels, plan.spec().encoder)) h.push_back(c);
  h.push_back("status");
  h.push_back("reason");
  return h;
}

namespace {

void append_row(std::string& out, const std::vector<std::string>& fields) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ',';
    out += csv_field(fields[i]);
  }
  out += '\n';
}

}  // namespace

std::string results_csv(const SweepPlan& plan, const std::vector<CaseResult>& cases) {
  std::string out;
  append_row(out, results_header(plan));
  for (const auto& c : cases) {
    std::vector<std::string> f = {std::to_string(c.id.index), std::to_string(c.id.point),
                                  std::to_string(c.id.seed)};
    for (const auto& v : plan.design().points[c.id.point]) f.push_back(v);
    for (double m : case_metrics(c, plan.spec().channels, plan.spec().encoder)) {
      f.push_back(std::isnan(m) ? std::string() : number_text(m));
    }
    f.push_back(core::to_string(c.status));
    std::string reason = c.reason;
    for (char& ch : reason) {
      if (ch == '\n' || ch == '\r') ch = ' ';
    }
    f.push_back(reason);
    append_row(out, f);
  }
  return out;
}

}  // namespace gyrorig::sweep
