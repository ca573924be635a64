find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per library: tests/<lib>_*_test.cpp, one file per source under test.
# renders_gl_x_test.cpp also matches renders_*_test.cpp: a file goes to the longest library
# name it starts with, so each executable links only what its tests need.
set(GYRORIG_TEST_LIBS core sim sensors calib renders renders_gl scene io pipeline batch sweep campaign dataset validate design app)
function(gyrorig_add_tests lib)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}_*_test.cpp)
  foreach(longer ${GYRORIG_TEST_LIBS})
    if(longer MATCHES "^${lib}_")
      list(FILTER sources EXCLUDE REGEX "/${longer}_[^/]*_test\\.cpp$")
    endif()
  endforeach()
  if(NOT sources)
    return()
  endif()
  add_executable(${lib}_tests ${sources})
  target_link_libraries(${lib}_tests PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${lib}_tests PRIVATE
      GYRORIG_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
      GYRORIG_PROJECT_VERSION="${PROJECT_VERSION}"
      GYRORIG_BINARY="$<TARGET_FILE:gyrorig>")
  gyrorig_target_options(${lib}_tests)
  gtest_discover_tests(${lib}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

gyrorig_add_tests(core gyrorig::core)
# sim and renders tests may include Simbody directly, so they build as C++17.
gyrorig_add_tests(sim gyrorig::sim SimTKsimbody)
if(TARGET sim_tests)
  gyrorig_simbody_cxx17(sim_tests)
endif()
gyrorig_add_tests(sensors gyrorig::sensors)
gyrorig_add_tests(calib gyrorig::calib)
if(TARGET calib_tests)
  # calibrate()'s steps are internal to the library: tested directly.
  target_include_directories(calib_tests PRIVATE ${PROJECT_SOURCE_DIR}/calib/src)
endif()
gyrorig_add_tests(renders gyrorig::renders SimTKsimbody)
if(TARGET renders_tests)
  gyrorig_simbody_cxx17(renders_tests)
endif()
# The golden frame loads the paper scene; the GIF test decodes with giflib itself.
gyrorig_add_tests(renders_gl gyrorig::renders_gl gyrorig::scene GIF::GIF)
gyrorig_add_tests(scene gyrorig::scene yaml-cpp)
if(TARGET scene_tests)
  # The section readers and the YAML reader are internal to the library: tested directly.
  target_include_directories(scene_tests PRIVATE ${PROJECT_SOURCE_DIR}/scenes/src)
endif()
gyrorig_add_tests(io gyrorig::io)
gyrorig_add_tests(pipeline gyrorig::pipeline)
if(TARGET pipeline_tests)
  # The encoder's column checks are internal to the library: tested directly.
  target_include_directories(pipeline_tests PRIVATE ${PROJECT_SOURCE_DIR}/pipeline/src)
endif()
gyrorig_add_tests(batch gyrorig::batch)
gyrorig_add_tests(sweep gyrorig::sweep yaml-cpp)
gyrorig_add_tests(campaign gyrorig::campaign)
# The dataset tests read dataset.h5 back through the HDF5 API and run gyrorig itself.
gyrorig_add_tests(dataset gyrorig::dataset)
if(TARGET dataset_tests)
  add_dependencies(dataset_tests gyrorig)
endif()
gyrorig_add_tests(validate gyrorig::validate)
gyrorig_add_tests(design gyrorig::design)
# The app tests read the frames back (PNG) and check GlUnavailable.
gyrorig_add_tests(app gyrorig::app gyrorig::renders_gl)
if(TARGET app_tests)
  add_dependencies(app_tests gyrorig)
endif()

# The layers: no library includes a header of one above it (tests/check_layers.sh).
add_test(NAME layering.includes_follow_the_layers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh)
# The size limits: files within 500 lines, functions within 80 (tests/check_sizes.sh).
add_test(NAME sizes.files_and_functions_within_their_limits
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_sizes.sh)
# The first run's packages: the main set configures, and holds everything the command includes
# and links (tests/first_run_test.sh).
add_test(NAME first_run.main_set_builds_the_command
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/first_run_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
# scripts/bench.sh's table of figures beside their targets, on made-up results (nothing timed).
add_test(NAME bench.table_beside_targets
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench_table_test.py)
# bench/trial_scipy.py, bench.sh's scipy peer of a trial, does the trial it claims (not timed).
add_test(NAME bench.trial_scipy_peer
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/trial_scipy_test.py)

# The examples run and say what they should.
if(TARGET calibrate_in_memory)
  add_test(NAME examples.calibrate_in_memory COMMAND calibrate_in_memory)
  set_tests_properties(examples.calibrate_in_memory PROPERTIES
                       PASS_REGULAR_EXPRESSION "idg300_gyro_y: Kc = 1\\.[89][0-9]+ mV")
  add_test(NAME examples.monte_carlo_seeds COMMAND monte_carlo_seeds)
  set_tests_properties(examples.monte_carlo_seeds PROPERTIES
                       PASS_REGULAR_EXPRESSION "20 seeds: least-squares Kc error")
  # The encoder scene's 20 seeds (3 s): against the encoder least squares' Kc at zero rate
  # scatters by about 0.01 % (sd) where the pot's scatters by 0.2 %; more seeds:
  # docs/calibrate.md.
  add_test(NAME examples.monte_carlo_seeds_encoder
           COMMAND monte_carlo_seeds ${PROJECT_SOURCE_DIR}/scenes/paper_idg300_encoder.yaml 20)
  set_tests_properties(examples.monte_carlo_seeds_encoder PROPERTIES
                       PASS_REGULAR_EXPRESSION
                       "against the encoder: least-squares Kc error against the truth [+-]0\\.[0-9]+ % \\+- 0\\.0[01][0-9]+ % \\(sd\\)")
endif()

# Installed and packaged: another project builds against find_package(gyrorig), and the
# Debian package holds the command and the CMake package and declares its dependencies.
add_test(NAME install.find_package_and_deb
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(install.find_package_and_deb PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)

# The Python module's tests (pytest, python/tests/), one ctest test per file so they run in
# parallel; PYTHONPATH is the one a user sets (python/README.md), GYRORIG_CLI the command
# they are compared with.
if(TARGET gyrorig_python)
  file(GLOB python_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/tests/test_*.py)
  foreach(test_file ${python_tests})
    get_filename_component(test_name ${test_file} NAME_WE)
    string(REGEX REPLACE "^test_" "" test_name ${test_name})
    add_test(NAME python.${test_name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
             WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    set_tests_properties(python.${test_name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GYRORIG_CLI=$<TARGET_FILE:gyrorig>;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1"
      TIMEOUT 600)
  endforeach()
endif()
