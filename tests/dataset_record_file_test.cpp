// Records as bytes and record files: exact round trips, chunks that HDF5's own filters read
// back (libdeflate's zlib streams, an edge chunk padded), a journal torn by a kill continued
// after its last whole frame, and damaged or hostile bytes refused without allocating what
// they claim.
#include <H5Cpp.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "gyrorig/core/error.hpp"
#include "gyrorig/dataset/hdf5_writer.hpp"
#include "gyrorig/dataset/record_file.hpp"
#include "support/run_gyrorig.hpp"

namespace gyrorig::testing {
namespace {

namespace fs = std::filesystem;
using dataset::Column;
using dataset::TrialRecord;

// A record of `n` samples with values no codec would guess: a sine with noise-like digits.
TrialRecord synthetic_record(std::size_t id, std::size_t n) {
  TrialRecord r;
  r.id = id;
  r.split = "val";
  r.drawn = {"0.25", "bob"};
  Column t{"t_s", "s", {}, {}, {}}, v{"gyro_V", "V", {}, {}, {}};
  for (std::size_t k = 0; k < n; ++k) {
    t.values.push_back(0.005 * static_cast<double>(k));
    v.values.push_back(std::sin(0.37 * static_cast<double>(k)) * 1.2345678901 + 1.5);
  }
  r.recording = {t, dataset::nanoseconds_column(t, "test"), v};
  r.truth = {t};
  r.labels = {{"as_built/omega_n_rad_s", "rad/s", 4.75}, {"drawn/x", "1", -0.0}};
  r.truth_json = "{\"a\": 1}\n";
  r.key_labels = {1.0, std::nan("")};
  return r;
}

void expect_same(const TrialRecord& a, const TrialRecord& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.split, b.split);
  EXPECT_EQ(a.drawn, b.drawn);
  ASSERT_EQ(a.recording.size(), b.recording.size());
  for (std::size_t c = 0; c < a.recording.size(); ++c) {
    EXPECT_EQ(a.recording[c].name, b.recording[c].name);
    EXPECT_EQ(a.recording[c].values, b.recording[c].values) << a.recording[c].name;
    EXPECT_EQ(a.recording[c].ints, b.recording[c].ints) << a.recording[c].name;
  }
  ASSERT_EQ(a.labels.size(), b.labels.size());
  EXPECT_TRUE(std::signbit(b.labels[1].value));  // -0 stays -0: the bytes, not the text
  EXPECT_EQ(a.truth_json, b.truth_json);
  EXPECT_TRUE(std::isnan(b.key_labels[1]));
}

TEST(DatasetRecord, BytesRoundTripExactlyWithAndWithoutChunks) {
  for (const bool compress : {false, true}) {
    TrialRecord r = synthetic_record(7, 150000);
    if (compress) dataset::compress_record(r);
    const std::string bytes = dataset::serialize_record(r);
    if (compress) {
      EXPECT_LT(bytes.size(), 150000u * 8u * 4u / 2u);  // compressed: under half
    }
    expect_same(r, dataset::deserialize_record(bytes, "test"));
  }
}

TEST(DatasetRecord, DamagedOrHostileBytesAreRefused) {
  const std::string bytes = dataset::serialize_record(synthetic_record(1, 100));
  for (std::size_t cut : {std::size_t{0}, std::size_t{5}, bytes.size() / 2, bytes.size() - 1}) {
    EXPECT_THROW(dataset::deserialize_record(std::string_view(bytes).substr(0, cut), "t"),
                 std::runtime_error)
        << cut;
  }
  EXPECT_THROW(dataset::deserialize_record(bytes + "x", "t"), std::runtime_error);
  // The drawn count (after id and three strings) claiming 2^60 entries: refused, not allocated.
  std::string hostile = bytes;
  const std::size_t at = 8 + (8 + 3) + (8 + 2) + 8;
  const std::uint64_t huge = std::uint64_t{1} << 60;
  hostile.replace(at, 8, reinterpret_cast<const char*>(&huge), 8);
  EXPECT_THROW(dataset::deserialize_record(hostile, "t"), std::runtime_error);
}

TEST(DatasetRecord, HdfFiveReadsTheWorkersChunksWithItsOwnFilters) {
  TempDir dir("dataset_chunks");
  const fs::path spec_file = dir.path() / "s.yaml";
  write_text(spec_file, "dataset: {name: chunks}\nbase: " GYRORIG_TEST_DATA_DIR
                        "/../../scenes/paper_idg300.yaml\ntrials: 1\n");
  const auto spec = dataset::read_dataset_spec(spec_file.string());
  TrialRecord r = synthetic_record(0, 150000);  // three chunks, the last one padded
  dataset::compress_record(r);
  ASSERT_EQ(r.recording[2].chunks.size(), 3u);
  {
    dataset::Hdf5Writer w(dir.path() / "c.h5", spec);
    w.add(r);
    w.finish();
  }
  H5::H5File f((dir.path() / "c.h5").string(), H5F_ACC_RDONLY);
  const H5::DataSet d = f.openDataSet("trials/000000/recording/gyro_V");
  std::vector<double> got(150000);
  d.read(got.data(), H5::PredType::NATIVE_DOUBLE);
  EXPECT_EQ(got, r.recording[2].values);
  std::vector<std::int64_t> ns(150000);
  f.openDataSet("trials/000000/recording/t_ns").read(ns.data(), H5::PredType::NATIVE_INT64);
  EXPECT_EQ(ns, r.recording[1].ints);
}

dataset::RecordFileHeader header_of(std::size_t trials) {
  dataset::RecordFileHeader h;
  h.dataset_sha256 = "abc";
  h.spec_file = "/x/spec.yaml";
  h.trials = trials;
  return h;
}

TEST(DatasetRecordFile, ATornLastFrameIsDroppedAndTheFileContinuesAfterTheLastWholeOne) {
  TempDir dir("dataset_journal");
  const fs::path p = dir.path() / "j.records";
  {
    dataset::RecordFileWriter w(p, header_of(5));
    for (std::size_t id : {3u, 0u, 4u})
      w.append(id, id == 4, dataset::serialize_record(synthetic_record(id, 500)));
  }
  const auto whole = dataset::scan_record_file(p);
  ASSERT_TRUE(whole);
  ASSERT_EQ(whole->records.size(), 3u);
  EXPECT_TRUE(whole->records.at(4).failed);
  expect_same(synthetic_record(0, 500), dataset::read_record(*whole, 0));
  // Killed while writing trial 4's frame: 100 bytes of it missing.
  fs::resize_file(p, fs::file_size(p) - 100);
  const auto torn = dataset::scan_record_file(p);
  ASSERT_EQ(torn->records.size(), 2u);
  EXPECT_EQ(torn->records.count(4), 0u);
  {
    dataset::RecordFileWriter w(*torn);
    w.append(1, false, dataset::serialize_record(synthetic_record(1, 500)));
  }
  const auto continued = dataset::scan_record_file(p);
  ASSERT_EQ(continued->records.size(), 3u);
  expect_same(synthetic_record(1, 500), dataset::read_record(*continued, 1));
  expect_same(synthetic_record(3, 500), dataset::read_record(*continued, 3));
  EXPECT_FALSE(dataset::scan_record_file(dir.path() / "none"));
}

TEST(DatasetRecordFile, AChangedByteDuplicateOrForeignTrialIsAnError) {
  TempDir dir("dataset_journal_bad");
  const fs::path p = dir.path() / "j.records";
  dataset::RecordLocation at;
  {
    dataset::RecordFileWriter w(p, header_of(2));
    at = w.append(1, false, dataset::serialize_record(synthetic_record(1, 500)));
  }
  {
    std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(at.offset + at.size / 2));
    f.put('\x5a');
  }
  EXPECT_THROW(dataset::read_record(*dataset::scan_record_file(p), 1), std::runtime_error);
  {
    dataset::RecordFileWriter w(p, header_of(2));
    w.append(1, false, "x");
    w.append(1, false, "y");
  }
  EXPECT_THROW(dataset::scan_record_file(p), core::InputError);
  {
    dataset::RecordFileWriter w(p, header_of(2));
    w.append(2, false, "x");  // trial 2 of a 2-trial dataset
  }
  EXPECT_THROW(dataset::scan_record_file(p), core::InputError);
  write_text(p, "{\"format\": \"something else\"}\n");
  EXPECT_THROW(dataset::scan_record_file(p), core::InputError);
}

}  // namespace
}  // namespace gyrorig::testing
