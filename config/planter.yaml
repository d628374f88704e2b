# The single-row maize seeding unit: geometry (section planter, read by
# vp::sowing::load_planter_geometry), the multibody settings (sections simulation, joints,
# stops, drive, read by vp::mbd::load_multibody_settings) and the seed meter (section
# seed_meter, read by vp::sowing::PlanterModel, which checks the whole file). SI units unless a unit follows the value.
# Source: ../shared/reference_study.md, "The machine". Values marked "study" are the study's;
# the others are assumed, chosen so that the parts fit together (the loader checks that).
# urdf/planter.urdf and urdf/meshes/*.stl are generated from this file; after editing it run
#   vp_generate_planter config/planter.yaml urdf
# (test_planter_urdf fails while the committed model differs from this file).
# Frames: x forward = travel, y left, z up, soil surface z = 0 (REP-103).

planter:
  density: 7850 kg/m^3          # steel, all parts (study: all steel); solid but the press wheel
  sowing_depth: 50 mm           # share tip below the soil surface with the hanger on its stop
  traction_frame:               # a box; wheels are not modelled
    origin_height: 450 mm       # frame origin above the soil surface
    length: 300 mm
    width: 400 mm
    height: 80 mm
    hanger_x: -170 mm           # hanger pivot in the traction frame
    hanger_z: -40 mm
  hanger:
    travel: 15 deg              # upper limit - lower limit (the lower limit is derived)
  front_beam: {length: 700 mm, width: 60 mm, height: 60 mm}
  furrower:                     # core share
    mount_x: -220 mm            # share tip in the front-beam frame at hanger angle 0
    mount_z: -450 mm
    entry_angle: 20 deg         # study (alpha): front prong face
    clearance_angle: 5 deg      # study (epsilon): sole to furrow floor
    oblique_cut_angle: 66 deg   # study (gamma): oblique cutting edge to the horizontal
    share_height: 140 mm        # study (H)
    share_width: 120 mm         # study (B)
    share_length: 250 mm
    prong_length: 50 mm
    tip_width: 10 mm
    tip_height: 4 mm
    side_length: 100 mm         # curved sides widen from tip_width to share_width over this
    side_segments: 16
    shank_length: 80 mm
    shank_thickness: 16 mm
  meter:                        # spoon-wheel seed meter
    mount_x: -330 mm            # housing centre along the front beam (on its top)
    housing_length: 180 mm
    housing_width: 60 mm
    housing_height: 200 mm
    shaft_height: 100 mm        # metering-wheel shaft above the beam's top
    wheel_diameter: 140 mm
    wheel_thickness: 10 mm
    wheel_gap: 5 mm
    wheel_segments: 48
  rear_beam: {length: 300 mm, width: 50 mm, height: 50 mm}
  coverer:                      # double-disc coverer
    pivot_x: -500 mm            # on the front beam's underside
    linkage_length: 250 mm
    linkage_width: 30 mm
    linkage_height: 20 mm
    joint_range: [-15 deg, 20 deg]
    disc_diameter: 300 mm       # study
    disc_thickness: 4 mm
    opening_angle: 40 deg       # study, between the discs (they converge rearward)
    tilt_angle: 10 deg          # vertical tilt, disc tops leaning inward
    disc_spacing: 180 mm        # between the disc centres
    working_depth: 20 mm        # discs' lowest point below the soil surface
    disc_segments: 64
  press_wheel:
    pivot_x: -300 mm            # on the rear beam's underside (its rear end)
    arm_length: 300 mm          # pivot to axle
    arm_thickness: 10 mm        # each of the two fork plates
    arm_height: 40 mm
    fork_gap: 5 mm
    joint_range: [-5 deg, 25 deg]  # the stop keeps the wheel near the surface before the soil
    diameter: 260 mm            # study
    width: 150 mm               # wider than the share (120 mm): rolls over the covered furrow
    rim_thickness: 4 mm         # a drum of steel sheet (rim, two side plates): its mass 6.9 kg
    sinkage: 0 mm               # wheel bottom on the soil surface in the working pose
    segments: 64
  coverer_link:                 # assumed: the study's pair press-wheel arm - coverer, as a four-bar's
    arm_pin: 100 mm             # coupler from the disc hub to this pin on the press-wheel arm
    width: 20 mm                # (pivot towards axle); planter_geometry.hpp says why a link
    height: 15 mm
  seed_tube:                    # assumed; in the furrower frame (share tip = origin)
    inlet_u: 260 mm             # inlet axis point behind the share tip (seeds enter here)
    inlet_height: 370 mm        # above the share tip, just below the front beam
    outlet_u: 290 mm            # behind the share's rear (250 mm): seeds fall into the furrow
    outlet_height: 30 mm        # above the furrow floor
    inner_diameter: 30 mm
    wall: 2 mm
    segments: 12

simulation: {time_step: 3e-4 s, gravity: [0, 0, -9.81 m/s^2]}   # study: MBD step 3e-4 s

# Joint springs: tau = preload - stiffness (q - rest) - damping qdot (multibody_settings.hpp);
# q > 0 lifts the part's rear, so a negative preload pushes it down (onto the hanger's lower
# stop: the working depth; the coverer and press wheel onto the soil).
joints:
  - {joint: hanger, spring: {stiffness: 300 N*m/rad, preload: -200 N*m, damping: 20 N*m*s/rad,
                             rest: 0 rad}}
  - {joint: coverer_pivot, spring: {stiffness: 40 N*m/rad, preload: -15 N*m,
                                    damping: 2 N*m*s/rad, rest: 0 rad}}
  - {joint: press_wheel_arm_pivot, spring: {stiffness: 100 N*m/rad, preload: -40 N*m,
                                            damping: 5 N*m*s/rad, rest: 0 rad}}

# The loop the URDF tree cannot hold (multibody_settings.hpp): the coverer link's rear pin (the
# frame coverer_link_pin) turns on the press-wheel arm about y, so the discs follow the press
# wheel. With it the coverer and press-wheel springs act on one degree of freedom.
loops:
  - {joint: press_wheel_arm_coverer, link: press_wheel_arm, frame: coverer_link_pin,
     axis: [0, 1, 0]}

# End stops at every URDF <limit>: bare numbers, taken in the unit of the joint they act on
# (here revolute: N*m/rad and N*m*s/rad); the loader reads them without units.
stops: {stiffness: 1e6, damping: 2000}   # depth stop gives < 1 mm under working loads

drive: {joint: traction_x, speed: 1.11 m/s, ramp_time: 0.2 s}   # study: 0.75, 1.11, 1.47 m/s

# Spoon-wheel seed meter: cells around the metering wheel; the wheel turns at
# 2 pi v / (cells s) for ground speed v and plant spacing s (scenario plant_spacing).
seed_meter: {joint: metering_wheel_shaft, cells: 18}
