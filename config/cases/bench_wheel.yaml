# Coupling benchmark case (scripts/bench_coupling.sh): the towed wheel of towed_wheel.yaml on a
# finer bed (1.5 mm beads, about 34,000) with 15 DEM steps per MBD step, so that the DEM work
# per coupling step (tens of ms) is closer to the reference scenario's (33 steps of 164,000).
# Format: include/virtual_planter/coupling/coupled_case.hpp.
urdf: package://virtual_planter/urdf/cases/towed_wheel.urdf
duration: 0.3 s
mbd:
  simulation: {time_step: 3e-4 s, gravity: [0, 0, -9.81]}
  stops: {stiffness: 0, damping: 0}
  drive: {joint: traction, speed: 0.3 m/s, ramp_time: 0.1 s}
  contact_bodies: [wheel]
dem:
  materials: package://virtual_planter/config/cases/materials_beads.yaml
  time_step: 2e-5 s
  threads: 2
  skin: 1 mm
  domain_margin: 0.1 m
  bed: {length: 0.45 m, width: 0.1 m, depth: 0.02 m, radius: 1.5 mm, radius_spread: 0.1,
        material: beads, seed: 1, settle_time: 0.25 s, relax_time: 0.05 s, wall_height: 0.03 m}
  bodies: [{link: wheel, material: steel}]
  output: {seed_state_rate: 50 Hz, cloud_rate: 20 Hz, cloud_stride: 1}
