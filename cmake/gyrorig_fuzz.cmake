# GYRORIG_FUZZ=ON: every target is built for libFuzzer (coverage instrumentation without
# libFuzzer's main, AddressSanitizer, UBSan that aborts at its first report, so the fuzzer
# keeps the input) and fuzz/ is added. clang only: g++ has no libFuzzer. scripts/fuzz.sh
# configures such a build in build/fuzz.
option(GYRORIG_FUZZ "Build the libFuzzer harnesses of fuzz/ (clang only)" OFF)
if(GYRORIG_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GYRORIG_FUZZ needs clang (e.g. CXX=clang++-14), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  if(GYRORIG_SANITIZE)
    message(FATAL_ERROR "GYRORIG_FUZZ brings its own sanitizers: leave GYRORIG_SANITIZE off")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
