#pragma once
#include <type_traits>
// Bounds checks from the field lists (suite_fields.hpp): every number finite (or infinite where
// the list says infinity switches it off), non-zero where it must be, and inside its range:
// all of it where the range is the model's own (kHardRange), else only its sign.
// Throws core::InputError "PATH.key: must be ..., got V". Filters are left to their own checks,
// which LowPassFilter's constructor shares; a part's axes are checked one by one by their callers.
#include <array>
#include <optional>
#include <string>
#include <utility>

#include "gyrorig/core/fields.hpp"
#include "gyrorig/sensors/suite_fields.hpp"

namespace gyrorig::sensors::detail {

std::string show(double v);
[[noreturn]] void fail(const std::string& path, const std::string& key, const std::string& what);

class FieldChecker {
 public:
  explicit FieldChecker(std::string path) : path_(std::move(path)) {}

  void field(const char* key, double v, const core::FieldInfo& info) const;
  void field(const char* key, int v, const core::FieldInfo& info) const;
  void field(const char* key, const std::array<double, 3>& v, const core::FieldInfo& info) const {
    for (const double x : v) field(key, x, info);
  }
  void field(const char*, bool, const core::FieldInfo&) const {}
  void field(const char*, const std::string&, const core::FieldInfo&) const {}
  // A choice: the reader already refused any name enum_names does not list.
  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void field(const char*, E, const core::FieldInfo&) const {}

  template <class S>
  void child(const char* key, const S& sub, const core::FieldInfo& info) const {
    child(key, sub, info, [](auto& v, auto& s) { visit_fields(v, s); });
  }
  void child(const char*, const FilterSpec&, const core::FieldInfo&) const {}
  template <class S, class Fn>
  void child(const char* key, const S& sub, const core::FieldInfo&, Fn fn) const {
    FieldChecker inner(path_ + "." + key);
    fn(inner, sub);
  }
  template <class S>
  void optional(const char* key, const std::optional<S>& sub, const core::FieldInfo& info) const {
    if (sub) child(key, *sub, info);
  }
  template <class S>
  void keyed(const char*, const std::vector<S>&, const core::FieldInfo&, std::string S::*) const {}
  template <class S, class Reload>
  void preset(const char*, const S&, const std::string&, const core::FieldInfo&, Reload) const {}

 private:
  std::string path_;
};

// Checks every field of `spec` found at `path` ("board.gyro.axes.y").
template <class S>
void check_fields(const std::string& path, const S& spec) {
  FieldChecker checker(path);
  visit_fields(checker, spec);
}

}  // namespace gyrorig::sensors::detail
