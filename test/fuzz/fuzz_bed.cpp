// libFuzzer target: load_bed (dem/soil_bed.hpp, the cached soil-bed files) on the fuzz bytes as a
// file, whole or as a payload framed with a valid header and checksum (framed_file.hpp). A
// DemError is the documented refusal; a crash, a sanitizer finding or any other exception is a
// finding.
#include <cstdint>

#include "framed_file.hpp"
#include "fuzz_input_file.hpp"
#include "virtual_planter/dem/dem_error.hpp"
#include "virtual_planter/dem/soil_bed.hpp"

namespace {

// Magic and version of the bed files that this build writes.
std::string bed_prefix() {
  vp::fuzz::InputFile file;
  vp::dem::save_bed(file.path(), vp::dem::SoilBed{});
  return vp::fuzz::frame_prefix_of(file.path());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string prefix = bed_prefix();
  const std::string file = vp::fuzz::framed_file(data, size, prefix);
  const std::string& path =
      vp::fuzz::write_input(reinterpret_cast<const std::uint8_t*>(file.data()), file.size());
  try {
    vp::dem::load_bed(path);
  } catch (const vp::dem::DemError&) {
  }
  return 0;
}
