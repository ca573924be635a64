# Small programs that use the libraries without app/: built in CI and run as tests. This
# file is also a template for another project: with gyrorig installed, replace the targets
# below with find_package(gyrorig REQUIRED) and gyrorig::pipeline.
foreach(example calibrate_in_memory monte_carlo_seeds)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE gyrorig::pipeline)
  gyrorig_target_options(${example})
endforeach()
