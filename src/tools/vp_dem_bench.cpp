// vp_dem_bench [--threads N] [--model hm|eepa]: the peer benchmark cases of
// ../shared/bench/liggghts_dense_bed.in (hm, the default) and liggghts_dense_bed_eepa.in (eepa)
// with our DEM core. 51,450 spheres (d = 4 mm, 2500 kg/m^3, E = 5 MPa, nu = 0.3) on an fcc
// lattice (a = 5.657 mm) filling [2, 198] x [2, 198] x [2, 60] mm, settling under gravity in a
// 0.2 x 0.2 x 0.4 m box with a floor and four side walls; skin 1 mm, dt = 1e-5 s; 100 steps,
// then the timed 2000 steps.
//  hm:   Hertz-Mindlin with tangential history and CDT rolling friction (e = 0.5, mu = 0.5,
//        mu_r = 0.05) between spheres and with the walls.
//  eepa: EEPA (eepa_normal_force.hpp) with the parameters the peer's header maps to LIGGGHTS'
//        `model edinburgh`: lambda_p 0.5, n 1.5, chi 3, dgamma 1 J/m^2, f0 0, tangential
//        multiplier 0.67, e 0.6, mu 0.6, mu_r 0.4 (CDT) between spheres; the walls are EEPA
//        with the same law but, as LIGGGHTS' primitive walls, no adhesion (dgamma 0) and no
//        rolling friction.
// Prints throughput, peak memory and, for comparison with LIGGGHTS (compute reduce ave z,
// contact/atom, ke), the mean height, the mean number of particle-particle contacts per
// particle and the translational kinetic energy. The last line is "<number> particle-steps/s".
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "virtual_planter/dem/simulation.hpp"

using vp::dem::Vec3;

namespace {

double peak_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss);
}

// Hertz-Mindlin case: one material, the walls of the same.
vp::dem::MaterialTable hm_materials() {
  vp::dem::MaterialTable t;
  const int mat = t.add_material(vp::dem::material_from_youngs_modulus("bench", 2500.0, 5e6, 0.3));
  vp::dem::MaterialPair pair;
  pair.restitution = 0.5;
  pair.static_friction = 0.5;
  pair.rolling_friction = 0.05;
  t.set_pair(mat, mat, pair);
  return t;
}

// EEPA case (header): soil spheres, and a wall material of the same elastic constants whose
// pair with the soil has no adhesion and no rolling friction.
vp::dem::MaterialTable eepa_materials() {
  vp::dem::MaterialTable t;
  const int soil = t.add_material(vp::dem::material_from_youngs_modulus("soil", 2500.0, 5e6, 0.3));
  const int wall = t.add_material(vp::dem::material_from_youngs_modulus("wall", 2500.0, 5e6, 0.3));
  vp::dem::MaterialPair p;
  p.model = vp::dem::ContactModel::kEepa;
  p.restitution = 0.6;
  p.static_friction = 0.6;
  p.rolling_friction = 0.4;
  p.eepa.plasticity_ratio = 0.5;
  p.eepa.loading_exponent = 1.5;
  p.eepa.adhesion_exponent = 3.0;
  p.eepa.surface_energy = 1.0;
  p.eepa.pull_off_force = 0.0;
  p.eepa.tangential_stiffness_multiplier = 0.67;
  t.set_pair(soil, soil, p);
  p.rolling_friction = 0.0;
  p.eepa.surface_energy = 0.0;
  t.set_pair(soil, wall, p);
  t.set_pair(wall, wall, p);
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 1;
  std::string model = "hm";
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--threads" && k + 1 < argc) {
      threads = std::atoi(argv[++k]);
    } else if (a == "--model" && k + 1 < argc) {
      model = argv[++k];
    } else {
      std::cerr << "usage: vp_dem_bench [--threads N] [--model hm|eepa]\n";
      return 2;
    }
  }
  if (model != "hm" && model != "eepa") {
    std::cerr << "vp_dem_bench: --model must be hm or eepa (got '" << model << "')\n";
    return 2;
  }
  if (threads < 1 || threads > 256) {
    std::cerr << "vp_dem_bench: --threads must be in [1, 256]\n";
    return 2;
  }
  try {
    const vp::dem::MaterialTable materials = model == "eepa" ? eepa_materials() : hm_materials();
    const int mat = 0, wall = materials.size() - 1;

    vp::dem::SimulationSettings s;
    s.domain_min = Vec3(0.0, 0.0, 0.0);
    s.domain_max = Vec3(0.2, 0.2, 0.4);
    s.time_step = 1e-5;
    s.skin = 0.001;
    s.threads = threads;
    vp::dem::Simulation sim(materials, s);

    const double e = 0.01;  // walls overhang the box so no sphere meets a wall edge
    sim.add_mesh_body(
        "zplane", vp::dem::rectangle_mesh({-e, -e, 0}, {0.2 + 2 * e, 0, 0}, {0, 0.2 + 2 * e, 0}),
        wall);
    sim.add_mesh_body(
        "xplane0", vp::dem::rectangle_mesh({0, -e, -e}, {0, 0.2 + 2 * e, 0}, {0, 0, 0.4 + 2 * e}),
        wall);
    sim.add_mesh_body(
        "xplane1", vp::dem::rectangle_mesh({0.2, -e, -e}, {0, 0, 0.4 + 2 * e}, {0, 0.2 + 2 * e, 0}),
        wall);
    sim.add_mesh_body(
        "yplane0", vp::dem::rectangle_mesh({-e, 0, -e}, {0, 0, 0.4 + 2 * e}, {0.2 + 2 * e, 0, 0}),
        wall);
    sim.add_mesh_body(
        "yplane1", vp::dem::rectangle_mesh({-e, 0.2, -e}, {0.2 + 2 * e, 0, 0}, {0, 0, 0.4 + 2 * e}),
        wall);

    // fcc lattice points (i, j, k) a/2 with i + j + k even, inside the fill region.
    const double half = 0.005657 / 2.0;
    for (int i = 0; i * half <= 0.198; ++i)
      for (int j = 0; j * half <= 0.198; ++j)
        for (int k = 0; k * half <= 0.06; ++k) {
          if ((i + j + k) % 2 != 0) continue;
          const Vec3 x(i * half, j * half, k * half);
          if ((x.array() >= 0.002).all()) sim.add_sphere(x, 0.002, mat);
        }
    const std::int64_t n = std::int64_t(sim.particles().size());
    std::printf(
        "vp_dem_bench: %lld spheres, model %s, %d thread(s), dt %g s (%.3g of the Rayleigh step)\n",
        static_cast<long long>(n), model.c_str(), threads, s.time_step,
        s.time_step / sim.rayleigh_time_step());
    sim.step(100);
    const int timed = 2000;
    const auto t0 = std::chrono::steady_clock::now();
    for (int done = 0; done < timed; done += 500) {
      sim.step(500);
      const double el =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("  sim time %.4f s, step %d/%d, %.3g particle-steps/s, ETA %.1f s\n", sim.time(),
                  done + 500, timed, n * (done + 500) / el,
                  el / (done + 500) * (timed - done - 500));
      std::fflush(stdout);
    }
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    const auto& p = sim.particles();
    double z = 0.0, ke = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      z += p.position[i].z();
      ke += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
    }
    std::printf("timed: %lld particles x %d steps in %.4g s, %lld neighbour builds, %lld lost\n",
                static_cast<long long>(p.size()), timed, secs,
                static_cast<long long>(sim.neighbor_builds()),
                static_cast<long long>(sim.lost_particles()));
    std::printf("peak RSS %.0f kB\n", peak_rss_kb());
    std::printf("mean height %.8g m\n", z / p.size());
    std::printf("mean contacts per particle %.6g\n", 2.0 * sim.contact_count() / p.size());
    std::printf("translational kinetic energy %.8g J\n", ke);
    std::printf("%.6g particle-steps/s\n", double(p.size()) * timed / secs);
  } catch (const std::exception& ex) {
    std::cerr << "vp_dem_bench: " << ex.what() << "\n";
    return 1;
  }
  return 0;
}
