// scene.yaml's numbers read as numbers under YAML 1.1 too (issue 9): PyYAML read 2e-04 as a
// string, since YAML 1.1 floats need a '.' (and a signed exponent). Every scalar of the
// resolved scene that YAML 1.2 reads as a number must match YAML 1.1's int or float pattern
// and read back as the same double.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "gyrorig/scene/scene.hpp"

namespace gyrorig::scene {
namespace {

// YAML 1.2 core schema's int and float (what yaml-cpp and the scene reader take as numbers).
const std::regex kYaml12Number(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
// YAML 1.1's float and decimal int (yaml.org/type/float.html, int.html).
const std::regex kYaml11Float(R"([-+]?([0-9][0-9_]*)?\.[0-9.]*([eE][-+][0-9]+)?)");
const std::regex kYaml11Int(R"([-+]?(0|[1-9][0-9_]*))");

void check_numbers(const YAML::Node& n, const std::string& path, int& numbers) {
  if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it) {
      check_numbers(it->second, path + "." + it->first.Scalar(), numbers);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) check_numbers(n[i], path, numbers);
  } else if (n.IsScalar() && std::regex_match(n.Scalar(), kYaml12Number)) {
    ++numbers;
    const std::string& s = n.Scalar();
    EXPECT_TRUE(std::regex_match(s, kYaml11Float) || std::regex_match(s, kYaml11Int))
        << path << ": '" << s << "' is a string to a YAML 1.1 reader";
  }
}

TEST(Yaml11Numbers, EveryNumberOfTheResolvedSceneIsAYaml11Number) {
  for (const auto& e : std::filesystem::directory_iterator(GYRORIG_SCENES_DIR)) {
    if (e.path().extension() != ".yaml") continue;
    const Scene s = load_scene(e.path().string());
    int numbers = 0;
    check_numbers(YAML::Load(s.resolved_yaml), "", numbers);
    EXPECT_GT(numbers, 100) << e.path();  // the check ran over the scene's numbers
    // The exponent forms it is about are there, and are written 2.0e-04 (the rate table has
    // no pivot: its integrator accuracy is one).
    if (s.table) {
      EXPECT_NE(s.resolved_yaml.find("integrator_accuracy: 1.0e-08"), std::string::npos);
      continue;
    }
    EXPECT_NE(s.resolved_yaml.find("air_drag_Nms2_per_rad2: 2.0e-04"), std::string::npos);
    EXPECT_EQ(s.rig.pivot.air_drag_Nms2_per_rad2, 2e-4);
  }
}

TEST(Yaml11Numbers, TheRewrittenExponentsReadBackExactly) {
  // Values whose shortest form is an exponent (to_chars: 1e-300, 5e-324, 1.25e-50, 7e-05),
  // through scene.yaml and back.
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("gyrorig_yaml11_" + std::to_string(::getpid()) + ".yaml"))
                               .string();
  for (const char* v : {"1e-300", "5e-324", "1.25e-50", "7e-05"}) {
    const Scene first =
        load_scene(default_scene_path(), {std::string("rig.pivot.air_drag_Nms2_per_rad2=") + v});
    std::ofstream(path) << first.resolved_yaml;
    const Scene again = load_scene(path);
    EXPECT_EQ(again.rig.pivot.air_drag_Nms2_per_rad2, std::strtod(v, nullptr)) << v;
    EXPECT_EQ(again.resolved_yaml, first.resolved_yaml) << v;
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace gyrorig::scene
