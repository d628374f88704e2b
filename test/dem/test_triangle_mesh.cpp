// Triangle meshes: STL round trips, ASCII reading and welding, every read error, closedness
// and orientation checks, and mass properties against analytic values.
#include "virtual_planter/dem/triangle_mesh.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <utility>

namespace {

using vp::dem::MeshError;
using vp::dem::TriangleMesh;
using V = Eigen::Vector3d;

// ---- helpers ----

// A unique file name in the test temporary directory.
std::string temp_path(const std::string& suffix) {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir(testing::TempDir());
  return (dir / ("vp_mesh_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
                 std::to_string(static_cast<long>(getpid())) + "_" + suffix))
      .string();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Axis-aligned box [origin, origin + size], 8 vertices (index i + 2 j + 4 k), 12 triangles.
TriangleMesh box(const V& size, const V& origin = V::Zero()) {
  TriangleMesh m;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) m.vertices.push_back(origin + V(i, j, k).cwiseProduct(size));
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

TriangleMesh unit_tetrahedron() {
  TriangleMesh m;
  m.vertices = {V(0, 0, 0), V(1, 0, 0), V(0, 1, 0), V(0, 0, 1)};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

// |x| + |y| + |z| <= 1.
TriangleMesh octahedron() {
  TriangleMesh m;
  m.vertices = {V(1, 0, 0), V(-1, 0, 0), V(0, 1, 0), V(0, -1, 0), V(0, 0, 1), V(0, 0, -1)};
  for (int sx = 0; sx < 2; ++sx)
    for (int sy = 0; sy < 2; ++sy)
      for (int sz = 0; sz < 2; ++sz) {
        const int x = sx, y = 2 + sy, z = 4 + sz;
        if ((sx + sy + sz) % 2 == 0)
          m.triangles.push_back({x, y, z});
        else
          m.triangles.push_back({x, z, y});
      }
  return m;
}

// Octahedron subdivided `levels` times and projected on the unit sphere, coordinates rounded to
// float so that a binary STL stores them exactly.
TriangleMesh icosphere(int levels) {
  TriangleMesh m = octahedron();
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int i, int j) {
      const auto key = std::make_pair(std::min(i, j), std::max(i, j));
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      m.vertices.push_back((0.5 * (m.vertices[i] + m.vertices[j])).normalized());
      return mid[key] = static_cast<int>(m.vertices.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& t : m.triangles) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      next.push_back({t[0], ab, ca});
      next.push_back({ab, t[1], bc});
      next.push_back({ca, bc, t[2]});
      next.push_back({ab, bc, ca});
    }
    m.triangles = next;
  }
  // Through a volatile float: GCC 12.2 at -O2 miscompiles the plain double(float(x)) round
  // trip on adjacent components (the SLP vectorizer drops the conversion pair).
  for (auto& v : m.vertices)
    for (int k = 0; k < 3; ++k) {
      volatile float f = static_cast<float>(v[k]);
      v[k] = f;
    }
  return m;
}

// Vertices renumbered in order of first appearance in the triangles (what read_stl returns).
TriangleMesh canonical(const TriangleMesh& m) {
  TriangleMesh out;
  std::map<int, int> renumber;
  for (const auto& t : m.triangles) {
    std::array<int, 3> n;
    for (int k = 0; k < 3; ++k) {
      const auto [it, inserted] = renumber.emplace(t[k], static_cast<int>(out.vertices.size()));
      if (inserted) out.vertices.push_back(m.vertices[t[k]]);
      n[k] = it->second;
    }
    out.triangles.push_back(n);
  }
  return out;
}

TriangleMesh transformed(const TriangleMesh& m, const Eigen::Matrix3d& r, const V& t) {
  TriangleMesh out = m;
  for (auto& v : out.vertices) v = r * v + t;
  return out;
}

void expect_same_mesh(const TriangleMesh& a, const TriangleMesh& b) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i)
    EXPECT_EQ(a.vertices[i], b.vertices[i]) << "vertex " << i;
  for (std::size_t i = 0; i < a.triangles.size(); ++i)
    EXPECT_EQ(a.triangles[i], b.triangles[i]) << "triangle " << i;
}

// ASCII STL of a mesh, with a chosen line ending.
std::string to_ascii(const TriangleMesh& m, const std::string& eol = "\n") {
  std::string s = "solid test" + eol;
  char buf[200];
  for (const auto& t : m.triangles) {
    s += "  facet normal 0 0 0" + eol + "    outer loop" + eol;
    for (int k = 0; k < 3; ++k) {
      const V& v = m.vertices[t[k]];
      std::snprintf(buf, sizeof buf, "      vertex %.17g %.17g %.17g", v.x(), v.y(), v.z());
      s += buf + eol;
    }
    s += "    endloop" + eol + "  endfacet" + eol;
  }
  return s + "endsolid test" + eol;
}

// Reads `path` expecting a MeshError whose message starts with the path and contains each of
// `parts`.
void expect_read_error(const std::string& path, std::initializer_list<const char*> parts,
                       double scale = 1.0) {
  try {
    vp::dem::read_stl(path, scale);
    ADD_FAILURE() << "no MeshError for " << path;
  } catch (const MeshError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
    for (const char* p : parts) EXPECT_NE(what.find(p), std::string::npos) << what;
  }
}

constexpr const char* kSquare =
    "solid square\n"
    "  facet normal 0 0 1\n"
    "    outer loop\n"
    "      vertex 0 0 0\n"
    "      vertex 1 0 0\n"
    "      vertex 1 1 0\n"
    "    endloop\n"
    "  endfacet\n"
    "  facet normal 0 0 1\n"
    "    outer loop\n"
    "      vertex 0 0 0\n"
    "      vertex 1 1 0\n"
    "      vertex 0 1 0\n"
    "    endloop\n"
    "  endfacet\n"
    "endsolid square\n";

// Two ASCII facets; the second one's vertices are given.
std::string two_facets(const std::string& v0, const std::string& v1, const std::string& v2) {
  return "solid t\n"
         "facet normal 0 0 1\nouter loop\n"
         "vertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
         "endloop\nendfacet\n"
         "facet normal 0 0 1\nouter loop\n"
         "vertex " +
         v0 + "\nvertex " + v1 + "\nvertex " + v2 + "\n" +
         "endloop\nendfacet\n"
         "endsolid t\n";
}

// ---- round trips ----

TEST(TriangleMesh, BinaryRoundTripCubeTetrahedronSphere) {
  const TriangleMesh meshes[] = {box(V(1, 1, 1)), unit_tetrahedron(), octahedron(), icosphere(3)};
  int n = 0;
  for (const TriangleMesh& m : meshes) {
    const std::string path = temp_path(std::to_string(n++) + ".stl");
    vp::dem::write_stl_binary(path, m);
    const std::string bytes = read_bytes(path);
    ASSERT_EQ(bytes.size(), 84 + 50 * m.triangles.size());
    EXPECT_EQ(bytes.compare(0, 16, std::string("virtual_planter\0", 16)), 0);
    const TriangleMesh back = vp::dem::read_stl(path);
    expect_same_mesh(back, canonical(m));
    EXPECT_EQ(vp::dem::mesh_closed_and_oriented_problem(back), "");
    // Deterministic: writing the mesh read back gives the same bytes.
    const std::string again = temp_path(std::to_string(n) + "_again.stl");
    vp::dem::write_stl_binary(again, back);
    EXPECT_EQ(read_bytes(again), bytes);
    std::filesystem::remove(path);
    std::filesystem::remove(again);
  }
}

TEST(TriangleMesh, BinaryStoresUnitNormalsAndZeroAttribute) {
  const std::string path = temp_path("n.stl");
  vp::dem::write_stl_binary(path, unit_tetrahedron());
  const std::string bytes = read_bytes(path);
  ASSERT_EQ(bytes.size(), 84u + 4 * 50);
  std::uint32_t count;
  std::memcpy(&count, bytes.data() + 80, 4);
  EXPECT_EQ(count, 4u);
  // Triangle 3 is the slanted face (1, 2, 3): normal (1, 1, 1) / sqrt(3).
  float normal[3];
  std::memcpy(normal, bytes.data() + 84 + 3 * 50, 12);
  for (float c : normal) EXPECT_EQ(c, static_cast<float>(1.0 / std::sqrt(3.0)));
  // Triangle 0 is (0, 2, 1) in z = 0: normal (0, 0, -1).
  std::memcpy(normal, bytes.data() + 84, 12);
  EXPECT_EQ(normal[0], 0.0f);
  EXPECT_EQ(normal[1], 0.0f);
  EXPECT_EQ(normal[2], -1.0f);
  for (int t = 0; t < 4; ++t) {
    EXPECT_EQ(bytes[84 + 50 * t + 48], '\0');
    EXPECT_EQ(bytes[84 + 50 * t + 49], '\0');
  }
  std::filesystem::remove(path);
}

TEST(TriangleMesh, BinaryWithSolidHeaderIsReadAsBinary) {
  const std::string path = temp_path("solid.stl");
  vp::dem::write_stl_binary(path, box(V(1, 1, 1)), "solid cube exported by a CAD tool");
  const TriangleMesh back = vp::dem::read_stl(path);
  expect_same_mesh(back, canonical(box(V(1, 1, 1))));
  std::filesystem::remove(path);
}

TEST(TriangleMesh, ScaleMultipliesCoordinates) {
  const std::string path = temp_path("mm.stl");
  const TriangleMesh mm = box(V(140, 20, 35), V(-70, 5, 0));  // a part in millimetres
  vp::dem::write_stl_binary(path, mm);
  const TriangleMesh m = vp::dem::read_stl(path, 0.001);
  const TriangleMesh expected = canonical(mm);
  ASSERT_EQ(m.vertices.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(m.vertices[i], expected.vertices[i] * 0.001);
  EXPECT_NEAR(vp::dem::mesh_volume(m), 0.140 * 0.020 * 0.035, 1e-18);
  std::filesystem::remove(path);
}

// ---- ASCII ----

TEST(TriangleMesh, AsciiSquareIsWelded) {
  const std::string path = temp_path("square.stl");
  write_text(path, kSquare);
  const TriangleMesh m = vp::dem::read_stl(path);
  ASSERT_EQ(m.vertices.size(), 4u);
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.vertices[0], V(0, 0, 0));
  EXPECT_EQ(m.vertices[1], V(1, 0, 0));
  EXPECT_EQ(m.vertices[2], V(1, 1, 0));
  EXPECT_EQ(m.vertices[3], V(0, 1, 0));
  EXPECT_EQ(m.triangles[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(m.triangles[1], (std::array<int, 3>{0, 2, 3}));
  // A square is open.
  EXPECT_NE(vp::dem::mesh_closed_and_oriented_problem(m).find("open boundary"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(TriangleMesh, AsciiCubeWithCrLfMatchesBinary) {
  const TriangleMesh cube = box(V(0.5, 0.25, 2.0), V(-1.0, 3.0, 0.125));
  const std::string ascii = temp_path("cube_ascii.stl");
  write_text(ascii, to_ascii(cube, "\r\n"));
  const TriangleMesh m = vp::dem::read_stl(ascii);
  expect_same_mesh(m, canonical(cube));
  EXPECT_EQ(vp::dem::mesh_closed_and_oriented_problem(m), "");
  EXPECT_DOUBLE_EQ(vp::dem::mesh_volume(m), 0.25);
  std::filesystem::remove(ascii);
}

TEST(TriangleMesh, AsciiAcceptsExponentsNamelessSolidAndSeveralSolids) {
  const std::string path = temp_path("multi.stl");
  write_text(path,
             "solid\n facet normal 0 0 -1.0e+00\n outer loop\n vertex 0 0 0\n"
             " vertex 0.0e0 1E0 0\n vertex +1 0 0\n endloop\n endfacet\nendsolid\n"
             "solid second part\n facet normal 0 0 1\n outer loop\n vertex 0 0 0\n"
             " vertex 1 0 0\n vertex 0 0 1\n endloop\n endfacet\nendsolid second part\n");
  const TriangleMesh m = vp::dem::read_stl(path);
  ASSERT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.triangles[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(m.triangles[1], (std::array<int, 3>{0, 2, 3}));
  EXPECT_EQ(m.vertices[1], V(0, 1, 0));
  std::filesystem::remove(path);
}

// Open meshes and inconsistent winding are read as they are: a DEM wall is two-sided (the
// contact normal points from the closest point on the triangle to the sphere centre, whatever
// the vertex order), so a thin plate (one layer of triangles) or a mesh with a flipped triangle
// is a legal wall; only the mass properties of a part (mesh_volume and friends, used when the
// planter's parts are generated) need a closed, outward mesh, and
// mesh_closed_and_oriented_problem() says what is wrong with one.
TEST(TriangleMesh, OpenAndInconsistentlyWoundMeshesAreRead) {
  const std::string path = temp_path("plate.stl");
  TriangleMesh plate = vp::dem::rectangle_mesh(V::Zero(), V(0.2, 0, 0), V(0, 0.1, 0));
  std::swap(plate.triangles[1][1], plate.triangles[1][2]);  // the second triangle faces -z
  vp::dem::write_stl_binary(path, plate);
  const TriangleMesh m = vp::dem::read_stl(path);
  EXPECT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.triangles[1], (std::array<int, 3>{0, 3, 2}));  // the order of the file
  EXPECT_NE(vp::dem::mesh_closed_and_oriented_problem(m).find("open boundary"), std::string::npos);

  TriangleMesh flipped = box(V(1, 1, 1));
  std::swap(flipped.triangles[5][1], flipped.triangles[5][2]);
  write_text(path, to_ascii(flipped));
  const TriangleMesh f = vp::dem::read_stl(path);
  EXPECT_EQ(f.triangles.size(), 12u);
  EXPECT_NE(vp::dem::mesh_closed_and_oriented_problem(f).find("inconsistent orientation"),
            std::string::npos);
  std::filesystem::remove(path);
}

// ---- read errors ----

TEST(TriangleMeshErrors, MissingFile) {
  expect_read_error(temp_path("does_not_exist.stl"), {"cannot open file"});
}

TEST(TriangleMeshErrors, UnreadableFile) {
  const std::string dir = temp_path("a_directory.stl");
  std::filesystem::create_directory(dir);
  expect_read_error(dir, {"cannot read file", "not a regular file"});
  std::filesystem::remove(dir);
  if (geteuid() != 0) {  // root reads files regardless of their permissions
    const std::string path = temp_path("no_permission.stl");
    write_text(path, kSquare);
    std::filesystem::permissions(path, std::filesystem::perms::none);
    expect_read_error(path, {"cannot open file"});
    std::filesystem::remove(path);
  }
}

TEST(TriangleMeshErrors, EmptyFile) {
  const std::string path = temp_path("empty.stl");
  write_text(path, "");
  expect_read_error(path, {"empty file"});
  std::filesystem::remove(path);
}

TEST(TriangleMeshErrors, TruncatedAndOversizedBinary) {
  const std::string good = temp_path("good.stl");
  vp::dem::write_stl_binary(good, box(V(1, 1, 1)));
  const std::string bytes = read_bytes(good);
  ASSERT_EQ(bytes.size(), 684u);

  const std::string truncated = temp_path("truncated.stl");
  write_text(truncated, bytes.substr(0, 674));
  expect_read_error(truncated,
                    {"truncated binary STL", "12 triangles", "684 bytes", "file has 674 bytes"});

  const std::string oversized = temp_path("oversized.stl");
  write_text(oversized, bytes + std::string(7, '\0'));
  expect_read_error(oversized, {"oversized binary STL", "12 triangles", "691 bytes"});

  const std::string tiny = temp_path("tiny.stl");
  write_text(tiny, bytes.substr(0, 50));
  expect_read_error(tiny, {"truncated binary STL", "50 bytes", "84-byte header"});

  // Same with a header starting with "solid": still reported as a binary size problem.
  const std::string solid = temp_path("solid_truncated.stl");
  vp::dem::write_stl_binary(solid, box(V(1, 1, 1)), "solid binary");
  write_text(solid, read_bytes(solid).substr(0, 600));
  expect_read_error(solid, {"truncated binary STL", "file has 600 bytes"});

  for (const auto& p : {good, truncated, oversized, tiny, solid}) std::filesystem::remove(p);
}

TEST(TriangleMeshErrors, AsciiSyntaxErrorNamesLine) {
  const std::string path = temp_path("syntax.stl");
  std::string text = kSquare;
  text.replace(text.find("vertex 1 0 0"), 6, "vertx");
  write_text(path, text);
  expect_read_error(path, {"syntax error", "line 5", "expected 'vertex'", "'vertx'"});

  write_text(path, two_facets("0 0 0", "1 zero 0", "0 1 0"));
  expect_read_error(path, {"syntax error", "line 12", "expected a number", "'zero'"});

  const std::string cut = std::string(kSquare).substr(0, std::string(kSquare).find("endloop"));
  write_text(path, cut);
  expect_read_error(path, {"syntax error", "expected 'endloop'", "end of file"});

  write_text(path, std::string(kSquare) + "garbage\n");
  expect_read_error(path, {"syntax error", "line 17", "'garbage'"});
  std::filesystem::remove(path);
}

TEST(TriangleMeshErrors, ZeroTriangles) {
  const std::string ascii = temp_path("zero_ascii.stl");
  write_text(ascii, "solid nothing\nendsolid nothing\n");
  expect_read_error(ascii, {"no triangles"});

  const std::string binary = temp_path("zero_binary.stl");
  vp::dem::write_stl_binary(binary, TriangleMesh{});
  EXPECT_EQ(read_bytes(binary).size(), 84u);
  expect_read_error(binary, {"no triangles"});
  std::filesystem::remove(ascii);
  std::filesystem::remove(binary);
}

TEST(TriangleMeshErrors, NonFiniteCoordinateNamesTriangle) {
  const std::string path = temp_path("nan.stl");
  write_text(path, two_facets("0 0 0", "nan 1 0", "0 1 1"));
  expect_read_error(path, {"triangle 1", "non-finite coordinate", "nan"});

  // inf in binary triangle 2 (second vertex, y coordinate).
  vp::dem::write_stl_binary(path, box(V(1, 1, 1)));
  std::string bytes = read_bytes(path);
  const float inf = INFINITY;
  std::memcpy(&bytes[84 + 2 * 50 + 12 + 12 + 4], &inf, 4);
  write_text(path, bytes);
  expect_read_error(path, {"triangle 2", "non-finite coordinate", "inf"});

  // NaN in binary triangle 7 (third vertex, z coordinate): refused, not welded into the mesh.
  vp::dem::write_stl_binary(path, box(V(1, 1, 1)));
  bytes = read_bytes(path);
  const float nan = NAN;
  std::memcpy(&bytes[84 + 7 * 50 + 12 + 24 + 8], &nan, 4);
  write_text(path, bytes);
  expect_read_error(path, {"triangle 7", "non-finite coordinate (vertex 2", "nan"});

  // Overflow by the scale is caught as well.
  write_text(path, two_facets("0 0 0", "1e300 0 0", "0 1e300 0"));
  expect_read_error(path, {"triangle 1", "non-finite coordinate"}, 1e10);
  std::filesystem::remove(path);
}

TEST(TriangleMeshErrors, DegenerateTriangleNamesIndexAndArea) {
  const std::string path = temp_path("degenerate.stl");
  write_text(path, two_facets("0 0 0", "1 0 0", "2 0 0"));  // collinear
  expect_read_error(path, {"degenerate triangle 1", "area 0 m^2", "below 1e-12"});

  write_text(path, two_facets("0 0 0", "1 0 0", "0.5 1e-14 0"));  // area 5e-15 < 2e-12
  expect_read_error(path, {"degenerate triangle 1", "area 5", "e-15 m^2", "below 1e-12"});

  write_text(path, two_facets("0 1 0", "1 1 1", "0 1 0"));
  expect_read_error(path, {"degenerate triangle 1", "repeated vertex after welding", "area 0"});

  // -0 and 0 are the same coordinate, so they weld into one vertex.
  write_text(path, two_facets("0 0 1", "-0 0 1", "1 1 1"));
  expect_read_error(path, {"degenerate triangle 1", "repeated vertex after welding"});

  // A binary file with a zero-area sliver (all three vertices on one line, as a CAD export
  // leaves at a seam) is refused the same way, with the triangle's index in the file.
  TriangleMesh sliver = box(V(1, 1, 1));
  sliver.vertices.push_back(V(0.5, 0, 0));
  sliver.triangles.push_back({0, 8, 1});  // (0,0,0), (0.5,0,0), (1,0,0)
  vp::dem::write_stl_binary(path, sliver);
  expect_read_error(path, {"degenerate triangle 12", "area 0 m^2", "below 1e-12"});

  // Small but not degenerate relative to the mesh size: accepted.
  write_text(path, two_facets("0 0 0", "1 0 0", "0.5 1e-11 0"));
  EXPECT_EQ(vp::dem::read_stl(path).triangles.size(), 2u);
  std::filesystem::remove(path);
}

TEST(TriangleMeshErrors, ScaleMustBePositiveAndFinite) {
  const std::string path = temp_path("scale.stl");
  write_text(path, kSquare);
  for (double s : {0.0, -1.0, static_cast<double>(NAN), static_cast<double>(INFINITY)})
    expect_read_error(path, {"scale must be positive and finite"}, s);
  EXPECT_NO_THROW(vp::dem::read_stl(path, 1e-3));
  std::filesystem::remove(path);
}

TEST(TriangleMeshErrors, WriteFailures) {
  const std::string path = temp_path("no_such_dir") + "/mesh.stl";
  try {
    vp::dem::write_stl_binary(path, box(V(1, 1, 1)));
    ADD_FAILURE() << "no MeshError";
  } catch (const MeshError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot open file for writing", 0), 0u)
        << e.what();
  }
  TriangleMesh bad = box(V(1, 1, 1));
  bad.triangles[3][1] = 8;
  const std::string ok_path = temp_path("bad_index.stl");
  try {
    vp::dem::write_stl_binary(ok_path, bad);
    ADD_FAILURE() << "no MeshError";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("triangle 3 references vertex 8"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(ok_path);
}

// ---- closed and oriented ----

TEST(TriangleMeshTopology, ClosedMeshesHaveNoProblem) {
  EXPECT_EQ(vp::dem::mesh_closed_and_oriented_problem(box(V(1, 2, 3))), "");
  EXPECT_EQ(vp::dem::mesh_closed_and_oriented_problem(unit_tetrahedron()), "");
  EXPECT_EQ(vp::dem::mesh_closed_and_oriented_problem(octahedron()), "");
  EXPECT_EQ(vp::dem::mesh_closed_and_oriented_problem(icosphere(2)), "");
}

TEST(TriangleMeshTopology, OpenMeshIsReported) {
  TriangleMesh m = box(V(1, 1, 1));
  m.triangles.pop_back();  // (1, 7, 5): edges 1-7, 7-5, 5-1 lose a triangle
  // Triangle 2 = (4, 5, 7) is the first to use one of them.
  EXPECT_EQ(vp::dem::mesh_closed_and_oriented_problem(m),
            "edge 5-7 is used by 1 triangle (open boundary), in triangle 2");
}

TEST(TriangleMeshTopology, FlippedTriangleIsReported) {
  TriangleMesh m = box(V(1, 1, 1));
  std::swap(m.triangles[5][1], m.triangles[5][2]);  // (0, 5, 4) -> (0, 4, 5)
  const std::string problem = vp::dem::mesh_closed_and_oriented_problem(m);
  EXPECT_NE(problem.find("is used twice in the same direction (inconsistent orientation)"),
            std::string::npos)
      << problem;
  EXPECT_NE(problem.find("5"), std::string::npos) << problem;
  // Triangle 2 = (4, 5, 7) shares edge 4-5 with it; both now run 4 -> 5.
  EXPECT_EQ(problem,
            "edge 4-5 is used twice in the same direction (inconsistent orientation), in "
            "triangles 2 and 5");
}

TEST(TriangleMeshTopology, OtherProblems) {
  EXPECT_EQ(vp::dem::mesh_closed_and_oriented_problem(TriangleMesh{}), "the mesh has no triangles");
  TriangleMesh m = box(V(1, 1, 1));
  m.triangles.push_back(m.triangles[0]);
  EXPECT_NE(vp::dem::mesh_closed_and_oriented_problem(m).find("used by 3 triangles (non-manifold)"),
            std::string::npos);
  m = box(V(1, 1, 1));
  m.triangles[4][2] = 9;
  EXPECT_EQ(vp::dem::mesh_closed_and_oriented_problem(m),
            "triangle 4 references vertex 9, the mesh has 8 vertices");
  m = box(V(1, 1, 1));
  m.triangles[6][1] = m.triangles[6][0];
  EXPECT_NE(vp::dem::mesh_closed_and_oriented_problem(m).find("triangle 6 repeats vertex"),
            std::string::npos);
}

// ---- mass properties ----

void expect_matrix_near(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b, double tol) {
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), tol) << "got\n" << a << "\nexpected\n" << b;
}

TEST(TriangleMeshMass, UnitCube) {
  const TriangleMesh m = box(V(1, 1, 1));
  EXPECT_DOUBLE_EQ(vp::dem::mesh_volume(m), 1.0);
  EXPECT_LT((vp::dem::mesh_centroid(m) - V(0.5, 0.5, 0.5)).norm(), 1e-15);
  expect_matrix_near(vp::dem::mesh_inertia_about_centroid(m, 1.0),
                     Eigen::Matrix3d::Identity() / 6.0, 1e-15);
}

TEST(TriangleMeshMass, CubeOfSideAAwayFromOrigin) {
  const double a = 2.0, rho = 1000.0;
  const TriangleMesh m = box(V(a, a, a), V(1.0, -2.0, 5.0));
  EXPECT_DOUBLE_EQ(vp::dem::mesh_volume(m), a * a * a);
  EXPECT_LT((vp::dem::mesh_centroid(m) - V(2.0, -1.0, 6.0)).norm(), 1e-14);
  const double i = rho * std::pow(a, 5) / 6.0;
  expect_matrix_near(vp::dem::mesh_inertia_about_centroid(m, rho), i * Eigen::Matrix3d::Identity(),
                     1e-12 * i);
  // Rotated: a cube's inertia is isotropic, so it does not change.
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.9, V(0.3, -1.0, 0.4).normalized()).matrix();
  const TriangleMesh mr = transformed(m, r, V(0.5, 0.5, -3.0));
  EXPECT_NEAR(vp::dem::mesh_volume(mr), a * a * a, 1e-13);
  expect_matrix_near(vp::dem::mesh_inertia_about_centroid(mr, rho), i * Eigen::Matrix3d::Identity(),
                     1e-12 * i);
}

TEST(TriangleMeshMass, Box) {
  const double x = 1.0, y = 2.0, z = 3.0, rho = 500.0;
  const TriangleMesh m = box(V(x, y, z), V(-4.0, 0.0, 7.0));
  const double mass = rho * x * y * z;
  EXPECT_DOUBLE_EQ(vp::dem::mesh_volume(m), 6.0);
  const Eigen::Matrix3d expected =
      Eigen::Vector3d(y * y + z * z, x * x + z * z, x * x + y * y).asDiagonal() * (mass / 12.0);
  expect_matrix_near(vp::dem::mesh_inertia_about_centroid(m, rho), expected, 1e-11);
}

TEST(TriangleMeshMass, Tetrahedron) {
  const TriangleMesh m = unit_tetrahedron();
  const double rho = 7800.0;
  EXPECT_DOUBLE_EQ(vp::dem::mesh_volume(m), 1.0 / 6.0);
  EXPECT_LT((vp::dem::mesh_centroid(m) - V(0.25, 0.25, 0.25)).norm(), 1e-15);
  // Integral of x^2 over the unit simplex is 1/60, of x y is 1/120; moved to the centroid:
  // C_xx = 1/60 - V/16 = 1/160, C_xy = 1/120 - V/16 = -1/480, so I_xx = rho (C_yy + C_zz) =
  // rho/80 and I_xy = -rho C_xy = rho/480.
  Eigen::Matrix3d expected = Eigen::Matrix3d::Constant(rho / 480.0);
  expected.diagonal().setConstant(rho / 80.0);
  expect_matrix_near(vp::dem::mesh_inertia_about_centroid(m, rho), expected, 1e-12);
}

TEST(TriangleMeshMass, OctahedronAndSphere) {
  const TriangleMesh o = octahedron();
  EXPECT_DOUBLE_EQ(vp::dem::mesh_volume(o), 4.0 / 3.0);
  EXPECT_LT(vp::dem::mesh_centroid(o).norm(), 1e-15);
  // Integral of x^2 over |x|+|y|+|z| <= 1 is 8/60, so I_xx = rho (2/15 + 2/15).
  expect_matrix_near(vp::dem::mesh_inertia_about_centroid(o, 3.0),
                     3.0 * 4.0 / 15.0 * Eigen::Matrix3d::Identity(), 1e-15);

  // Inscribed polyhedron of the unit sphere: slightly smaller than the ball, isotropic inertia
  // (octahedral symmetry) close to 2/5 m r^2.
  const TriangleMesh s = icosphere(4);
  const double ball = 4.0 / 3.0 * M_PI;
  const double v = vp::dem::mesh_volume(s);
  EXPECT_LT(v, ball);
  EXPECT_GT(v, 0.99 * ball);
  EXPECT_LT(vp::dem::mesh_centroid(s).norm(), 1e-7);
  const Eigen::Matrix3d inertia = vp::dem::mesh_inertia_about_centroid(s, 2.0);
  const double sphere = 0.4 * 2.0 * ball;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(inertia(k, k), sphere, 0.02 * sphere);
  EXPECT_LT((inertia - inertia(0, 0) * Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(),
            1e-6 * sphere);

  // Moving the mesh moves the centroid and changes neither the volume nor the inertia;
  // rotating it rotates the inertia tensor.
  const Eigen::Matrix3d r = Eigen::AngleAxisd(-1.3, V(1.0, 0.2, 0.7).normalized()).matrix();
  const V t(10.0, -3.0, 5.0);
  const TriangleMesh b = transformed(box(V(1.0, 2.0, 0.5)), r, t);
  const TriangleMesh b0 = box(V(1.0, 2.0, 0.5));
  EXPECT_NEAR(vp::dem::mesh_volume(b), 1.0, 1e-12);
  EXPECT_LT((vp::dem::mesh_centroid(b) - (r * V(0.5, 1.0, 0.25) + t)).norm(), 1e-12);
  expect_matrix_near(vp::dem::mesh_inertia_about_centroid(b, 1.0),
                     r * vp::dem::mesh_inertia_about_centroid(b0, 1.0) * r.transpose(), 1e-12);
}

TEST(TriangleMeshMass, InsideOutAndFlatMeshes) {
  TriangleMesh m = box(V(1, 1, 1));
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  EXPECT_DOUBLE_EQ(vp::dem::mesh_volume(m), -1.0);
  EXPECT_EQ(vp::dem::mesh_closed_and_oriented_problem(m), "");  // consistent, but inward
  TriangleMesh flat;
  flat.vertices = {V(0, 0, 0), V(1, 0, 0), V(0, 1, 0)};
  flat.triangles = {{0, 1, 2}};
  EXPECT_EQ(vp::dem::mesh_volume(flat), 0.0);
  EXPECT_THROW(vp::dem::mesh_centroid(flat), MeshError);
  EXPECT_THROW(vp::dem::mesh_inertia_about_centroid(flat, 1.0), MeshError);
}

}  // namespace
