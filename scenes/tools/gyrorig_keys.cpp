// gyrorig-keys: prints scenes/README.md's key tables, made from the field lists; with
// --update FILE rewrites the tables' regions in FILE instead.
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "gyrorig/core/error.hpp"
#include "key_tables.hpp"

int main(int argc, char** argv) {
  using namespace gyrorig::scene;
  const std::string usage = "usage: gyrorig-keys [--update scenes/README.md]\n";
  if (argc == 1) {
    for (const KeyTable& t : key_tables())
      std::cout << "## " << t.name << "\n\n" << t.markdown << "\n";
    return 0;
  }
  if (argc != 3 || std::string(argv[1]) != "--update") {
    std::cerr << usage;
    return 2;
  }
  std::ifstream in(argv[2]);
  if (!in) {
    std::cerr << "gyrorig-keys: cannot read " << argv[2] << "\n";
    return 1;
  }
  std::ostringstream text;
  text << in.rdbuf();
  try {
    const std::string updated = with_key_tables(text.str());
    if (updated != text.str()) std::ofstream(argv[2]) << updated;
  } catch (const gyrorig::core::InputError& e) {
    std::cerr << "gyrorig-keys: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
