find_package(benchmark REQUIRED)
# One benchmark executable per bench/bench_*.cpp; scripts/bench.sh builds and runs them all.
file(GLOB GYRORIG_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${GYRORIG_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE gyrorig::app gyrorig::renders_gl benchmark::benchmark)
  gyrorig_target_options(${name})
endforeach()
