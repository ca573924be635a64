# Installing gyrorig: the `gyrorig` command, the libraries, their public headers, the scenes
# and a CMake package, so another project says find_package(gyrorig) and links
# gyrorig::pipeline (tests/install_test.sh builds an example that way). CPack makes a
# Debian package of the same files (`cpack -G DEB` in the build folder).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# One library into the export set, as gyrorig::<name>, with its include/ folder.
function(gyrorig_install_library target name)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS ${target} EXPORT gyrorigTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# After every library is defined: the export, the package config and the Debian package.
function(gyrorig_install_package)
  set(dir ${CMAKE_INSTALL_LIBDIR}/cmake/gyrorig)
  install(EXPORT gyrorigTargets NAMESPACE gyrorig:: DESTINATION ${dir})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/gyrorigConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/gyrorigConfig.cmake INSTALL_DESTINATION ${dir})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/gyrorigConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/gyrorigConfig.cmake
                ${PROJECT_BINARY_DIR}/gyrorigConfigVersion.cmake DESTINATION ${dir})
  # The Debian package, here since its Depends follow what was found (MPI).
  set(CPACK_GENERATOR DEB)
  set(CPACK_PACKAGE_NAME gyrorig)
  set(CPACK_PACKAGE_VENDOR "gyrorig")
  set(CPACK_PACKAGE_CONTACT "gyrorig developers <gyrorig@localhost>")
  set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
      "Virtual compound-pendulum rig for calibrating MEMS rate gyroscopes")
  set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
  set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
  # The command's shared libraries, from the binary (dpkg-shlibdeps); the -dev packages that
  # find_package(gyrorig) needs for the static libraries' own dependencies; OSMesa is loaded at
  # run time for rendering only.
  # io's sha256 (OpenSSL's Crypto) and dataset's HDF5 and libdeflate are among them:
  # gyrorigConfig.cmake's find_dependency(OpenSSL) and gyrorig::dataset's HDF5 and libdeflate
  # paths need their -dev packages, and find_dependency(MPI) OpenMPI's when built with it.
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
      "libsimbody-dev, libeigen3-dev, libyaml-cpp-dev, nlohmann-json3-dev, libpng-dev, libgif-dev, libtbb-dev, libfmt-dev, libssl-dev, libhdf5-dev, libdeflate-dev, libnlopt-cxx-dev")
  if(MPI_CXX_FOUND)
    string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", libopenmpi-dev")
  endif()
  # The Python module is for one interpreter (python3.X, its ABI in the file name) and hands
  # out numpy arrays.
  if(TARGET gyrorig_python)
    math(EXPR next_minor "${Python3_VERSION_MINOR} + 1")
    string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS
           ", python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), "
           "python3 (<< ${Python3_VERSION_MAJOR}.${next_minor}), python3-numpy")
  endif()
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libosmesa6")
  set(CPACK_DEBIAN_PACKAGE_SECTION science)
  include(CPack)
endfunction()

# One library of the tree: gyrorig_<name> from src/*.cpp (globbed, so adding a file needs no
# edit), alias gyrorig::<name>, include/ public and src/ private, the project's warnings, and
# installed as gyrorig::<name>. Its dependencies are the caller's target_link_libraries.
function(gyrorig_library name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  add_library(gyrorig_${name} ${sources})
  add_library(gyrorig::${name} ALIAS gyrorig_${name})
  target_include_directories(gyrorig_${name}
                             PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  gyrorig_target_options(gyrorig_${name})
  gyrorig_install_library(gyrorig_${name} ${name})
endfunction()
