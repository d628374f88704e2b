// Simulation's sleeping particles (sleep_settings.hpp) and their retirement.
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "virtual_planter/dem/dem_error.hpp"
#include "virtual_planter/dem/simulation.hpp"

namespace vp::dem {

void Simulation::update_sleep() {
  const SleepSettings& z = settings_.sleep;
  ParticleStore& p = particles_;
  ClumpStore& c = clumps_;
  const NeighborList& nl = neighbors_;
  const std::int32_t n = std::int32_t(p.size());
  std::vector<Eigen::AlignedBox3d> boxes;  // the moving walls, grown by wake_distance
  for (const MeshBody& b : bodies_) {
    if (b.velocity.isZero(0.0) && b.omega.isZero(0.0)) continue;
    Eigen::AlignedBox3d box;
    for (const Vec3& v : b.world_vertices) box.extend(v);
    box.min().array() -= z.wake_distance;
    box.max().array() += z.wake_distance;
    boxes.push_back(box);
  }
  auto near = [&](const Vec3& x) {
    for (const auto& b : boxes)
      if (b.contains(x)) return true;
    return false;
  };
  auto frozen = [&](std::int32_t i) {
    const std::int32_t k = p.clump[i];
    return frozen_.contains(k < 0 ? p.position[i] : c.position[k]);
  };
  // wake_: bit 0 an awake particle that moves (faster than wake_speed, or farther than
  // `distance` from where its rest began), bit 1 a sleeper to wake.
  constexpr std::uint8_t kMoving = 1, kWake = 2;
  const double fast2 = z.wake_speed * z.wake_speed, far2 = z.distance * z.distance;
  auto moving = [&](std::int32_t i) {
    return p.velocity[i].squaredNorm() > fast2 ||
           (p.position[i] - p.rest_anchor[i]).squaredNorm() > far2;
  };
  wake_.assign(n, 0);
  for (std::int32_t i = 0; i < n; ++i)
    if (p.awake[i])
      wake_[i] = moving(i) ? kMoving : 0;
    else if (near(p.position[i]))
      wake_[i] = kWake;
  for (std::int32_t i = 0; i < n; ++i) {
    if (!evaluate_[i]) continue;  // asleep with sleeping partners only
    for (std::int64_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      const std::int32_t j = nl.partner[k];
      if ((wake_[i] & kMoving) && !p.awake[j]) wake_[j] |= kWake;
      if ((wake_[j] & kMoving) && !p.awake[i]) wake_[i] |= kWake;
    }
  }
  bool changed = false;
  std::vector<char> clump_wake(c.size(), 0);
  for (std::int32_t i = 0; i < n; ++i) {
    if (!(wake_[i] & kWake) || frozen(i)) continue;
    if (p.clump[i] >= 0) {
      clump_wake[p.clump[i]] = 1;
    } else {
      set_particle_sleeping(i, false);
      changed = true;
    }
  }
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!clump_wake[k] || !c.alive[k]) continue;
    set_clump_sleeping(k, false);
    changed = true;
  }

  const double dt_check = z.check_interval * settings_.time_step;
  auto restart = [&](std::int32_t i) {  // the rest begins again from here
    p.rest_time[i] = 0.0;
    p.rest_anchor[i] = p.position[i];
  };
  for (std::int32_t i = 0; i < n; ++i) {
    if (p.clump[i] >= 0 || !p.awake[i] || (wake_[i] & kWake)) continue;
    if (near(p.position[i]) || (wake_[i] & kMoving)) {
      restart(i);
      continue;
    }
    p.rest_time[i] += dt_check;
    if (p.rest_time[i] < z.time) continue;
    set_particle_sleeping(i, true);
    changed = true;
  }
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!c.alive[k] || !c.awake[k] || clump_wake[k]) continue;
    bool rest = true;
    for (std::int64_t m = c.member_offset[k]; m < c.member_offset[k + 1]; ++m) {
      const std::int32_t i = c.member[m];
      rest = rest && !near(p.position[i]) && !(wake_[i] & kMoving);
    }
    if (!rest) {
      c.rest_time[k] = 0.0;
      for (std::int64_t m = c.member_offset[k]; m < c.member_offset[k + 1]; ++m)
        restart(c.member[m]);
      continue;
    }
    c.rest_time[k] += dt_check;
    if (c.rest_time[k] < z.time) continue;
    set_clump_sleeping(k, true);
    changed = true;
  }
  if (changed) refresh_evaluation();
}

void Simulation::set_particle_sleeping(std::int32_t i, bool asleep) {
  ParticleStore& p = particles_;
  p.awake[i] = !asleep;
  p.rest_time[i] = 0.0;
  p.rest_anchor[i] = p.position[i];
  if (asleep) {
    p.velocity[i].setZero();
    p.omega[i].setZero();
  } else {  // it lacked its pairs with sleepers: one step of gravity only
    p.force[i].setZero();
    p.torque[i].setZero();
  }
}

void Simulation::set_clump_sleeping(std::size_t k, bool asleep) {
  ClumpStore& c = clumps_;
  c.awake[k] = !asleep;
  c.rest_time[k] = 0.0;
  if (asleep) {
    c.velocity[k].setZero();
    c.angular_momentum[k].setZero();
  } else {
    c.force[k].setZero();
    c.torque[k].setZero();
  }
  for (std::int64_t m = c.member_offset[k]; m < c.member_offset[k + 1]; ++m)
    set_particle_sleeping(c.member[m], asleep);
}

std::int64_t Simulation::set_sleeping(const Eigen::AlignedBox3d& box, bool asleep) {
  if (!settings_.sleep.enabled)
    throw DemError("set_sleeping: sleep is not enabled (SimulationSettings::sleep)");
  if (needs_build_) index_clump_members();  // clumps added since the last build
  ParticleStore& p = particles_;
  ClumpStore& c = clumps_;
  std::int64_t changed = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.clump[i] < 0 && bool(p.awake[i]) == asleep && box.contains(p.position[i])) {
      set_particle_sleeping(std::int32_t(i), asleep);
      ++changed;
    }
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c.alive[k] && bool(c.awake[k]) == asleep && box.contains(c.position[k])) {
      set_clump_sleeping(k, asleep);
      changed += c.member_offset[k + 1] - c.member_offset[k];
    }
  if (changed > 0 && !needs_build_) refresh_evaluation();
  return changed;
}

void Simulation::set_frozen_box(const Eigen::AlignedBox3d& box) {
  if (!settings_.sleep.enabled)
    throw DemError("set_frozen_box: sleep is not enabled (SimulationSettings::sleep)");
  frozen_ = box;
  if (!box.isEmpty()) set_sleeping(box, true);
}

void Simulation::refresh_evaluation() {
  const ParticleStore& p = particles_;
  const NeighborList& nl = neighbors_;
  const std::int32_t n = std::int32_t(p.size());
  evaluate_.assign(p.awake.begin(), p.awake.end());
  for (std::int32_t i = 0; i < n; ++i) {
    if (evaluate_[i]) continue;
    for (std::int64_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k)
      if (p.awake[nl.partner[k]]) {
        evaluate_[i] = 1;
        break;
      }
  }
  // A wall group of an awake particle (gather_wall) costs about kWallGroupCost list entries
  // (measured on the planter-in-soil case, docs/benchmarks.md).
  constexpr std::int64_t kWallGroupCost = 16;
  std::vector<std::int64_t> wall_work(n, 0);
  for (const WallContactList::Group& g : walls_.groups)
    if (p.awake[g.particle]) wall_work[g.particle] += kWallGroupCost;
  neighbors_.partition(evaluate_, wall_work, settings_.threads);
  walls_.split_ranges(neighbors_.range);
}

RetiredParticles Simulation::retire_sleeping(double x_max) {
  if (!settings_.sleep.enabled)
    throw DemError("retire_sleeping: sleep is not enabled (SimulationSettings::sleep)");
  ParticleStore& p = particles_;
  ClumpStore& c = clumps_;
  RetiredParticles out;
  retiring_.resize(p.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.clump[i] >= 0 || p.awake[i] || retiring_[i] || !(p.position[i].x() < x_max)) continue;
    retiring_[i] = 1;
    ++retiring_count_;
    out.id.push_back(p.id[i]);
    out.position.push_back(p.position[i]);
    out.radius.push_back(p.radius[i]);
    out.material.push_back(p.material[i]);
  }
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!c.alive[k] || c.awake[k] || !(c.position[k].x() < x_max)) continue;
    c.alive[k] = 0;
    for (std::int64_t m = c.member_offset[k]; m < c.member_offset[k + 1]; ++m) {
      retiring_[c.member[m]] = 1;
      ++retiring_count_;
    }
    out.clumps.push_back(int(k));
  }
  if (!out.id.empty() || !out.clumps.empty()) {
    needs_build_ = true;
    forces_valid_ = false;
  }
  return out;
}

std::int64_t Simulation::awake_count() const {
  std::int64_t n = 0;
  for (std::uint8_t a : particles_.awake) n += a;
  return n;
}

}  // namespace vp::dem
