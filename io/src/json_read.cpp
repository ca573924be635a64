#include "json_read.hpp"

#include <algorithm>
#include <cstring>
#include <string_view>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/input_limits.hpp"
#include "gyrorig/io/csv.hpp"

namespace gyrorig::io::detail {

using core::InputError;
using nlohmann::json;
namespace fs = std::filesystem;

void check_keys(const json& j, const std::set<std::string>& allowed, const std::string& where) {
  if (!j.is_object()) throw InputError(where + ": must be a JSON object");
  for (const auto& [key, value] : j.items()) {
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(where + ": unknown key " + core::excerpt(key) + " (known: " + list + ")");
    }
  }
}

std::optional<double> opt_number(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
  if (!j.at(key).is_number()) throw InputError(where + "." + key + ": must be a number");
  return j.at(key).get<double>();
}

std::optional<double> opt_number(const json& j, const char* key, const std::string& where,
                                 const Domain& domain) {
  const auto v = opt_number(j, key, where);
  if (v) checked(*v, domain, core::Where{"", 0, where + "." + key});
  return v;
}

std::optional<int> opt_int(const json& j, const char* key, const std::string& where,
                           const Domain& domain) {
  Domain whole = domain;
  whole.whole = true;
  const auto v = opt_number(j, key, where, whole);
  return v ? std::optional<int>(static_cast<int>(*v)) : std::nullopt;
}

std::optional<bool> opt_bool(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
  if (!j.at(key).is_boolean()) throw InputError(where + "." + key + ": must be true or false");
  return j.at(key).get<bool>();
}

std::optional<std::string> opt_string(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
  if (!j.at(key).is_string()) throw InputError(where + "." + key + ": must be a string");
  return j.at(key).get<std::string>();
}

std::vector<calib::TimeWindow> read_windows(const json& j, const std::string& where) {
  if (!j.is_array()) throw InputError(where + ": must be a list of {start_s, end_s}");
  std::vector<calib::TimeWindow> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string w = where + "[" + std::to_string(i) + "]";
    check_keys(j[i], {"start_s", "end_s", "what"}, w);
    const auto a = opt_number(j[i], "start_s", w, domain::kTimeS);
    const auto b = opt_number(j[i], "end_s", w, domain::kTimeS);
    if (!a || !b || !(*b > *a)) throw InputError(w + ": needs start_s < end_s");
    out.push_back({*a, *b, opt_string(j[i], "what", w).value_or("")});
  }
  return out;
}

json parse_json_file(const fs::path& file) {
  return parse_json_text(read_text(file, "check the path"), file);
}

json parse_json_text(const std::string& text, const fs::path& file) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    // Not only parse_error: a number past double (1e400) is out_of_range.406 (found by
    // fuzz_camera_json; it escaped as an internal error from every JSON reader).
    throw InputError(file.string() + ": not valid JSON (" + e.what() + ")");
  }
}

namespace {

// The scanner's place in `text`: position, line, and the key path of the value it is at.
struct JsonCursor {
  std::string_view text;
  std::size_t at = 0;
  int line = 1;
  std::string path;
  struct Open {
    bool object;
    std::size_t path_size;  // path's length before this container's key or index
    std::size_t index;
  };
  std::vector<Open> open;

  char peek() const { return at < text.size() ? text[at] : '\0'; }
  void blanks() {
    for (; at < text.size() && std::strchr(" \t\r\n", text[at]); ++at) line += text[at] == '\n';
  }
  std::string_view string_token() {  // at the opening quote; the raw text between the quotes
    const std::size_t from = ++at;
    while (at < text.size() && text[at] != '"') at += text[at] == '\\' ? 2 : 1;
    return text.substr(from, std::min(at++, text.size()) - from);
  }
  void next_member() {  // after '{' or ',' of an object: its key, then the ':'
    blanks();
    const std::string_view key = string_token();
    path.resize(open.back().path_size);
    if (!path.empty()) path += '.';
    path.append(key.data(), key.size());
    blanks();
    ++at;  // ':'
  }
  void next_element() {
    path.resize(open.back().path_size);
    path += '[';
    path += std::to_string(open.back().index);
    path += ']';
  }
};

}  // namespace

int json_line_of(std::string_view text, const std::string& key) {
  JsonCursor c;
  c.text = text;
  for (;;) {
    c.blanks();
    if (c.path == key && !key.empty()) return c.line;
    const char v = c.peek();
    if (v == '{' || v == '[') {
      c.open.push_back({v == '{', c.path.size(), 0});
      ++c.at;
      c.blanks();
      if (c.peek() != '}' && c.peek() != ']') {
        v == '{' ? c.next_member() : c.next_element();
        continue;
      }
    } else if (v == '"') {
      c.string_token();
      c.blanks();
    } else {
      while (c.at < text.size() && !std::strchr(",]} \t\r\n", text[c.at])) ++c.at;
      c.blanks();
    }
    // After a value: the next member or element, or the end of one or more containers.
    while (!c.open.empty()) {
      c.blanks();
      if (c.at >= text.size()) return 0;
      if (text[c.at++] == ',') {
        if (c.open.back().object) {
          c.next_member();
        } else {
          ++c.open.back().index;
          c.next_element();
        }
        break;
      }
      c.path.resize(c.open.back().path_size);
      c.open.pop_back();
    }
    if (c.open.empty()) return 0;
  }
}

}  // namespace gyrorig::io::detail
