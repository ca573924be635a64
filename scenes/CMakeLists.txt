# The scene library: YAML in, the plain parameter structs of sim/, sensors/ and renders/ out.
# gyrorig::renders is the GL-free half (CameraSpec is in scene.hpp): a scene needs no OSMesa,
# libpng or giflib.
gyrorig_library(scene)
target_link_libraries(gyrorig_scene PUBLIC gyrorig::core gyrorig::sim gyrorig::sensors gyrorig::renders
                                    PRIVATE yaml-cpp)
# The source tree's scenes for builds and tests; an installed gyrorig reads its own copy
# (default_scene_path(): $GYRORIG_SCENES_DIR, then the source tree if present, then this).
target_compile_definitions(gyrorig_scene
    PUBLIC $<BUILD_INTERFACE:GYRORIG_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}">
    PRIVATE GYRORIG_INSTALLED_SCENES_DIR="${CMAKE_INSTALL_FULL_DATADIR}/gyrorig/scenes")

# scenes/README.md's key tables from the field lists: `cmake --build --preset release --target
# scene-readme` rewrites them (tests/scene_key_tables_test.cpp fails while they are stale).
add_executable(gyrorig-keys tools/gyrorig_keys.cpp)
target_include_directories(gyrorig-keys PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gyrorig-keys PRIVATE gyrorig::scene)
gyrorig_target_options(gyrorig-keys)
add_custom_target(scene-readme
                  COMMAND gyrorig-keys --update ${CMAKE_CURRENT_SOURCE_DIR}/README.md
                  COMMENT "Regenerating the key tables of scenes/README.md")
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/gyrorig/scenes
        FILES_MATCHING PATTERN "*.yaml" PATTERN "src" EXCLUDE PATTERN "include" EXCLUDE
        PATTERN "tools" EXCLUDE)
