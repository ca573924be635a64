// dataset.h5 read back through the HDF5 API, against files made independently: the same
// trial run alone by `gyrorig simulate` (recording.csv, truth.csv, truth.json), and the
// thread count changing nothing.
#include <H5Cpp.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "dataset_fixture.hpp"
#include "gyrorig/dataset/hdf5_writer.hpp"
#include "gyrorig/dataset/trials.hpp"

namespace gyrorig::testing {
namespace {

std::vector<double> read_doubles(const H5::Group& g, const std::string& name) {
  const H5::DataSet d = g.openDataSet(name);
  // A scalar (rank 0) holds one point.
  std::vector<double> v(static_cast<std::size_t>(d.getSpace().getSimpleExtentNpoints()));
  d.read(v.data(), H5::PredType::NATIVE_DOUBLE);
  return v;
}

std::string read_text_of(const H5::DataSet& d) {
  const H5::StrType t = d.getStrType();
  std::string s(t.getSize(), '\0');
  d.read(s.data(), t);
  return s;
}

// The trial's labels table {path, unit, value} as path -> (unit, value).
std::map<std::string, std::pair<std::string, double>> read_labels(const H5::Group& trial) {
  const H5::DataSet d = trial.openDataSet("labels");
  const H5::CompType file_type = d.getCompType();
  if (file_type.getNmembers() != 3) throw std::runtime_error("labels: not {path, unit, value}");
  constexpr std::size_t kW = 256;
  struct Row {
    char path[kW], unit[kW];
    double value;
  };
  H5::CompType mem(sizeof(Row));
  mem.insertMember("path", HOFFSET(Row, path), H5::StrType(H5::PredType::C_S1, kW));
  mem.insertMember("unit", HOFFSET(Row, unit), H5::StrType(H5::PredType::C_S1, kW));
  mem.insertMember("value", HOFFSET(Row, value), H5::PredType::NATIVE_DOUBLE);
  std::vector<Row> rows(static_cast<std::size_t>(d.getSpace().getSimpleExtentNpoints()));
  d.read(rows.data(), mem);
  std::map<std::string, std::pair<std::string, double>> out;
  for (const auto& r : rows) {
    if (!out.emplace(r.path, std::make_pair(std::string(r.unit), r.value)).second)
      throw std::runtime_error(std::string("label twice: ") + r.path);
  }
  return out;
}

std::string unit_of(const H5::DataSet& d) {
  const H5::Attribute a = d.openAttribute("unit");
  std::string s(a.getStrType().getSize(), '\0');
  a.read(a.getStrType(), s.data());
  return s;
}

// Every column of a CSV file with a header, by name.
std::map<std::string, std::vector<double>> read_csv(const std::filesystem::path& p) {
  std::istringstream in(read_text(p));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::istringstream h(line); std::getline(h, line, ',');) names.push_back(line);
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell;
    for (std::size_t c = 0; std::getline(row, cell, ','); ++c)
      cols[names[c]].push_back(std::stod(cell));
  }
  return cols;
}

TEST(DatasetHdf5, TheSameSpecGivesTheSameBytesOnOneAndTwoThreads) {
  const auto& d = small_dataset();
  ASSERT_EQ(d.run_one.status, 0) << d.run_one.err;
  ASSERT_EQ(d.run_two.status, 0) << d.run_two.err;
  const std::string a = read_text(d.one / "dataset.h5"), b = read_text(d.two / "dataset.h5");
  ASSERT_GT(a.size(), 100000u);
  EXPECT_TRUE(a == b) << "dataset.h5 differs between --threads 1 and --threads 2";
}

TEST(DatasetHdf5, EveryDatasetCarriesAUnitAndTimesAreStrictlyIncreasingNanoseconds) {
  const auto& d = small_dataset();
  H5::H5File f((d.one / "dataset.h5").string(), H5F_ACC_RDONLY);
  // Every dataset but the /index table (whose columns carry units in their names) and the
  // labels tables (a unit per row) has a unit.
  struct Counts {
    std::size_t datasets = 0;
    std::vector<std::string> without_unit;
  } counts;
  H5Ovisit2(
      f.getId(), H5_INDEX_NAME, H5_ITER_INC,
      [](hid_t root, const char* name, const H5O_info_t* info, void* data) -> herr_t {
        auto* c = static_cast<Counts*>(data);
        const std::string n = name;
        if (info->type != H5O_TYPE_DATASET || n == "index") return 0;
        if (n.size() > 7 && n.compare(n.size() - 7, 7, "/labels") == 0) return 0;
        ++c->datasets;
        const hid_t set = H5Dopen2(root, name, H5P_DEFAULT);
        if (H5Aexists(set, "unit") <= 0) c->without_unit.push_back(name);
        H5Dclose(set);
        return 0;
      },
      &counts, H5O_INFO_BASIC);
  EXPECT_EQ(counts.without_unit, std::vector<std::string>{});
  const std::size_t datasets = counts.datasets;
  EXPECT_EQ(datasets, 3u * (8u + 11u + 1u));  // recording, truth, truth_json per trial
  for (const char* id : {"000000", "000001", "000002"}) {
    const H5::Group t = f.openGroup(std::string("trials/") + id);
    for (const char* part : {"recording", "truth"}) {
      const H5::Group g = t.openGroup(part);
      const auto t_s = read_doubles(g, "t_s");
      const H5::DataSet ns_set = g.openDataSet("t_ns");
      std::vector<std::int64_t> ns(t_s.size());
      ns_set.read(ns.data(), H5::PredType::NATIVE_INT64);
      EXPECT_EQ(unit_of(ns_set), "ns");
      EXPECT_EQ(unit_of(g.openDataSet("t_s")), "s");
      for (std::size_t k = 0; k < ns.size(); ++k) {
        ASSERT_EQ(ns[k], std::llround(t_s[k] * 1e9)) << part << " sample " << k;
        if (k > 0) {
          ASSERT_GT(ns[k], ns[k - 1]);
        }
      }
      for (hsize_t i = 0; i < g.getNumObjs(); ++i) {
        EXPECT_FALSE(unit_of(g.openDataSet(g.getObjnameByIdx(i))).empty());
      }
    }
    const auto labels = read_labels(t);
    EXPECT_GT(labels.size(), 300u);  // hundreds: as_built, drawn, calibration, noise
    const std::string noise = "noise/idg300_gyro_y/";
    const double n_dps = labels.at(noise + "noise_density_dps_per_rtHz").second;
    EXPECT_EQ(labels.at(noise + "noise_density_dps_per_rtHz").first, "deg/s/sqrt(Hz)");
    EXPECT_DOUBLE_EQ(labels.at(noise + "gyroscope_noise_density").second, n_dps * M_PI / 180.0);
    EXPECT_EQ(labels.at(noise + "gyroscope_noise_density").first, "rad/s/sqrt(Hz)");
    for (const auto& [path, label] : labels) EXPECT_FALSE(label.first.empty()) << path;
  }
}

TEST(DatasetHdf5, ATrialEqualsTheSameCaseRunAloneWithSimulate) {
  const auto& d = small_dataset();
  const dataset::DatasetSpec spec = dataset::read_dataset_spec(d.spec.string());
  const std::size_t id = 1;
  const dataset::TrialDraw draw = dataset::draw_trial(spec, id);
  std::string sets;
  for (const auto& o : draw.overrides) sets += " --set " + o;
  TempDir alone("dataset_alone");
  const auto r = run_gyrorig("simulate " + spec.base + sets + " --out " + alone.str());
  ASSERT_EQ(r.status, 0) << r.err;
  H5::H5File f((d.one / "dataset.h5").string(), H5F_ACC_RDONLY);
  const H5::Group t = f.openGroup("trials/" + dataset::trial_group_name(id));
  EXPECT_EQ(read_text_of(t.openDataSet("truth_json")), read_text(alone.path() / "truth.json"));
  const auto recording = read_csv(alone.path() / "recording.csv");
  ASSERT_EQ(recording.size(), 7u);
  // Compressed on a worker (libdeflate) and read back through HDF5's own filters (zlib).
  EXPECT_EQ(t.openDataSet("recording/pot_V").getCreatePlist().getNfilters(), 2);
  for (const auto& [name, values] : recording) {
    EXPECT_EQ(read_doubles(t.openGroup("recording"), name), values) << name;
  }
  // truth.csv holds 10 significant digits; the dataset the doubles themselves.
  for (const auto& [name, values] : read_csv(alone.path() / "truth.csv")) {
    const auto got = read_doubles(t.openGroup("truth"), name);
    ASSERT_EQ(got.size(), values.size()) << name;
    for (std::size_t k = 0; k < got.size(); ++k) {
      ASSERT_NEAR(got[k], values[k], 1e-9 * std::abs(values[k]) + 1e-12) << name << " " << k;
    }
  }
  // The drawn sensitivity is the as-built one truth.json states; a vector is one label each.
  const auto labels = read_labels(t);
  const auto drawn = labels.at("drawn/sensors.board.gyro.axes.y.scale_V_per_dps");
  EXPECT_EQ(drawn.first, "V/(deg/s)");
  EXPECT_EQ(labels.at("as_built/sensors/idg300_gyro_y/scale_V_per_dps").second, drawn.second);
  EXPECT_EQ(labels.at("as_built/sensors/idg300_gyro_y/misalignment_deg/2").first, "deg");
  EXPECT_EQ(labels.count("as_built/sensors/idg300_gyro_y/misalignment_deg/3"), 0u);
}

}  // namespace
}  // namespace gyrorig::testing
