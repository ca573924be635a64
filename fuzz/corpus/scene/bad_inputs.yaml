scene:
  name: ../escape
rig:
  bob:
    mass_kg: 1e-320
  arm:
    width_m: 1e200
@set rig.dead_weights[99999999999999999999].mass_kg=1
@set rig.bob.mass_kg.x.y=1
@set sensors.opamp.gain=
