gyrorig_library(calib)
# Boost.Math for distributions.cpp and anharmonic.cpp only, header-only and never in a public header: the
# BUILD_INTERFACE keeps it out of the installed package's link interface.
target_link_libraries(gyrorig_calib PUBLIC gyrorig::core PRIVATE $<BUILD_INTERFACE:Boost::headers>)
