// libFuzzer target: read_stl (dem/triangle_mesh.hpp, binary and ASCII STL) on the fuzz bytes as
// a file, then the mesh check and the mass properties of every mesh it accepts. A MeshError is
// the documented refusal; a crash, a sanitizer finding or any other exception is a finding.
#include <cmath>
#include <cstdint>

#include "fuzz_input_file.hpp"
#include "virtual_planter/dem/triangle_mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace vp::dem;
  const std::string& path = vp::fuzz::write_input(data, size);
  for (const double scale : {1.0, 0.001}) {
    try {
      const TriangleMesh m = read_stl(path, scale);
      mesh_closed_and_oriented_problem(m);
      if (mesh_volume(m) != 0.0) {
        mesh_centroid(m);
        mesh_inertia_about_centroid(m, 7850.0);
      }
    } catch (const MeshError&) {
    }
  }
  return 0;
}
