# Common warning and sanitizer flags, applied per target with gyrorig_target_options().
function(gyrorig_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(GYRORIG_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(GYRORIG_SANITIZE)
    # UBSan stops at its first report (by default it prints and goes on), so a test fails.
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# Targets whose sources include Simbody headers.
function(gyrorig_simbody_cxx17 target)
  set_target_properties(${target} PROPERTIES CXX_STANDARD 17)
endfunction()

# Precompiled headers for the heavy third-party headers most of a library's units include
# (docs/performance.md, "The first run"): a clean build, such as the main job's on a fresh
# machine, parses Eigen, nlohmann/json, CLI11, yaml-cpp or Simbody once per library instead
# of once per unit. Off by default under a compiler launcher: ccache caches no unit built
# against a precompiled header unless its sloppiness allows pch_defines and time_macros, and
# with a warm cache a rebuild parses nothing anyway. On by default only where it was measured
# and checked (g++, no sanitizers): clang's fuzz build and the sanitizer builds keep plain units.
if(CMAKE_CXX_COMPILER_LAUNCHER OR DEFINED ENV{CMAKE_CXX_COMPILER_LAUNCHER}
   OR NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU" OR GYRORIG_SANITIZE OR GYRORIG_FUZZ)
  set(gyrorig_pch_default OFF)
else()
  set(gyrorig_pch_default ON)
endif()
option(GYRORIG_PCH "Precompile each library's heaviest third-party headers" ${gyrorig_pch_default})

# target's precompiled headers (the <...> given), when GYRORIG_PCH is on.
function(gyrorig_precompile target)
  if(GYRORIG_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()
