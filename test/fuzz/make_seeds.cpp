// fuzz_make_seeds OUT_DIR: the seed inputs of the binary fuzzers, written by the current code so
// that they follow its file formats (scripts/fuzz.sh runs it before fuzzing):
//   OUT_DIR/fuzz_checkpoint/  checkpoints of an empty and of a small running simulation
//                             (spheres, a clump, a moving wall, neighbour lists and contact
//                             histories), each whole and as a framed payload (framed_file.hpp)
//   OUT_DIR/fuzz_bed/         an empty and a three-sphere bed file, in the same two forms
//   OUT_DIR/fuzz_coupling_msg/ serialized BodyStates and BodyWrenches (two bodies, a release)
#include <ros/serialization.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

#include "framed_file.hpp"
#include "virtual_planter/dem/simulation.hpp"
#include "virtual_planter/dem/soil_bed.hpp"
#include "virtual_planter/ros/conversions.hpp"

namespace fs = std::filesystem;
using vp::dem::Vec3;

namespace {

void write(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
  if (!out.flush()) throw std::runtime_error(path.string() + ": cannot write");
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The file at `file` as the two fuzz inputs of framed_file.hpp: "<stem>_file" and
// "<stem>_payload"; removes `file`.
void write_framed(const fs::path& file, const fs::path& dir, const std::string& stem) {
  const std::string bytes = read(file);
  fs::remove(file);
  write(dir / (stem + "_file"), std::string(1, '\0') + bytes);
  const std::size_t payload = bytes.size() - vp::fuzz::kFrameHeader - vp::fuzz::kFrameChecksum;
  write(dir / (stem + "_payload"),
        std::string(1, '\1') + bytes.substr(vp::fuzz::kFrameHeader, payload));
}

vp::dem::Simulation small_run(int threads) {
  vp::dem::MaterialTable t;
  const int soil = t.add_material(vp::dem::material_from_shear_modulus("soil", 2600.0, 1e6, 0.3));
  const int seed = t.add_material(vp::dem::material_from_shear_modulus("maize", 1200.0, 1e7, 0.4));
  vp::dem::MaterialPair eepa;
  eepa.model = vp::dem::ContactModel::kEepa;
  eepa.eepa.plasticity_ratio = 0.5;
  eepa.eepa.surface_energy = 1.0;
  t.set_pair(soil, soil, eepa);
  t.set_pair(soil, seed, vp::dem::MaterialPair{});
  t.set_pair(seed, seed, vp::dem::MaterialPair{});
  vp::dem::SimulationSettings s;
  s.domain_min = Vec3(0, 0, -0.01);
  s.domain_max = Vec3(0.03, 0.03, 0.05);
  s.time_step = 2e-5;
  s.threads = threads;
  s.parallel_min_particles = 0;
  vp::dem::Simulation sim(t, s);
  sim.add_mesh_body("floor", vp::dem::rectangle_mesh({0, 0, 0}, {0.03, 0, 0}, {0, 0.03, 0}), soil);
  const int pusher = sim.add_mesh_body(
      "pusher", vp::dem::rectangle_mesh({0, 0, 0}, {0, 0.03, 0}, {0, 0, 0.03}), soil);
  sim.set_body_state(pusher, Vec3(0.001, 0, 0), Eigen::Quaterniond::Identity(), Vec3(0.05, 0, 0),
                     Vec3::Zero());
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      sim.add_sphere(Vec3(0.008 + 0.0039 * i, 0.01 + 0.0039 * j, 0.0019), 0.002, soil);
  sim.add_clump({Vec3(-0.002, 0, 0), Vec3(0.002, 0, 0)}, {0.002, 0.002}, 4e-5,
                Vec3(1e-10, 2e-10, 2e-10), seed, Vec3(0.02, 0.02, 0.006),
                Eigen::Quaterniond::Identity());
  sim.step(20);
  return sim;
}

template <typename M>
std::string serialized(const M& m) {
  std::string bytes(ros::serialization::serializationLength(m), '\0');
  ros::serialization::OStream out(reinterpret_cast<std::uint8_t*>(bytes.data()),
                                  static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::serialize(out, m);
  return bytes;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_make_seeds OUT_DIR\n";
    return 2;
  }
  try {
    const fs::path out = argv[1];
    const fs::path ckp = out / "fuzz_checkpoint", bed = out / "fuzz_bed",
                   msg = out / "fuzz_coupling_msg";
    for (const fs::path& d : {ckp, bed, msg}) fs::create_directories(d);

    vp::dem::MaterialTable one;
    const int a = one.add_material(vp::dem::material_from_shear_modulus("soil", 2600.0, 1e6, 0.3));
    one.set_pair(a, a, vp::dem::MaterialPair{});
    vp::dem::Simulation(one, vp::dem::SimulationSettings{}).save_checkpoint(ckp / "tmp");
    write_framed(ckp / "tmp", ckp, "empty");
    small_run(1).save_checkpoint(ckp / "tmp");
    write_framed(ckp / "tmp", ckp, "run_1_thread");
    small_run(2).save_checkpoint(ckp / "tmp");
    write_framed(ckp / "tmp", ckp, "run_2_threads");

    vp::dem::save_bed(bed / "tmp", vp::dem::SoilBed{});
    write_framed(bed / "tmp", bed, "empty");
    vp::dem::SoilBed b;
    b.params.length = b.params.width = b.params.depth = 0.01;
    b.params.size.mean_radius = 0.002;
    b.material = vp::dem::material_from_shear_modulus("soil", 2600.0, 1e6, 0.3);
    b.position = {Vec3(0.002, 0, -0.002), Vec3(0.006, 0, -0.002), Vec3(0.004, 0.003, -0.005)};
    b.radius = {0.002, 0.002, 0.0021};
    vp::dem::save_bed(bed / "tmp", b);
    write_framed(bed / "tmp", bed, "three_spheres");

    vp::coupling::StepStates s;
    s.step = 3;
    s.time = 1.5e-3;
    s.duration = 5e-4;
    s.bodies = {{"furrower", Vec3(0.1, 0, 0.02), Eigen::Quaterniond::Identity(), Vec3(1.11, 0, 0),
                 Vec3::Zero()},
                {"press_wheel", Vec3(-0.4, 0, 0.1), Eigen::Quaterniond(0.9, 0, 0.1, 0).normalized(),
                 Vec3(1.11, 0, 0), Vec3(0, 3.2, 0)}};
    s.releases = {{1.6e-3, 7, "horse_tooth", Vec3(0, 0, 0.05), Eigen::Quaterniond::Identity(),
                   Vec3(1.0, 0, -1.5), Vec3::Zero()}};
    write(msg / "body_states", serialized(vp::ros_io::to_msg(s)));
    write(msg / "body_states_empty", serialized(virtual_planter::BodyStates{}));
    vp::coupling::StepWrenches w;
    w.step = 3;
    w.end_time = 2e-3;
    w.bodies = {{"furrower", Vec3(-12.5, 0.3, 40.0), Vec3(0.1, -2.0, 0)},
                {"press_wheel", Vec3(-3.0, 0, 150.0), Vec3(0, 0.5, 0)}};
    write(msg / "body_wrenches", serialized(vp::ros_io::to_msg(w)));
    write(msg / "body_wrenches_empty", serialized(virtual_planter::BodyWrenches{}));
  } catch (const std::exception& e) {
    std::cerr << "fuzz_make_seeds: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
