# gyrorig::renders: what a picture of the rig is, without drawing it (no OSMesa, libpng or
# giflib), so scenes/ and whatever only describes or projects a frame link it alone.
# gyrorig::renders_gl (gl/) draws and encodes. renders/README.md says what each one owns.
gyrorig_library(renders)
target_link_libraries(gyrorig_renders PUBLIC gyrorig::core gyrorig::sim PRIVATE SimTKsimbody)
gyrorig_simbody_cxx17(gyrorig_renders)

add_subdirectory(gl)
