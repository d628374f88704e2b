// VTK XML PolyData / ParaView collection writers; format and conventions in vtk_writer.hpp.
#include "virtual_planter/dem/vtk_writer.hpp"

#include <array>
#include <cstdint>
#include <cstring>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "virtual_planter/config/text_file.hpp"

namespace vp::dem {

namespace {

constexpr int kDoubleDigits = 17;  // std::numeric_limits<double>::max_digits10

std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// A text stream that formats numbers the same way whatever the global locale.
class XmlStream {
 public:
  XmlStream() {
    s_.imbue(std::locale::classic());
    s_.precision(kDoubleDigits);
  }
  std::ostringstream& s() { return s_; }
  std::string str() const { return s_.str(); }

 private:
  std::ostringstream s_;
};

void append_le(std::string& out, std::uint64_t v, int bytes) {
  for (int b = 0; b < bytes; ++b) out += static_cast<char>((v >> (8 * b)) & 0xffu);
}

template <typename T>
struct VtkType;
template <>
struct VtkType<double> {
  static constexpr const char* name = "Float64";
};
template <>
struct VtkType<std::int32_t> {
  static constexpr const char* name = "Int32";
};
template <>
struct VtkType<std::int64_t> {
  static constexpr const char* name = "Int64";
};

void append_value_le(std::string& out, double v) {
  std::uint64_t u = 0;
  std::memcpy(&u, &v, sizeof u);
  append_le(out, u, 8);
}
void append_value_le(std::string& out, std::int32_t v) {
  append_le(out, static_cast<std::uint32_t>(v), 4);
}
void append_value_le(std::string& out, std::int64_t v) {
  append_le(out, static_cast<std::uint64_t>(v), 8);
}

// Builds one .vtp document: the XML text and, for the appended encoding, the raw block.
class VtpDocument {
 public:
  explicit VtpDocument(VtkEncoding encoding) : encoding_(encoding) {
    xml_.s() << "<?xml version=\"1.0\"?>\n"
             << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
                "header_type=\"UInt64\">\n"
             << "  <PolyData>\n";
  }

  std::ostream& s() { return xml_.s(); }

  // One DataArray of `tuples` x `components` values; get(t, c) returns value c of tuple t.
  template <typename T, typename Get>
  void data_array(const std::string& indent, const char* name, int components, std::size_t tuples,
                  Get get, bool field_data = false) {
    std::ostream& o = xml_.s();
    o << indent << "<DataArray type=\"" << VtkType<T>::name << "\" Name=\"" << name << "\"";
    if (field_data)
      o << " NumberOfTuples=\"" << tuples << "\"";
    else
      o << " NumberOfComponents=\"" << components << "\"";
    if (encoding_ == VtkEncoding::kAppendedRaw) {
      o << " format=\"appended\" offset=\"" << appended_.size() << "\"/>\n";
      const std::uint64_t bytes =
          static_cast<std::uint64_t>(tuples) * static_cast<std::uint64_t>(components) * sizeof(T);
      append_le(appended_, bytes, 8);
      for (std::size_t t = 0; t < tuples; ++t)
        for (int c = 0; c < components; ++c) append_value_le(appended_, static_cast<T>(get(t, c)));
      return;
    }
    o << " format=\"ascii\">\n";
    for (std::size_t t = 0; t < tuples; ++t) {
      o << indent << "  ";
      for (int c = 0; c < components; ++c) {
        if (c > 0) o << ' ';
        o << static_cast<T>(get(t, c));
      }
      o << '\n';
    }
    o << indent << "</DataArray>\n";
  }

  void time_field(double time) {
    xml_.s() << "    <FieldData>\n";
    data_array<double>(
        "      ", "TIME", 1, 1, [time](std::size_t, int) { return time; }, true);
    xml_.s() << "    </FieldData>\n";
  }

  // Vec3 array (points, velocities, normals) as Float64 x3.
  void vec3_array(const std::string& indent, const char* name, const std::vector<Vec3>& v) {
    data_array<double>(indent, name, 3, v.size(), [&v](std::size_t t, int c) { return v[t][c]; });
  }

  std::string finish() {
    xml_.s() << "  </PolyData>\n";
    std::string doc = xml_.str();
    if (encoding_ == VtkEncoding::kAppendedRaw) {
      doc += "  <AppendedData encoding=\"raw\">\n   _";
      doc += appended_;
      doc += "\n  </AppendedData>\n";
    }
    doc += "</VTKFile>\n";
    return doc;
  }

 private:
  VtkEncoding encoding_;
  XmlStream xml_;
  std::string appended_;
};

void check_size(const std::string& path, const char* what, std::size_t got, std::size_t want) {
  if (got != want)
    throw std::invalid_argument(path + ": particle array '" + what + "' has " +
                                std::to_string(got) + " entries, position has " +
                                std::to_string(want));
}

}  // namespace

void write_particles_vtp(const std::string& path, const ParticleStore& p, double time,
                         VtkEncoding encoding) {
  const std::size_t n = p.position.size();
  check_size(path, "velocity", p.velocity.size(), n);
  check_size(path, "omega", p.omega.size(), n);
  check_size(path, "radius", p.radius.size(), n);
  check_size(path, "material", p.material.size(), n);
  check_size(path, "id", p.id.size(), n);

  VtpDocument doc(encoding);
  doc.time_field(time);
  const std::string a = "        ";  // indentation of the arrays
  doc.s() << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
          << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
          << "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  doc.data_array<double>(a, "radius", 1, n, [&p](std::size_t t, int) { return p.radius[t]; });
  doc.vec3_array(a, "velocity", p.velocity);
  doc.vec3_array(a, "omega", p.omega);
  doc.data_array<std::int32_t>(a, "material", 1, n,
                               [&p](std::size_t t, int) { return p.material[t]; });
  doc.data_array<std::int64_t>(a, "id", 1, n, [&p](std::size_t t, int) { return p.id[t]; });
  doc.s() << "      </PointData>\n"
          << "      <Points>\n";
  doc.vec3_array(a, "Points", p.position);
  doc.s() << "      </Points>\n"
          << "      <Verts>\n";
  doc.data_array<std::int64_t>(a, "connectivity", 1, n,
                               [](std::size_t t, int) { return static_cast<std::int64_t>(t); });
  doc.data_array<std::int64_t>(a, "offsets", 1, n,
                               [](std::size_t t, int) { return static_cast<std::int64_t>(t + 1); });
  doc.s() << "      </Verts>\n"
          << "    </Piece>\n";
  vp::config::write_file_atomically(path, doc.finish());
}

void write_mesh_vtp(const std::string& path, const MeshBody& body, double time,
                    VtkEncoding encoding) {
  const std::vector<Vec3>& x = body.world_vertices;
  const std::vector<std::array<int, 3>>& tri = body.mesh.triangles;
  std::vector<Vec3> normals(tri.size(), Vec3::Zero());
  for (std::size_t k = 0; k < tri.size(); ++k) {
    for (const int i : tri[k])
      if (i < 0 || static_cast<std::size_t>(i) >= x.size())
        throw std::invalid_argument(path + ": mesh body '" + body.name + "' triangle " +
                                    std::to_string(k) + " references vertex " + std::to_string(i) +
                                    " but world_vertices has " + std::to_string(x.size()) +
                                    " (call update_world_vertices()?)");
    const Vec3 n = (x[tri[k][1]] - x[tri[k][0]]).cross(x[tri[k][2]] - x[tri[k][0]]);
    const double len = n.norm();
    if (len > 0.0) normals[k] = n / len;
  }

  VtpDocument doc(encoding);
  doc.time_field(time);
  const std::string a = "        ";
  doc.s() << "    <Piece NumberOfPoints=\"" << x.size()
          << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\""
          << tri.size() << "\">\n"
          << "      <CellData Normals=\"normals\">\n";
  doc.vec3_array(a, "normals", normals);
  doc.s() << "      </CellData>\n"
          << "      <Points>\n";
  doc.vec3_array(a, "Points", x);
  doc.s() << "      </Points>\n"
          << "      <Polys>\n";
  doc.data_array<std::int64_t>(a, "connectivity", 1, 3 * tri.size(), [&tri](std::size_t t, int) {
    return static_cast<std::int64_t>(tri[t / 3][t % 3]);
  });
  doc.data_array<std::int64_t>(a, "offsets", 1, tri.size(), [](std::size_t t, int) {
    return static_cast<std::int64_t>(3 * (t + 1));
  });
  doc.s() << "      </Polys>\n"
          << "    </Piece>\n";
  vp::config::write_file_atomically(path, doc.finish());
}

void write_pvd(const std::string& path,
               const std::vector<std::pair<double, std::string>>& time_files) {
  XmlStream xml;
  std::ostream& o = xml.s();
  o << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\">\n"
    << "  <Collection>\n";
  for (const auto& [time, file] : time_files)
    o << "    <DataSet timestep=\"" << time << "\" group=\"\" part=\"0\" file=\""
      << xml_escape(file) << "\"/>\n";
  o << "  </Collection>\n"
    << "</VTKFile>\n";
  vp::config::write_file_atomically(path, xml.str());
}

}  // namespace vp::dem
