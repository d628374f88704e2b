// Sleeping particles: soil at rest away from the machine costs no particle-step (the island
// deactivation of rigid-body engines, e.g. Bullet's, applied per particle). SI units.
//
// Checked every check_interval steps (Simulation::step):
// - Falling asleep: a free sphere whose speed |v| and rim speed |w| r stay below `speed` at every
//   check for `time` seconds (a clump: every member sphere, the clump as a whole), and that lies
//   outside every moving wall's bounding box grown by wake_distance, falls asleep: its velocity
//   and angular velocity are set to zero and it is no longer integrated.
// - Asleep: pairs of two sleeping particles are not evaluated and a sleeping particle's wall
//   contacts are not either; their contact histories stay in the lists unchanged (the particles
//   do not move, so nothing in them changes). A pair of an awake and a sleeping particle is
//   evaluated as usual: the sleeping one is a fixed support for the awake one.
// - Waking: at a check a sleeping particle wakes when it lies inside a moving wall's grown box
//   (a wall moves when its velocity or angular velocity is not zero), or when one of its
//   neighbour-list partners (within the skin, not only touching) is awake and moves faster than
//   wake_speed: a disturbance spreads one neighbour per check (a 6 mm sphere per 20 steps of
//   3.75e-5 s is 8 m/s, faster than anything the machine drives), and an awake support moving
//   away wakes what it carried before a gap opens. It resumes from rest with its stored
//   contact histories; its force of the current step is cleared (it lacked the pairs with its
//   sleeping neighbours), so it starts with one step of gravity only.
// Why the defaults: a settled EEPA bed's spheres move below 1 mm/s (measured on the quick
// scenario's bed, docs/benchmarks.md); a sphere released from rest passes 10 mm/s after 1 ms of
// free fall, so 10 mm/s held for 50 ms separates resting soil from soil that is still moving or
// falling; wake_speed twice the sleep speed keeps nearly resting awake spheres from waking their
// neighbours again and again; 0.1 m around a moving wall is several sphere layers beyond the
// soil a share or a wheel pushes before it (the bulge ahead of the share in the quick
// scenario is about 30 mm).
#pragma once

namespace vp::dem {

struct SleepSettings {
  bool enabled = false;
  double speed = 0.01;         // m/s, below it (|v| and |w| r) a particle is at rest
  double time = 0.05;          // s at rest before it sleeps
  double wake_distance = 0.1;  // m around a moving wall's bounding box: no sleep there
  double wake_speed = 0.02;    // m/s, an awake partner faster than this wakes a sleeper
  int check_interval = 20;     // steps between checks
};

}  // namespace vp::dem
