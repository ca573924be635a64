# Another project using an installed gyrorig: what tests/install_test.sh builds.
cmake_minimum_required(VERSION 3.25)
project(gyrorig_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(gyrorig 0.1 REQUIRED)
add_executable(calibrate_in_memory ${EXAMPLE_SOURCE})
target_link_libraries(calibrate_in_memory PRIVATE gyrorig::pipeline)
