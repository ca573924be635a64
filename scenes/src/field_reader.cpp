#include "field_reader.hpp"

#include <cmath>
#include <limits>

namespace gyrorig::scene {

namespace {

// A range's bound as a whole number; the infinite and the largest bounds saturate.
std::int64_t whole(double bound) {
  constexpr double kTwo63 = 9223372036854775808.0;
  if (bound >= kTwo63) return std::numeric_limits<std::int64_t>::max();
  if (bound < -kTwo63) return std::numeric_limits<std::int64_t>::min();
  return static_cast<std::int64_t>(bound);
}

}  // namespace

bool FieldReader::skipped(const char* key, const core::FieldInfo& info) {
  if (info.has(core::kFixed)) return true;
  if (info.unused_by.empty()) return false;
  if (r_.has(key)) r_.fail(key, "not used by " + info.unused_by);
  return true;
}

void FieldReader::field(const char* key, double& v, const core::FieldInfo& info) {
  if (skipped(key, info)) return;
  v = info.has(core::kRequired) ? r_.required_number(key, info.range)
                                : r_.number(key, info.reader_default.value_or(v), info.range);
}

void FieldReader::field(const char* key, int& v, const core::FieldInfo& info) {
  if (skipped(key, info)) return;
  v = static_cast<int>(r_.integer(key, v, whole(info.range.min), whole(info.range.max)));
}

void FieldReader::field(const char* key, std::uint64_t& v, const core::FieldInfo& info) {
  if (skipped(key, info)) return;
  v = static_cast<std::uint64_t>(
      r_.integer(key, static_cast<std::int64_t>(v), whole(info.range.min), whole(info.range.max)));
}

void FieldReader::field(const char* key, bool& v, const core::FieldInfo& info) {
  if (skipped(key, info)) return;
  v = r_.boolean(key, v);
}

void FieldReader::field(const char* key, std::string& v, const core::FieldInfo& info) {
  if (skipped(key, info)) return;
  if (!info.choices.empty()) {
    v = r_.choice(key, v, info.choices);
  } else {
    v = info.has(core::kRequired) ? r_.required_text(key) : r_.text(key, v);
  }
}

void FieldReader::field(const char* key, std::optional<double>& v, const core::FieldInfo& info) {
  if (skipped(key, info)) return;
  v = r_.optional_number(key, info.range);
}

void FieldReader::field(const char* key, std::array<double, 3>& v, const core::FieldInfo& info) {
  if (skipped(key, info)) return;
  if (info.axis_map_without < 0) {
    const auto got = r_.numbers(key, {v[0], v[1], v[2]}, info.range);
    v = {got[0], got[1], got[2]};
    return;
  }
  // {<other axis>: value, <other axis>: value}: the own axis' letter is an unknown key.
  YamlReader m = r_.child(key);
  for (std::size_t i = 0; i < 3; ++i) {
    const bool own = static_cast<int>(i) == info.axis_map_without;
    v[i] = own ? 0.0 : m.number(core::kAxisLetters[i], v[i], info.range);
  }
  m.finish();
  record(key, m);
}

}  // namespace gyrorig::scene
