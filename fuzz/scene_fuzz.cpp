// The scene loader (scenes/): the input is a scene file plus `--set` overrides. A line that
// starts with "@set " is taken out of the YAML and given as the override after it, so one
// input mutates both the file and the command line.
#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "gyrorig/scene/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gyrorig;
  constexpr std::string_view kSet = "@set ";
  std::string yaml;
  std::vector<std::string> overrides;
  for (const std::string_view line : fuzz::lines_of(fuzz::as_text(data, size))) {
    if (line.substr(0, kSet.size()) == kSet) {
      overrides.emplace_back(line.substr(kSet.size()));
    } else {
      yaml.append(line).append("\n");
    }
  }
  const std::string file = fuzz::write_input("scene.yaml", yaml).string();
  return fuzz::run_one([&] { scene::load_scene(file, overrides); });
}
