// EEPA inside the engine: a sphere hits a wall and separates. With e = 1 there is no dashpot,
// so the force on the wall is the hysteretic EEPA force alone, and its largest pull must be
// f_min = -(3/2) pi dgamma sqrt(R* delta_p), delta_p = lambda_p^(1/n) delta_max (Thakur et al.
// 2014; eepa_normal_force.hpp). The energy lost in the cycle is the loop's area: the sphere
// leaves slower than it came, and a slower impact sticks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include "virtual_planter/dem/eepa_normal_force.hpp"
#include "virtual_planter/dem/simulation.hpp"

using vp::dem::Vec3;

namespace {

struct Impact {
  double delta_max = 0.0;   // m
  double max_pull = 0.0;    // N, largest upward force on the wall: the sphere pulling it
  double exit_speed = 0.0;  // m/s, +z after the contact; negative: still attached
};

Impact drop(double speed, double surface_energy) {
  vp::dem::MaterialTable t;
  const int soil = t.add_material(vp::dem::material_from_shear_modulus("soil", 2600.0, 1e6, 0.3));
  vp::dem::MaterialPair p;
  p.model = vp::dem::ContactModel::kEepa;
  p.restitution = 1.0;
  p.static_friction = 0.0;
  p.rolling_friction = 0.0;
  p.eepa.plasticity_ratio = 0.6;
  p.eepa.loading_exponent = 1.5;
  p.eepa.adhesion_exponent = 3.0;
  p.eepa.surface_energy = surface_energy;
  p.eepa.tangential_stiffness_multiplier = 0.67;
  t.set_pair(soil, soil, p);
  vp::dem::SimulationSettings s;
  s.domain_min = Vec3(-0.1, -0.1, -0.1);
  s.domain_max = Vec3(0.1, 0.1, 0.1);
  s.gravity = Vec3::Zero();
  s.time_step = 2e-7;
  vp::dem::Simulation sim(t, s);
  vp::dem::TriangleMesh plate;
  plate.vertices = {{-0.05, -0.05, 0}, {0.05, -0.05, 0}, {0.05, 0.05, 0}, {-0.05, 0.05, 0}};
  plate.triangles = {{0, 1, 2}, {0, 2, 3}};
  const int body = sim.add_mesh_body("plate", plate, soil);
  const double r = 0.004;
  sim.add_sphere(Vec3(0, 0, r + 1e-6), r, soil, Vec3(0, 0, -speed));
  Impact out;
  bool touched = false;
  for (int k = 0; k < 400000; ++k) {
    sim.begin_wrench_window();
    sim.step();
    const double gap = sim.particles().position[0].z() - r;
    out.delta_max = std::max(out.delta_max, -gap);
    out.max_pull = std::max(out.max_pull, sim.body_wrench(body).force.z());
    touched = touched || gap < 0.0;
    if (touched && gap > 1e-5) break;
  }
  out.exit_speed = sim.particles().velocity[0].z();
  return out;
}

}  // namespace

TEST(EepaContact, LargestPullOnTheWallIsTheSurfaceEnergyPull) {
  const double dgamma = 1.82, lambda_p = 0.6, r = 0.004;
  const Impact a = drop(0.5, dgamma);
  ASSERT_GT(a.delta_max, 0.0);
  ASSERT_GT(a.exit_speed, 0.0) << "the sphere should leave the wall at this speed";
  const double delta_p = std::pow(lambda_p, 1.0 / 1.5) * a.delta_max;
  const double f_min = -1.5 * M_PI * dgamma * std::sqrt(r * delta_p);
  // While adhering, the wall pulls the sphere down, so the sphere pulls the wall up (+z).
  EXPECT_NEAR(a.max_pull, -f_min, 0.01 * std::abs(f_min));
}

TEST(EepaContact, HysteresisDissipatesAndSlowImpactsStick) {
  const Impact fast = drop(0.5, 1.82);
  EXPECT_LT(fast.exit_speed, 0.5 * 0.999);  // plastic loop: less energy out than in
  const Impact no_adhesion = drop(0.5, 0.0);
  EXPECT_GT(no_adhesion.exit_speed, fast.exit_speed);  // adhesion takes more
  const Impact slow = drop(0.002, 1.82);
  EXPECT_LE(slow.exit_speed, 0.0) << "a slow adhesive impact should stick";
}

namespace {

struct PackRun {
  double kinetic_energy = 0.0;  // J, translational + rotational at the end
  double highest = 0.0;         // m, highest sphere centre after the first 0.1 s
  std::int64_t lost = 0;
};

// 300 soil spheres (r = 3 mm) settling in a 5 cm steel box, soil-soil EEPA with surface energy
// (the soil-soil and soil-steel sets of config/materials.yaml), one thread.
PackRun settle_pack(double dt, double duration) {
  vp::dem::MaterialTable t;
  const int soil = t.add_material(vp::dem::material_from_shear_modulus("soil", 2600.0, 1e6, 0.3));
  const int steel =
      t.add_material(vp::dem::material_from_shear_modulus("steel", 7850.0, 7e10, 0.3));
  vp::dem::MaterialPair ss;
  ss.model = vp::dem::ContactModel::kEepa;
  ss.restitution = 0.6;
  ss.static_friction = 0.6;
  ss.rolling_friction = 0.4;
  ss.eepa.plasticity_ratio = 0.5;
  ss.eepa.loading_exponent = 1.5;
  ss.eepa.adhesion_exponent = 3.0;
  ss.eepa.surface_energy = 1.0;
  ss.eepa.tangential_stiffness_multiplier = 0.67;
  t.set_pair(soil, soil, ss);
  vp::dem::MaterialPair sw = ss;
  sw.restitution = 0.5;
  sw.static_friction = 0.48;
  sw.rolling_friction = 0.05;
  sw.eepa.plasticity_ratio = 0.6;
  sw.eepa.surface_energy = 1.82;
  t.set_pair(soil, steel, sw);
  vp::dem::MaterialPair st;
  st.restitution = 0.5;
  st.static_friction = 0.3;
  t.set_pair(steel, steel, st);
  vp::dem::SimulationSettings s;
  s.domain_min = Vec3(-0.1, -0.1, -0.05);
  s.domain_max = Vec3(0.1, 0.1, 0.5);
  s.time_step = dt;
  vp::dem::Simulation sim(t, s);
  const double l = 0.05, h = 0.3;
  using vp::dem::rectangle_mesh;
  sim.add_mesh_body("floor", rectangle_mesh({0, 0, 0}, {l, 0, 0}, {0, l, 0}), steel);
  sim.add_mesh_body("x0", rectangle_mesh({0, 0, 0}, {0, 0, h}, {0, l, 0}), steel);
  sim.add_mesh_body("x1", rectangle_mesh({l, 0, 0}, {0, l, 0}, {0, 0, h}), steel);
  sim.add_mesh_body("y0", rectangle_mesh({0, 0, 0}, {l, 0, 0}, {0, 0, h}), steel);
  sim.add_mesh_body("y1", rectangle_mesh({0, l, 0}, {0, 0, h}, {l, 0, 0}), steel);
  // A 7 x 7 lattice, 6.8 mm pitch, jittered by a fixed pseudo-random sequence.
  const double r = 0.003, pitch = 0.0068;
  unsigned state = 1u;
  auto jitter = [&state]() {
    state = state * 1664525u + 1013904223u;
    return 6e-4 * (double(state >> 8) / double(1u << 24) - 0.5);
  };
  for (int n = 0; n < 300; ++n) {
    const int i = n % 7, j = (n / 7) % 7, k = n / 49;
    sim.add_sphere(
        Vec3(0.0045 + i * pitch + jitter(), 0.0045 + j * pitch + jitter(), 0.004 + k * pitch), r,
        soil);
  }
  PackRun out;
  const auto steps = std::int64_t(std::llround(0.01 / dt));
  for (double time = 0.0; time < duration - 1e-9; time += 0.01) {
    sim.step(steps);
    if (sim.time() < 0.1) continue;
    for (const Vec3& x : sim.particles().position) out.highest = std::max(out.highest, x.z());
  }
  const auto& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    out.kinetic_energy += 0.5 * p.mass[i] * p.velocity[i].squaredNorm() +
                          0.5 / p.inv_inertia[i] * p.omega[i].squaredNorm();
  out.lost = sim.lost_particles();
  return out;
}

}  // namespace

// An adhesive pack must come to rest. Before the friction load was bounded (eepa_normal_force.hpp)
// and the rolling torque capped (contact_law.hpp), the friction/rolling load of contacts whose
// delta_max lay just above the birth of the adhesive branch was up to 4e5 times the normal force;
// the chattering rolling torque then pumped energy: rotational KE 4e8 J at 0.4 s, spheres thrown
// out of the box (before: KE 3e7 J at dt 2e-5 s and 1e6 J at 1e-5 s after 0.6 s, spheres 20-28 cm
// up). Now the KE (initially 0, peak ~2e-4 J during the fall) is below 2e-5 J after 0.8 s at both
// time steps, and no sphere rises above the 4.5 cm initial top of the lattice after 0.1 s.
TEST(EepaContact, AdhesivePackComesToRestAtTwoTimeSteps) {
  for (double dt : {2e-5, 1e-5}) {
    const PackRun run = settle_pack(dt, 0.8);
    std::printf("dt %g s: KE %.3g J after 0.8 s, highest centre %.4f m, lost %lld\n", dt,
                run.kinetic_energy, run.highest, static_cast<long long>(run.lost));
    EXPECT_EQ(run.lost, 0) << "dt " << dt;
    EXPECT_LT(run.highest, 0.045) << "dt " << dt;
    EXPECT_LT(run.kinetic_energy, 2e-5) << "dt " << dt;
  }
}

// The batch kernel for n = 3/2 with chi = n or 2n (sqrt only) against the reference law per
// contact (eepa_normal_force.hpp, taken for every contact of a batch that holds one pair with
// another exponent): the same normal force, tangential force, rolling torque, spring and
// largest overlap to round-off, over virgin, loading, unloading and adhesive contacts of
// sphere-sized overlaps, with and without a constant pull-off, for chi = 1.5 and 3.
TEST(EepaContact, BatchKernelEqualsTheReferenceLaw) {
  vp::dem::MaterialTable t;
  const int a = t.add_material(vp::dem::material_from_shear_modulus("soil", 2600.0, 1e6, 0.3));
  const int b = t.add_material(vp::dem::material_from_shear_modulus("steel", 7800.0, 7e10, 0.3));
  std::vector<vp::dem::PairCoefficients> table;
  const double chis[] = {1.5, 3.0, 3.0, 2.5};  // the last one: the general path
  const double pulls[] = {0.0, 0.0, -2e-4, 0.0};
  for (int k = 0; k < 4; ++k) {
    vp::dem::MaterialPair p;
    p.model = vp::dem::ContactModel::kEepa;
    p.restitution = 0.5;
    p.static_friction = 0.6;
    p.rolling_friction = 0.3;
    p.eepa.plasticity_ratio = 0.5 + 0.05 * k;
    p.eepa.loading_exponent = 1.5;
    p.eepa.adhesion_exponent = chis[k];
    p.eepa.surface_energy = 1.0 + 0.3 * k;
    p.eepa.pull_off_force = pulls[k];
    p.eepa.tangential_stiffness_multiplier = 0.67;
    table.push_back(vp::dem::make_pair_coefficients(t.material(a), t.material(k % 2 ? b : a), p));
  }
  EXPECT_TRUE(table[0].eepa_fast && table[1].eepa_fast && table[2].eepa_fast);
  EXPECT_FALSE(table[3].eepa_fast);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  vp::dem::ContactBatch fast{}, general{};
  const int n = 240;
  int branches[3] = {0, 0, 0};
  for (vp::dem::ContactBatch* batch : {&fast, &general}) {
    rng.seed(7);
    for (int m = 0; m < n; ++m) {
      vp::dem::ContactBatch& c = *batch;
      c.pair[m] = m % 3;
      c.r_eff[m] = 0.001 + 0.003 * u(rng);
      c.m_eff[m] = 1e-4 * (0.5 + u(rng));
      c.i_eff[m] = 1e-10 * (0.5 + u(rng));
      const double dmax = 1e-7 * std::pow(1e3, u(rng));  // 0.1 to 100 um
      const int kind = m % 4;  // virgin, loading beyond dmax, unloading, deep unloading
      c.delta_max[m] = kind == 0 ? 0.0 : dmax;
      c.delta[m] = kind == 1   ? dmax * (1.0 + u(rng))
                   : kind == 2 ? dmax * (0.5 + 0.5 * u(rng))
                               : dmax * 0.5 * u(rng) + 1e-12;
      const Vec3 nrm = Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized();
      c.nx[m] = nrm.x();
      c.ny[m] = nrm.y();
      c.nz[m] = nrm.z();
      c.vx[m] = u(rng) - 0.5;
      c.vy[m] = u(rng) - 0.5;
      c.vz[m] = u(rng) - 0.5;
      c.wx[m] = u(rng) - 0.5;
      c.wy[m] = u(rng) - 0.5;
      c.wz[m] = u(rng) - 0.5;
      c.sx[m] = 1e-6 * (u(rng) - 0.5);
      c.sy[m] = 1e-6 * (u(rng) - 0.5);
      c.sz[m] = 1e-6 * (u(rng) - 0.5);
      if (batch == &fast) {
        double h = c.delta_max[m];
        const vp::dem::EepaLaw law =
            vp::dem::make_eepa_law(table[c.pair[m]].eepa, table[c.pair[m]].youngs_eff, c.r_eff[m]);
        ++branches[int(vp::dem::eepa_normal_force(law, c.delta[m], h).branch)];
      }
    }
    batch->count = n;
  }
  general.pair[n] = 3;  // one contact of the general pair sends the batch the reference way
  general.delta[n] = 1e-6;
  general.r_eff[n] = 0.002;
  general.m_eff[n] = 1e-4;
  general.i_eff[n] = 1e-10;
  general.nz[n] = 1.0;
  general.count = n + 1;
  vp::dem::evaluate_contacts(table, vp::dem::ContactModel::kEepa, 1e-5, fast);
  vp::dem::evaluate_contacts(table, vp::dem::ContactModel::kEepa, 1e-5, general);
  EXPECT_GT(branches[0], 20);
  EXPECT_GT(branches[1], 20);
  EXPECT_GT(branches[2], 5) << "adhesive contacts";
  auto near = [](double x, double y, const char* what, int m) {
    EXPECT_NEAR(x, y, 1e-11 * std::max(std::abs(y), 1e-6)) << what << " of contact " << m;
  };
  for (int m = 0; m < n; ++m) {
    near(fast.fn[m], general.fn[m], "normal force", m);
    near(fast.delta_max[m], general.delta_max[m], "delta_max", m);
    for (auto f :
         {&vp::dem::ContactBatch::tx, &vp::dem::ContactBatch::ty, &vp::dem::ContactBatch::tz,
          &vp::dem::ContactBatch::rx, &vp::dem::ContactBatch::ry, &vp::dem::ContactBatch::rz})
      near((fast.*f)[m], (general.*f)[m], "tangential force or rolling torque", m);
    for (auto f :
         {&vp::dem::ContactBatch::sx, &vp::dem::ContactBatch::sy, &vp::dem::ContactBatch::sz})
      EXPECT_NEAR((fast.*f)[m], (general.*f)[m], 1e-18) << "spring of contact " << m;
  }
}
