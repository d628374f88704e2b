# Coupling test case: a heavy plate on a vertical slider lowered onto a bead bed
# (urdf/cases/plate_on_slider.urdf). It comes to rest where the DEM force equals its weight.
# Format: include/virtual_planter/coupling/coupled_case.hpp.
urdf: package://virtual_planter/urdf/cases/plate_on_slider.urdf
duration: 0.4 s
mbd:
  simulation: {time_step: 4e-4 s, gravity: [0, 0, -9.81]}
  stops: {stiffness: 0, damping: 0}
  contact_bodies: [plate]
dem:
  materials: package://virtual_planter/config/cases/materials_beads.yaml
  time_step: 4e-5 s
  threads: 2
  skin: 1 mm
  domain_margin: 0.1 m
  bed: {length: 0.12 m, width: 0.12 m, depth: 0.03 m, radius: 2.5 mm, radius_spread: 0.1,
        material: beads, seed: 1, settle_time: 0.25 s, relax_time: 0.05 s, wall_height: 0.04 m}
  bodies: [{link: plate, material: steel}]
  output: {seed_state_rate: 50 Hz, cloud_rate: 20 Hz, cloud_stride: 1}
