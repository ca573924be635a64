# The scene library: YAML in, the plain parameter structs of sim/, sensors/ and renders/ out.
# gyrorig::renders is the GL-free half (CameraSpec is in scene.hpp): a scene needs no OSMesa,
# libpng or giflib.
file(GLOB GYRORIG_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gyrorig_scene ${GYRORIG_SCENE_SOURCES})
add_library(gyrorig::scene ALIAS gyrorig_scene)
target_include_directories(gyrorig_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gyrorig_scene PUBLIC gyrorig::sim gyrorig::sensors gyrorig::renders
                                    PRIVATE yaml-cpp)
target_compile_definitions(gyrorig_scene PUBLIC
                           GYRORIG_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gyrorig_target_options(gyrorig_scene)
