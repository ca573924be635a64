# The scene library: YAML in, the plain parameter structs of sim/, sensors/ and renders/ out.
# gyrorig::renders is the GL-free half (CameraSpec is in scene.hpp): a scene needs no OSMesa,
# libpng or giflib.
file(GLOB GYRORIG_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gyrorig_scene ${GYRORIG_SCENE_SOURCES})
add_library(gyrorig::scene ALIAS gyrorig_scene)
target_include_directories(gyrorig_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gyrorig_scene PUBLIC gyrorig::core gyrorig::sim gyrorig::sensors gyrorig::renders
                                    PRIVATE yaml-cpp)
target_compile_definitions(gyrorig_scene PUBLIC
                           GYRORIG_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gyrorig_target_options(gyrorig_scene)

# scenes/README.md's key tables from the field lists: `cmake --build --preset release --target
# scene-readme` rewrites them (tests/scene_key_tables_test.cpp fails while they are stale).
add_executable(gyrorig-keys tools/gyrorig_keys.cpp)
target_include_directories(gyrorig-keys PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gyrorig-keys PRIVATE gyrorig::scene)
gyrorig_target_options(gyrorig-keys)
add_custom_target(scene-readme
                  COMMAND gyrorig-keys --update ${CMAKE_CURRENT_SOURCE_DIR}/README.md
                  COMMENT "Regenerating the key tables of scenes/README.md")
