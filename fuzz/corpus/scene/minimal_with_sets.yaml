scene: {name: tiny}
@set rig.bob.shape=brick
@set rig.bob.size_x_m=0.02
@set rig.bob.size_y_m=0.02
@set rig.bob.size_z_m=0.02
@set trial.release_deg=30
@set camera.width_px=320
