// Frames in a dataset (include: [frames]): each trial's frames are, pixel for pixel, what
// `gyrorig render` draws for the same case at the same times; their truth columns are
// render's frames_truth.csv; the CSV layout holds the same frames as PNG; and the file does
// not depend on the thread count.
#include <H5Cpp.h>
#include <gtest/gtest.h>

#include <sstream>

#include "dataset_fixture.hpp"
#include "gyrorig/dataset/trials.hpp"
#include "gyrorig/renders_gl/png.hpp"

namespace gyrorig::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kW = 160, kH = 120, kFrames = 4;

const SmallDataset& frames_dataset() {
  static SmallDataset d;
  // 0.1 s apart from 0.5 s before release: the last frames are of the swing.
  static const bool made =
      (make_datasets(d, "dataset: {name: frames}\nbase: " GYRORIG_TEST_DATA_DIR
                        "/../../scenes/paper_idg300.yaml\ntrials: 2\nseed: 8\nparams:\n"
                        "  trial.release_deg: {uniform: [-40, -20]}\n"
                        "  trial.stop_amplitude_deg: [4]\n"
                        "  camera.width_px: [" +
                            std::to_string(kW) + "]\n  camera.height_px: [" + std::to_string(kH) +
                            "]\ninclude: [recording, frames]\nframes: {count: " +
                            std::to_string(kFrames) + ", fps: 10}\n"),
       true);
  (void)made;
  return d;
}

std::vector<double> read_doubles(const H5::Group& g, const std::string& name) {
  const H5::DataSet d = g.openDataSet(name);
  std::vector<double> v(static_cast<std::size_t>(d.getSpace().getSimpleExtentNpoints()));
  d.read(v.data(), H5::PredType::NATIVE_DOUBLE);
  return v;
}

// A CSV column by name.
std::vector<double> csv_column(const fs::path& p, const std::string& name) {
  std::istringstream in(read_text(p));
  std::string line, cell;
  std::getline(in, line);
  std::size_t at = 0, c = 0;
  for (std::istringstream h(line); std::getline(h, cell, ','); ++c)
    if (cell == name) at = c;
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    for (std::size_t k = 0; std::getline(row, cell, ','); ++k)
      if (k == at) out.push_back(std::stod(cell));
  }
  return out;
}

TEST(DatasetFrames, EachFrameIsWhatRenderDrawsForTheSameCaseAtTheSameTime) {
  const auto& d = frames_dataset();
  ASSERT_EQ(d.run_one.status, 0) << d.run_one.err;
  const auto spec = dataset::read_dataset_spec(d.spec.string());
  const std::size_t id = 1;
  H5::H5File f((d.one / "dataset.h5").string(), H5F_ACC_RDONLY);
  const H5::Group g = f.openGroup("trials/000001/frames");
  const H5::DataSet rgb = g.openDataSet("rgb");
  hsize_t dims[4] = {0, 0, 0, 0};
  ASSERT_EQ(rgb.getSpace().getSimpleExtentDims(dims), 4);
  EXPECT_EQ(dims[0], hsize_t{kFrames});
  EXPECT_EQ(dims[1], hsize_t{kH});
  EXPECT_EQ(dims[2], hsize_t{kW});
  EXPECT_EQ(dims[3], 3u);
  std::vector<std::uint8_t> pixels(kFrames * kW * kH * 3);
  rgb.read(pixels.data(), H5::PredType::NATIVE_UINT8);
  const auto t = read_doubles(g, "t_s");
  ASSERT_EQ(t.size(), std::size_t{kFrames});
  std::string sets;
  for (const auto& o : dataset::draw_trial(spec, id).overrides) sets += " --set " + o;
  TempDir alone("dataset_frames_render");
  const auto r = run_gyrorig("render " + spec.base + sets + " --start " + std::to_string(t[0]) +
                             " --fps 10 --duration 0.4 --out " + alone.str());
  ASSERT_EQ(r.status, 0) << r.err;
  for (int k = 0; k < kFrames; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", k);
    const renders::RgbImage want = renders::read_png(alone.path() / "frames" / name);
    ASSERT_EQ(want.width, kW);
    const std::vector<std::uint8_t> got(pixels.begin() + k * kW * kH * 3,
                                        pixels.begin() + (k + 1) * kW * kH * 3);
    EXPECT_TRUE(got == want.rgb) << "frame " << k;
    // The CSV layout's PNG is the same frame.
    const auto csv = renders::read_png(d.one / "csv/trials/000001/frames" / name);
    EXPECT_TRUE(csv.rgb == want.rgb) << "csv frame " << k;
  }
  // The truth per frame is render's frames_truth.csv, which has 9 significant digits of the
  // angle and 4 decimals of a pixel.
  const auto truth = alone.path() / "frames_truth.csv";
  for (const auto& [name, tolerance] :
       {std::pair{"theta_deg", 1e-6}, std::pair{"omega_dps", 1e-5},
        std::pair{"arm_marker_x_px", 5.1e-5}, std::pair{"pivot_marker_y_px", 5.1e-5}}) {
    const auto a = read_doubles(g, name);
    const auto b = csv_column(truth, name);
    ASSERT_EQ(a.size(), b.size()) << name;
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k], b[k], tolerance) << name << k;
  }
  EXPECT_TRUE(read_text(d.one / "csv/trials/000001/frames/camera.json") ==
              read_text(alone.path() / "camera.json"));
}

TEST(DatasetFrames, TheFileWithFramesDoesNotDependOnTheThreadCount) {
  const auto& d = frames_dataset();
  ASSERT_EQ(d.run_one.status, 0) << d.run_one.err;
  ASSERT_EQ(d.run_two.status, 0) << d.run_two.err;
  EXPECT_TRUE(read_text(d.one / "dataset.h5") == read_text(d.two / "dataset.h5"));
}

}  // namespace
}  // namespace gyrorig::testing
