# Many trials: distributions, samplers, sensitivity indices, the sweep file, the engine that
# runs cases on oneTBB threads with a shared physics cache, and the CSV text of the results.
# validate/ and dataset/ reuse the distributions, the engine and the result writers.
gyrorig_library(sweep)
# TBB is public: parallel.hpp, the project's one thread pool, is a template over it.
target_link_libraries(gyrorig_sweep PUBLIC gyrorig::pipeline gyrorig::io gyrorig::scene
                                           gyrorig::core yaml-cpp TBB::tbb)
