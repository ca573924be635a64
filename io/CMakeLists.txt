# Every file format gyrorig reads or writes, readers and writers side by side, and the atomic
# file writer. No computation: what a file holds comes in as a struct and goes out as one.
gyrorig_library(io)
target_link_libraries(gyrorig_io PUBLIC gyrorig::core gyrorig::sim gyrorig::sensors gyrorig::calib
                                        gyrorig::scene gyrorig::renders
                                        nlohmann_json::nlohmann_json
                                 PRIVATE OpenSSL::Crypto)
