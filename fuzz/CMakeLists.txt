# libFuzzer harnesses, one per parser (fuzz/README.md). Configured only with GYRORIG_FUZZ=ON
# and clang, whose instrumentation cmake/gyrorig_fuzz.cmake applies to every library.
set(GYRORIG_FUZZ_HARNESSES scene recording_csv recording_json pot_static mapping_file
                           rest_window camera_json frames_csv record_file)
foreach(name ${GYRORIG_FUZZ_HARNESSES})
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  # The scene harness needs the scene library only, the record file's dataset/; every other
  # reader is in io/.
  if(name STREQUAL "scene")
    target_link_libraries(fuzz_${name} PRIVATE gyrorig::scene)
  elseif(name STREQUAL "record_file")
    target_link_libraries(fuzz_${name} PRIVATE gyrorig::dataset)
  else()
    target_link_libraries(fuzz_${name} PRIVATE gyrorig::io)
  endif()
  gyrorig_target_options(fuzz_${name})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
list(TRANSFORM GYRORIG_FUZZ_HARNESSES PREPEND fuzz_ OUTPUT_VARIABLE _targets)
add_custom_target(fuzzers DEPENDS ${_targets})
