gyrorig_library(sim)
# Simbody stays private: public headers are plain C++ and usable from C++20 code.
target_link_libraries(gyrorig_sim PUBLIC gyrorig::core PRIVATE SimTKsimbody)
gyrorig_simbody_cxx17(gyrorig_sim)
