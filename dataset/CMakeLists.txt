# Synthetic datasets with exact labels: the spec, the trials (the sweep's distributions, seeds
# and thread pool on the in-memory pipeline), dataset.h5 (Debian's HDF5 C++ API), the CSV
# layout and the datasheet.
gyrorig_library(dataset)
target_include_directories(gyrorig_dataset SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(gyrorig_dataset PUBLIC gyrorig::sweep gyrorig::pipeline gyrorig::io
                                             gyrorig::scene gyrorig::core ${HDF5_CXX_LIBRARIES}
                                             ${HDF5_LIBRARIES})
