# The rig design advisor: the design file, the prediction of a design's Kc uncertainty from
# one recording's budget, NLopt's search, and the Monte Carlo confirmation on the sweep engine.
# libnlopt-dev and libnlopt-cxx-dev each ship an NLoptConfig.cmake (cmake/nlopt/ and
# cmake/nlopt_cxx/ side by side, either found first): the C++ one, named by its folder.
find_package(NLopt REQUIRED CONFIG NAMES nlopt_cxx CONFIGS NLoptConfig.cmake)
gyrorig_library(design)
target_link_libraries(gyrorig_design PUBLIC gyrorig::sweep gyrorig::pipeline gyrorig::scene
                                            gyrorig::core yaml-cpp PRIVATE NLopt::nlopt_cxx
                                            nlohmann_json::nlohmann_json)
