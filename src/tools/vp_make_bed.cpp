// vp_make_bed SCENARIO.yaml [--output DIR] [--cache DIR]
// Makes (or loads from the cache) the settled soil bed of a scenario's soil bin, then writes it
// for ParaView (DIR/bed.vtp) with a copy of the inputs (DIR/inputs/). The bed is generated once
// per parameter set (soil_bed.hpp) and loaded afterwards. Progress (sim time, elapsed) on the
// console, then the bed's size, density and porosity and the spheres lost while it was made
// (lost_particles.hpp, a WARNING when not zero); exit 1 with the error for bad input.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>

#include "virtual_planter/dem/lost_particles.hpp"
#include "virtual_planter/dem/material_config.hpp"
#include "virtual_planter/dem/soil_bed.hpp"
#include "virtual_planter/dem/vtk_writer.hpp"
#include "virtual_planter/sowing/scenario.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  std::string scenario_path, output = "output/bed";
  const char* home = std::getenv("HOME");
  std::string cache = std::string(home ? home : ".") + "/.cache/virtual_planter/beds";
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--output" && k + 1 < argc) {
      output = argv[++k];
    } else if (a == "--cache" && k + 1 < argc) {
      cache = argv[++k];
    } else if (scenario_path.empty() && a.rfind("--", 0) != 0) {
      scenario_path = a;
    } else {
      std::cerr << "usage: vp_make_bed SCENARIO.yaml [--output DIR] [--cache DIR]\n";
      return 2;
    }
  }
  if (scenario_path.empty()) {
    std::cerr << "usage: vp_make_bed SCENARIO.yaml [--output DIR] [--cache DIR]\n";
    return 2;
  }
  try {
    const vp::sowing::Scenario s = vp::sowing::load_scenario_file(scenario_path);
    const vp::dem::MaterialTable materials = vp::dem::load_materials_file(s.materials_file);
    int soil = 0;
    try {
      soil = materials.index("soil");
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(s.materials_file + ": the soil bin needs a material named 'soil' (" +
                               e.what() + ")");
    }
    vp::dem::BedParameters p;
    p.length = s.soil_bin.length;
    p.width = s.soil_bin.width;
    p.depth = s.soil_bin.soil_depth;
    p.size = {s.soil_bin.particle_radius, s.soil_bin.radius_spread};
    p.material = soil;
    p.seed = std::uint64_t(s.random_seed);
    p.threads = int(s.threads);
    const auto t0 = std::chrono::steady_clock::now();
    auto elapsed = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    const vp::dem::SoilBed bed =
        vp::dem::cached_bed(cache, materials, p, [&](const std::string& line) {
          std::cout << "  " << line << " [" << elapsed() << " s elapsed]" << std::endl;
        });
    const double secs = elapsed();
    std::cout << "bed: " << bed.position.size() << " spheres, " << p.length << " x " << p.width
              << " x " << p.depth << " m, bulk density " << bed.bulk_density << " kg/m^3, porosity "
              << bed.porosity << ", ready in " << secs << " s\n"
              << vp::dem::lost_particles_line("bed making", bed.lost_particles) << "\n";

    fs::create_directories(fs::path(output) / "inputs");
    fs::copy_file(scenario_path, fs::path(output) / "inputs" / fs::path(scenario_path).filename(),
                  fs::copy_options::overwrite_existing);
    fs::copy_file(s.materials_file,
                  fs::path(output) / "inputs" / fs::path(s.materials_file).filename(),
                  fs::copy_options::overwrite_existing);
    vp::dem::ParticleStore store;
    for (std::size_t i = 0; i < bed.position.size(); ++i) {
      const double r = bed.radius[i];
      store.push_back(bed.position[i], vp::dem::Vec3::Zero(), vp::dem::Vec3::Zero(), r,
                      bed.material.density * 4.0 / 3.0 * M_PI * r * r * r, soil, std::int64_t(i));
    }
    const std::string vtp = (fs::path(output) / "bed.vtp").string();
    vp::dem::write_particles_vtp(vtp, store, 0.0, vp::dem::VtkEncoding::kAppendedRaw);
    std::cout << "wrote " << vtp << " and " << (fs::path(output) / "inputs").string() << "/\n";
  } catch (const std::exception& e) {
    std::cerr << "vp_make_bed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
