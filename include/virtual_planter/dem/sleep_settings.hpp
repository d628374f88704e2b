// Sleeping particles: soil at rest away from the machine costs no particle-step (the island
// deactivation of rigid-body engines, e.g. Bullet's, applied per particle). SI units.
//
// Checked every check_interval steps (Simulation::step):
// - Falling asleep: a free sphere that stays within `distance` of the point where its rest began
//   and slower than wake_speed at every check for `time` seconds (a clump: every member sphere,
//   the clump as a whole), and that lies outside every moving wall's bounding box grown by
//   wake_distance, falls asleep: its velocity and angular velocity are set to zero and it is no
//   longer integrated. A displacement over a time, not a speed at one instant: a sphere of a
//   bed that carries the machine's vibration is never slow at every check, yet stays put.
// - Asleep: pairs of two sleeping particles are not evaluated and a sleeping particle's wall
//   contacts are not either; their contact histories stay in the lists unchanged (the particles
//   do not move, so nothing in them changes). A pair of an awake and a sleeping particle is
//   evaluated as usual: the sleeping one is a fixed support for the awake one.
// - Waking: at a check a sleeping particle wakes when it lies inside a moving wall's grown box
//   (a wall moves when its velocity or angular velocity is not zero), or when one of its
//   neighbour-list partners (within the skin, not only touching) is awake and moving: faster
//   than wake_speed, or farther than `distance` from where its rest began. A disturbance
//   spreads one neighbour per check (a 6 mm sphere per 20 steps of 3.75e-5 s is 8 m/s, faster
//   than anything the machine drives); an awake sphere pushing into a sleeper wakes it before
//   it has pressed `distance` into it. The sleeper resumes from rest with its stored contact
//   histories; its force of the current step is cleared (it lacked the pairs with its sleeping
//   neighbours), so it starts with one step of gravity only.
// Why the defaults: 0.3 mm in 30 ms (a mean drift below 10 mm/s) is 1/20 of the quick
// scenario's 6 mm spheres; a sphere released from rest falls 0.3 mm in 8 ms. On the quick
// scenario 0.1 mm in 50 ms kept 27 % more soil awake for the same draught (docs/benchmarks.md).
// 0.05 m/s is above the vibration speeds and far below the 1-3 m/s of soil the share throws;
// 30 mm around a moving wall is five sphere diameters of soil that wakes before the wall
// reaches it, the rest of what it pushes wakes as it moves.
#pragma once

namespace vp::dem {

struct SleepSettings {
  bool enabled = false;
  double distance = 3e-4;       // m, a particle within this of a point is at rest
  double time = 0.03;           // s at rest before it sleeps
  double wake_distance = 0.03;  // m around a moving wall's bounding box: no sleep there
  double wake_speed = 0.05;     // m/s, faster is moving
  int check_interval = 20;      // steps between checks
};

}  // namespace vp::dem
