#pragma once
// What every harness shares. The readers take paths, so each input is written to a file in a
// folder private to the process. The rule of every harness: core::InputError is the one
// accepted outcome of bad input (the command line turns it into exit status 2); any other
// exception reaches the user as an internal error, so it is reported as a crash (abort) and
// libFuzzer keeps the input. Crashes, hangs and sanitizer reports are libFuzzer's own.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include "gyrorig/core/error.hpp"

namespace gyrorig::fuzz {

// $TMPDIR/gyrorig-fuzz-PID, made on first use and removed when the process exits normally.
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("gyrorig-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  static const struct Remover {
    ~Remover() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  } remover;
  return dir;
}

// The bytes as the file `name` in the scratch folder (its name matters: errors quote it).
inline std::filesystem::path write_input(const std::string& name, std::string_view bytes) {
  const std::filesystem::path file = scratch_dir() / name;
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return file;
}

// Lines of `bytes` (without their '\n').
inline std::vector<std::string_view> lines_of(std::string_view bytes) {
  std::vector<std::string_view> out;
  while (!bytes.empty()) {
    const std::size_t nl = bytes.find('\n');
    out.push_back(bytes.substr(0, nl));
    if (nl == std::string_view::npos) break;
    bytes.remove_prefix(nl + 1);
  }
  return out;
}

// Runs one parse: InputError is accepted, anything else thrown aborts with its type and text.
template <class Parse>
int run_one(Parse&& parse) {
  try {
    parse();
  } catch (const core::InputError&) {
    // The promised outcome of bad input.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gyrorig-fuzz: escaped as %s, not core::InputError: %s\n",
                 typeid(e).name(), e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "gyrorig-fuzz: a non-std exception escaped\n");
    std::abort();
  }
  return 0;
}

inline std::string_view as_text(const unsigned char* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace gyrorig::fuzz
