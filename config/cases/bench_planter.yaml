# Planter-in-soil benchmark case (docs/benchmarks.md, "The planter in EEPA soil"): the
# seeding unit of urdf/planter.urdf (springs, stops and drive of config/planter.yaml) with its
# four soil-engaging parts as contact bodies, driven at the study's 1.11 m/s into a settled
# EEPA soil bed of config/materials.yaml (soil-soil and soil-steel EEPA) of about 52,000
# spheres of 4 mm. The machine starts with the furrower's tip 20 mm before the bed's front
# edge (a share buried in a settled bed would blow it apart), so the furrower cuts into the
# bed at working depth and opens a furrow over the 0.3 s (draught about 50 N); the covering
# discs reach the bed's front edge near the end, the press wheel stays behind it. The DEM step is 2e-5 s = 3e-4 s / 15 (0.03 of the soil's Rayleigh step).
# Format: include/virtual_planter/coupling/coupled_case.hpp.
#   .ws/devel/lib/virtual_planter/vp_couple config/cases/bench_planter.yaml --output output/bench_planter
urdf: package://virtual_planter/urdf/planter.urdf
duration: 0.3 s
mbd:
  simulation: {time_step: 3e-4 s, gravity: [0, 0, -9.81]}
  joints:
    - {joint: hanger, spring: {stiffness: 300 N*m/rad, preload: -200 N*m, damping: 20 N*m*s/rad,
                               rest: 0 rad}}
    - {joint: coverer_pivot, spring: {stiffness: 40 N*m/rad, preload: -15 N*m,
                                      damping: 2 N*m*s/rad, rest: 0 rad}}
    - {joint: press_wheel_arm_pivot, spring: {stiffness: 100 N*m/rad, preload: -40 N*m,
                                              damping: 5 N*m*s/rad, rest: 0 rad}}
  stops: {stiffness: 1e6, damping: 2000}
  loops:  # the study's pair press-wheel arm - coverer (config/planter.yaml)
    - {joint: press_wheel_arm_coverer, link: press_wheel_arm, frame: coverer_link_pin,
       axis: [0, 1, 0]}
  drive: {joint: traction_x, speed: 1.11 m/s, ramp_time: 0 s}
  contact_bodies: [furrower, left_disc, right_disc, press_wheel]
  initial_joints:
    - {joint: traction_x, position: 0.37 m, velocity: 1.11 m/s}
dem:
  materials: package://virtual_planter/config/materials.yaml
  time_step: 2e-5 s
  threads: 2
  skin: 1 mm
  domain_margin: 0.2 m
  bed: {length: 0.65 m, width: 0.3 m, depth: 0.12 m, radius: 4 mm, radius_spread: 0.1,
        material: soil, seed: 1, settle_time: 0.3 s, relax_time: 0.05 s, wall_height: 0.05 m}
  bodies: [{link: furrower, material: steel}, {link: left_disc, material: steel},
           {link: right_disc, material: steel}, {link: press_wheel, material: steel}]
  output: {seed_state_rate: 50 Hz, cloud_rate: 20 Hz, cloud_stride: 4}
