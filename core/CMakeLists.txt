# Header-only: the field-list machinery every parameter struct's visit_fields uses.
add_library(gyrorig_core INTERFACE)
add_library(gyrorig::core ALIAS gyrorig_core)
target_include_directories(gyrorig_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
