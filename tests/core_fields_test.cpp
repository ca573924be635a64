// core/fields.hpp: ranges, field info, and one visit_fields serving a reading and a writing
// visitor (const and not).
#include "gyrorig/core/fields.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <string>

namespace gyrorig::core {
namespace {

struct Toy {
  double length_m = 0.5;
  int count = 3;
  std::string name = "toy";
};

template <class V, class S, if_is<S, Toy> = 0>
void visit_fields(V& v, S& t) {
  v.field("length_m", t.length_m, {"m", "a length", Range::positive()});
  v.field("count", t.count, FieldInfo("–", "how many", Range::between(1, 9)).set(kRequired));
  v.field("name", t.name, FieldInfo("–", "its name").one_of({"toy", "game"}));
}

// Sets every number from a map, as a reader would.
struct Setter {
  std::map<std::string, double> values;
  void field(const char* key, double& v, const FieldInfo&) { v = values.at(key); }
  void field(const char* key, int& v, const FieldInfo&) { v = static_cast<int>(values.at(key)); }
  void field(const char*, std::string&, const FieldInfo&) {}
};

// Records what a writer sees, from a const struct.
struct Recorder {
  std::string keys;
  std::string units;
  unsigned required = 0;
  template <class T>
  void field(const char* key, const T&, const FieldInfo& info) {
    keys += std::string(key) + " ";
    units += std::string(info.unit) + " ";
    if (info.has(kRequired)) ++required;
  }
};

TEST(Fields, RangesContainWhatTheySay) {
  EXPECT_FALSE(Range::positive().contains(0.0));
  EXPECT_TRUE(Range::positive().contains(1e-300));
  EXPECT_TRUE(Range::non_negative().contains(0.0));
  EXPECT_FALSE(Range::non_negative().contains(-1e-300));
  EXPECT_TRUE(Range::between(-1.0, 1.0).contains(1.0));
  EXPECT_FALSE(Range::between(-1.0, 1.0).contains(1.0 + 1e-15));
  EXPECT_FALSE(Range::above(0.0, 30.0).contains(0.0));
  EXPECT_TRUE(Range::above(0.0, 30.0).contains(30.0));
  EXPECT_FALSE(Range::above(0.0, 30.0).contains(30.5));
  EXPECT_TRUE(Range::any().unbounded());
  EXPECT_TRUE(Range::any().contains(-1e308));
  EXPECT_FALSE(Range::between(0.0, 1.0).contains(std::nan("")));
  EXPECT_TRUE(Range::positive().bounded_below());
  EXPECT_FALSE(Range::positive().bounded_above());
}

TEST(Fields, InfoSettersChain) {
  const FieldInfo info = FieldInfo("V", "a rail", Range::between(-10.0, 10.0))
                             .set(kOffAtInfinity)
                             .set_if(false, kRequired)
                             .and_also("< high")
                             .shown_default("supply − 0.05")
                             .unused_if(true, "shape 'brick'")
                             .defaults_to(3.3)
                             .axis_map(1);
  EXPECT_EQ(info.unit, "V");
  EXPECT_EQ(info.doc, "a rail");
  EXPECT_TRUE(info.has(kOffAtInfinity));
  EXPECT_FALSE(info.has(kRequired));
  EXPECT_EQ(info.also, "< high");
  EXPECT_EQ(info.default_text, "supply − 0.05");
  EXPECT_EQ(info.unused_by, "shape 'brick'");
  EXPECT_EQ(info.reader_default.value_or(0.0), 3.3);
  EXPECT_EQ(info.axis_map_without, 1);
  EXPECT_EQ(FieldInfo().unit, "–");
  EXPECT_TRUE(FieldInfo().unused_if(false, "x").unused_by.empty());
}

TEST(Fields, OneListServesReadersAndConstWriters) {
  Toy toy;
  Setter setter{{{"length_m", 2.0}, {"count", 7.0}}};
  visit_fields(setter, toy);
  EXPECT_EQ(toy.length_m, 2.0);
  EXPECT_EQ(toy.count, 7);

  const Toy& view = toy;
  Recorder recorder;
  visit_fields(recorder, view);
  EXPECT_EQ(recorder.keys, "length_m count name ");
  EXPECT_EQ(recorder.units, "m – – ");
  EXPECT_EQ(recorder.required, 1u);
}

TEST(Fields, AxisLettersAreTheScenesKeys) {
  EXPECT_STREQ(kAxisLetters[0], "x");
  EXPECT_STREQ(kAxisLetters[2], "z");
}

}  // namespace
}  // namespace gyrorig::core
