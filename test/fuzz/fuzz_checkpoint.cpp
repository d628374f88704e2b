// libFuzzer target: Simulation::load_checkpoint (dem/simulation.hpp) on the fuzz bytes as a file,
// whole or as a payload framed with a valid header and checksum (framed_file.hpp), then the
// Rayleigh time step of what it accepts (it reads every particle's material) and one step (it
// reads every list that the checkpoint restored). A DemError is the documented refusal; a crash,
// a sanitizer finding or any other exception is a finding.
#include <cstdint>

#include "framed_file.hpp"
#include "fuzz_input_file.hpp"
#include "virtual_planter/dem/dem_error.hpp"
#include "virtual_planter/dem/simulation.hpp"

namespace {

// Magic and version of the checkpoints that this build writes.
std::string checkpoint_prefix() {
  vp::dem::MaterialTable t;
  const int a = t.add_material(vp::dem::material_from_shear_modulus("soil", 2600.0, 1e6, 0.3));
  t.set_pair(a, a, vp::dem::MaterialPair{});
  vp::fuzz::InputFile file;
  vp::dem::Simulation(t, vp::dem::SimulationSettings{}).save_checkpoint(file.path());
  return vp::fuzz::frame_prefix_of(file.path());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string prefix = checkpoint_prefix();
  const std::string file = vp::fuzz::framed_file(data, size, prefix);
  const std::string& path =
      vp::fuzz::write_input(reinterpret_cast<const std::uint8_t*>(file.data()), file.size());
  try {
    vp::dem::Simulation sim = vp::dem::Simulation::load_checkpoint(path);
    sim.rayleigh_time_step();
    sim.step();
  } catch (const vp::dem::DemError&) {
  }
  return 0;
}
