// docs/datasets.md's Python snippet, extracted from the document and run with Debian's
// /usr/bin/python3 (python3-h5py, python3-pandas: scripts/setup.sh) on the small dataset.
#include <gtest/gtest.h>

#include "dataset_fixture.hpp"

namespace gyrorig::testing {
namespace {

std::string python_snippet() {
  const std::string doc = read_text(GYRORIG_TEST_DATA_DIR "/../../docs/datasets.md");
  const auto marker = doc.find("<!-- python-snippet:");
  const auto begin = doc.find("```python\n", marker);
  const auto end = doc.find("```", begin + 10);
  if (marker == std::string::npos || begin == std::string::npos || end == std::string::npos) {
    return "";
  }
  return doc.substr(begin + 10, end - begin - 10);
}

TEST(DatasetPython, TheDocsSnippetReadsATrialAndTheIndex) {
  const auto& d = small_dataset();
  ASSERT_EQ(d.run_one.status, 0) << d.run_one.err;
  std::string code = python_snippet();
  ASSERT_FALSE(code.empty()) << "no python snippet in docs/datasets.md";
  const std::string placeholder = "ds/dataset.h5";
  const auto at = code.find(placeholder);
  ASSERT_NE(at, std::string::npos);
  code.replace(at, placeholder.size(), (d.one / "dataset.h5").string());
  TempDir dir("dataset_python");
  write_text(dir.path() / "snippet.py", code);
  const std::string out_file = (dir.path() / "out.txt").string();
  const int status = std::system(
      ("/usr/bin/python3 " + (dir.path() / "snippet.py").string() + " > " + out_file + " 2>&1")
          .c_str());
  const std::string out = read_text(out_file);
  ASSERT_EQ(status, 0) << out;
  // The train rows of the index, and the first trial's recording: its length, the first time
  // stamps (0 and one logger period, 5 ms at 200 Hz) and the unit of the label.
  EXPECT_NE(out.find("train"), std::string::npos) << out;
  EXPECT_NE(out.find(" 5000000 10000000]"), std::string::npos) << out;
  EXPECT_NE(out.find("V/(deg/s)"), std::string::npos) << out;
}

}  // namespace
}  // namespace gyrorig::testing
