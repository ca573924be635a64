# The gyrorig Python module (pybind11): the in-memory pipeline with numpy arrays in and out.
# Built into ${PROJECT_BINARY_DIR}/python, so PYTHONPATH=build/release/python imports it.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no LTO (its serial link is minutes here, for no measurable gain: docs/performance.md).
pybind11_add_module(gyrorig_python MODULE NO_EXTRAS ${sources})
set_target_properties(gyrorig_python PROPERTIES OUTPUT_NAME gyrorig
                                                LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(gyrorig_python PRIVATE gyrorig::pipeline gyrorig::scene gyrorig::io
                                             gyrorig::calib gyrorig::renders_gl gyrorig::batch gyrorig::sweep
                                             gyrorig::validate gyrorig::design)
gyrorig_target_options(gyrorig_python)

# Installed where Debian's python3 looks (its sys.path holds /usr/lib/python3.X/dist-packages
# and /usr/local/lib/python3.X/dist-packages), so `python3 -c "import gyrorig"` works after
# `apt-get install ./gyrorig_*.deb` (prefix /usr) or `cmake --install` (prefix /usr/local) with
# no PYTHONPATH. lib/python3/dist-packages, Debian's own packages' place, is on the path for
# /usr only. The module is for the interpreter it was built with (its file name says which).
set(GYRORIG_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where the Python module is installed, relative to the prefix")
install(TARGETS gyrorig_python LIBRARY DESTINATION ${GYRORIG_PYTHON_INSTALL_DIR})
