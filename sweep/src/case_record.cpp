#include "gyrorig/sweep/case_record.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/outcomes.hpp"
#include "gyrorig/io/sha256.hpp"
#include "gyrorig/pipeline/comparison_fields.hpp"

namespace gyrorig::sweep {

using core::InputError;
using nlohmann::json;

namespace {

// nlohmann writes doubles shortest round-trip; JSON has no NaN, so a missing value is null.
json num(double v) { return std::isfinite(v) ? json(v) : json(); }

double num_of(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key)) throw InputError(where + ": no '" + key + "'");
  const json& v = j.at(key);
  if (v.is_null()) return kNoValue;
  if (!v.is_number()) throw InputError(where + ": '" + key + "' must be a number or null");
  return v.get<double>();
}

const json& member(const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw InputError(where + ": no '" + key + "'");
  return j.at(key);
}

std::string text_of(const json& j, const char* key, const std::string& where) {
  const json& v = member(j, key, where);
  if (!v.is_string()) throw InputError(where + ": '" + key + "' must be a string");
  return v.get<std::string>();
}

std::size_t index_of(const json& j, const char* key, const std::string& where) {
  const json& v = member(j, key, where);
  if (!v.is_number_unsigned()) throw InputError(where + ": '" + key + "' must be a whole number");
  return v.get<std::size_t>();
}

json method_json(const pipeline::MethodComparison& m) {
  json j = {{pipeline::kMethodField, m.method}, {pipeline::kCoversField, m.covers}};
  for (const auto& f : pipeline::kMethodNumbers) j[f.name] = num(m.*f.member);
  return j;
}

pipeline::MethodComparison method_of(const json& j, const std::string& where) {
  pipeline::MethodComparison m;
  m.method = text_of(j, pipeline::kMethodField, where);
  for (const auto& f : pipeline::kMethodNumbers) m.*f.member = num_of(j, f.name, where);
  const json& c = member(j, pipeline::kCoversField, where);
  if (!c.is_boolean()) throw InputError(where + ": 'covers' must be true or false");
  m.covers = c.get<bool>();
  return m;
}

json methods_json(const std::vector<pipeline::MethodComparison>& methods) {
  json out = json::array();
  for (const auto& m : methods) out.push_back(method_json(m));
  return out;
}

std::vector<pipeline::MethodComparison> methods_of(const json& ms, const char* field,
                                                   const std::string& where) {
  if (!ms.is_array()) throw InputError(where + ": '" + field + "' must be a list");
  std::vector<pipeline::MethodComparison> out;
  for (const auto& m : ms) out.push_back(method_of(m, where));
  return out;
}

json channel_json(const pipeline::ChannelComparison& c) {
  json j = {{pipeline::kChannelField, c.channel},
            {pipeline::kVerdictField, core::to_string(c.verdict)},
            {pipeline::kPolarityField, core::to_string(c.polarity)},
            {pipeline::kMethodsField, methods_json(c.methods)}};
  for (const auto& f : pipeline::kChannelNumbers) j[f.name] = num(c.*f.member);
  // Against the encoder and over every reference at once only when there are some, so a
  // pot-only trial's records are as they were.
  if (!c.encoder_methods.empty())
    j[pipeline::kEncoderMethodsField] = methods_json(c.encoder_methods);
  if (!c.all_references_methods.empty()) {
    j[pipeline::kAllReferencesMethodsField] = methods_json(c.all_references_methods);
  }
  return j;
}

pipeline::ChannelComparison channel_of(const json& j, const std::string& where) {
  pipeline::ChannelComparison c;
  c.channel = text_of(j, pipeline::kChannelField, where);
  for (const auto& f : pipeline::kChannelNumbers) c.*f.member = num_of(j, f.name, where);
  const auto v = core::parse_verdict(text_of(j, pipeline::kVerdictField, where));
  const auto p = core::parse_polarity(text_of(j, pipeline::kPolarityField, where));
  if (!v || !p) throw InputError(where + ": unknown verdict or polarity");
  c.verdict = *v;
  c.polarity = *p;
  c.methods = methods_of(member(j, pipeline::kMethodsField, where), pipeline::kMethodsField, where);
  for (const auto& [field, list] :
       {std::pair{pipeline::kEncoderMethodsField, &c.encoder_methods},
        std::pair{pipeline::kAllReferencesMethodsField, &c.all_references_methods}}) {
    if (j.contains(field)) *list = methods_of(j.at(field), field, where);
  }
  return c;
}

}  // namespace

std::string case_record(const CaseResult& r) {
  json channels = json::array();
  for (const auto& c : r.channels) channels.push_back(channel_json(c));
  const json j = {{"case", r.id.index},
                  {"point", r.id.point},
                  {"seed", r.id.seed},
                  {"status", core::to_string(r.status)},
                  {"reason", r.reason},
                  {"omega_n_rad_s", num(r.omega_n_rad_s)},
                  {"zeta", num(r.zeta)},
                  {"swing_s", num(r.swing_s)},
                  {"peak_rate_dps", num(r.peak_rate_dps)},
                  {"channels", channels}};
  return j.dump();  // one line: dump() escapes every control character in strings
}

CaseResult parse_case_record(std::string_view line, const std::string& where) {
  json j;
  try {
    j = json::parse(line);
  } catch (const json::parse_error&) {
    throw InputError(where + ": not a case record (malformed JSON)");
  }
  if (!j.is_object()) throw InputError(where + ": not a case record");
  CaseResult r;
  r.id.index = index_of(j, "case", where);
  r.id.point = index_of(j, "point", where);
  r.id.seed = index_of(j, "seed", where);
  const std::string status = text_of(j, "status", where);
  const auto parsed = core::parse_trial_status(status);
  if (!parsed || *parsed == core::TrialStatus::kNotRun)
    throw InputError(where + ": unknown status '" + status + "' (ok, failed or error)");
  r.status = *parsed;
  r.reason = text_of(j, "reason", where);
  r.omega_n_rad_s = num_of(j, "omega_n_rad_s", where);
  r.zeta = num_of(j, "zeta", where);
  r.swing_s = num_of(j, "swing_s", where);
  r.peak_rate_dps = num_of(j, "peak_rate_dps", where);
  const json& cs = member(j, "channels", where);
  if (!cs.is_array()) throw InputError(where + ": 'channels' must be a list");
  for (const auto& c : cs) r.channels.push_back(channel_of(c, where));
  return r;
}

std::string sweep_identity(const SweepPlan& plan) {
  return io::sha256_hex(io::sha256_file(plan.spec().file) + io::sha256_file(plan.spec().base));
}

}  // namespace gyrorig::sweep
