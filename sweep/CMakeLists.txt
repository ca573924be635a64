# Many trials: distributions, samplers, sensitivity indices, the sweep file, the engine that
# runs cases on oneTBB threads with a shared physics cache, and the CSV text of the results.
# validate/ and dataset/ reuse the distributions, the engine and the result writers.
gyrorig_library(sweep)
# TBB is public: parallel.hpp, the project's one thread pool, is a template over it.
target_link_libraries(gyrorig_sweep PUBLIC gyrorig::pipeline gyrorig::io gyrorig::scene
                                           gyrorig::core yaml-cpp TBB::tbb)
# MPI (OpenMPI from Debian) when found: `gyrorig sweep --mpi` hands cases out across ranks.
# Only mpi_farm.cpp sees it; without it --mpi says so.
if(MPI_CXX_FOUND)
  target_link_libraries(gyrorig_sweep PRIVATE MPI::MPI_CXX)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/mpi_farm.cpp PROPERTIES
                              COMPILE_DEFINITIONS GYRORIG_HAVE_MPI)
endif()
