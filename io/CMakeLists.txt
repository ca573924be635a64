# Every file format gyrorig reads or writes, readers and writers side by side, and the atomic
# file writer. No computation: what a file holds comes in as a struct and goes out as one.
gyrorig_library(io)
target_link_libraries(gyrorig_io PUBLIC gyrorig::core gyrorig::sim gyrorig::sensors gyrorig::calib
                                        gyrorig::scene gyrorig::renders
                                        nlohmann_json::nlohmann_json
                                 PRIVATE OpenSSL::Crypto)
# The journals' record check (crc32.hpp) is libdeflate's CRC-32 (Debian's libdeflate-dev),
# the one dataset/ also compresses with.
find_path(LIBDEFLATE_INCLUDE_DIR libdeflate.h REQUIRED)
find_library(LIBDEFLATE_LIBRARY deflate REQUIRED)
target_include_directories(gyrorig_io SYSTEM PRIVATE ${LIBDEFLATE_INCLUDE_DIR})
target_link_libraries(gyrorig_io PRIVATE ${LIBDEFLATE_LIBRARY})
