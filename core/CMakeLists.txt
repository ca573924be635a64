# The bottom layer: constants, random streams, the input error, typed outcomes, the paper's
# second-order closed form. Standard library and Eigen only.
gyrorig_library(core)
target_link_libraries(gyrorig_core PUBLIC Eigen3::Eigen)
