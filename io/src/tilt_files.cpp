#include "gyrorig/io/tilt_files.hpp"

#include <cmath>

#include "gyrorig/core/error.hpp"
#include "gyrorig/io/csv.hpp"
#include "gyrorig/io/formats.hpp"
#include "gyrorig/io/input_domains.hpp"
#include "json_write.hpp"

namespace gyrorig::io {

namespace fs = std::filesystem;
using core::InputError;
using core::Where;
using detail::append_number;
using detail::non_finite_sample;

namespace {

// "+x" from a face's nominal gravity (exactly one component +-1, the others 0), else "".
std::string face_name(const std::array<double, 3>& g) {
  std::string name;
  int nonzero = 0;
  for (int i = 0; i < 3; ++i) {
    if (g[static_cast<std::size_t>(i)] == 0.0) continue;
    ++nonzero;
    if (std::abs(g[static_cast<std::size_t>(i)]) != 1.0) return "";
    name = g[static_cast<std::size_t>(i)] > 0.0 ? "+" : "-";
    name.push_back("xyz"[i]);
  }
  return nonzero == 1 ? name : "";
}

}  // namespace

std::string accel_six_position_csv(const sensors::AccelStatic& a) {
  std::string out = "face,gravity_x_g,gravity_y_g,gravity_z_g,samples";
  for (const auto& c : a.axes)
    out.append(",").append(c.name).append("_V,").append(c.name).append("_std_V");
  out += '\n';
  for (std::size_t r = 0; r < a.six_position.size(); ++r) {
    const auto& row = a.six_position[r];
    out += std::to_string(r + 1);
    const int axis = row.position[1] - 'x';
    for (int i = 0; i < 3; ++i) out += i == axis ? (row.position[0] == '+' ? ",1" : ",-1") : ",0";
    out += ',';
    out += std::to_string(a.six_position_samples);
    for (std::size_t c = 0; c < a.axes.size(); ++c) {
      for (const auto& [suffix, v] :
           {std::pair<const char*, double>{"_V", row.V[c]}, {"_std_V", row.std_V[c]}}) {
        if (!std::isfinite(v))
          non_finite_sample(kAccelSixPositionCsv, a.axes[c].name + suffix, r, v);
        out += ',';
        append_number(out, v);
      }
    }
    out += '\n';
  }
  return out;
}

calib::SixPositionTable read_accel_six_position_csv(const fs::path& file) {
  const CsvColumns probe = read_csv(file, {});
  std::vector<ColumnRequest> req{{"face", "number the faces 1..6"},
                                 {"gravity_x_g", "give each face's gravity along the board"},
                                 {"gravity_y_g", "give each face's gravity along the board"},
                                 {"gravity_z_g", "give each face's gravity along the board"},
                                 {"samples", "give the samples averaged on each face", true}};
  calib::SixPositionTable t;
  t.where = file.string();
  for (const auto& h : probe.header) {
    const std::string suffix = "_std_V";
    if (h.size() > 2 && h.compare(h.size() - 2, 2, "_V") == 0 &&
        !(h.size() > suffix.size() &&
          h.compare(h.size() - suffix.size(), suffix.size(), suffix) == 0)) {
      t.columns.push_back(h);
      req.push_back({h, ""});
      req.push_back({h.substr(0, h.size() - 2) + suffix, "give each face's standard deviation"});
    }
  }
  if (t.columns.empty()) {
    throw InputError(Where{file.string(), 1, ""}, "no accelerometer column (<channel>_V)");
  }
  const CsvColumns csv = read_csv(file, req);
  for (Eigen::Index i = 0; i < csv.columns[0].size(); ++i) {
    const int line = static_cast<int>(csv.line[static_cast<std::size_t>(i)]);
    const auto value = [&](std::size_t col, const Domain& d) {
      const double v = csv.columns[col](i);
      if (const std::string why = domain_problem(v, d); !why.empty()) {
        throw InputError(Where{file.string(), line, req[col].name}, why);
      }
      return v;
    };
    const std::array<double, 3> g{value(1, domain::kUnitG), value(2, domain::kUnitG),
                                  value(3, domain::kUnitG)};
    const std::string name = face_name(g);
    if (name.empty()) {
      throw InputError(Where{file.string(), line, "gravity_x_g"},
                       "a face has gravity +1 or -1 along one board axis and 0 along the others");
    }
    for (std::size_t k = 0; k < t.position.size(); ++k) {
      if (t.position[k] == name) {
        throw InputError(Where{file.string(), line, "gravity_x_g"},
                         "face " + name + " is also line " + std::to_string(t.line[k]));
      }
    }
    t.position.push_back(name);
    t.line.push_back(line);
    t.samples.push_back(static_cast<int>(value(4, domain::kFaceSamples)));
    std::vector<double> v, s;
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      v.push_back(value(5 + 2 * c, domain::kLoggerVoltageV));
      s.push_back(value(6 + 2 * c, domain::kPotStdV));
    }
    t.V.push_back(v);
    t.std_V.push_back(s);
  }
  return t;
}

calib::SixPositionTable six_position_table(const sensors::AccelStatic& a) {
  calib::SixPositionTable t;
  t.where = kAccelSixPositionCsv;
  for (const auto& c : a.axes) t.columns.push_back(c.name + "_V");
  for (std::size_t r = 0; r < a.six_position.size(); ++r) {
    t.position.push_back(a.six_position[r].position);
    t.samples.push_back(a.six_position_samples);
    t.V.push_back(a.six_position[r].V);
    t.std_V.push_back(a.six_position[r].std_V);
    t.line.push_back(static_cast<int>(r) + 2);
  }
  return t;
}

calib::AccelHolds accel_holds(const sensors::AccelStatic& a) {
  calib::AccelHolds h;
  for (std::size_t k = 0; k < 2; ++k) {
    h.columns[k] = a.tilt_axes[k].name + "_V";
  }
  h.V = a.hold_V;
  h.std_V = a.hold_std_V;
  for (std::size_t r = 0; r < a.hold_V.size(); ++r) h.line.push_back(static_cast<int>(r) + 2);
  h.where = kPotStaticCsv;
  return h;
}

}  // namespace gyrorig::io
