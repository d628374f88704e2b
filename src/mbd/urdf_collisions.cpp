#include "virtual_planter/mbd/urdf_collisions.hpp"

#include "urdf_parse.hpp"
#include "urdf_pose.hpp"
#include "virtual_planter/mbd/mbd_error.hpp"

namespace vp::mbd {

namespace {

std::string quote(const std::string& s) {
  return "'" + s + "'";
}

CollisionShape shape_of(const std::string& origin, const std::string& link, const urdf::Geometry& g,
                        const std::string& mesh_root) {
  CollisionShape s;
  s.link = link;
  if (const auto* mesh = dynamic_cast<const urdf::Mesh*>(&g)) {
    s.kind = ShapeKind::kMesh;
    s.mesh_file = resolve_mesh(origin, link, mesh->filename, mesh_root);
    s.scale = Eigen::Vector3d(mesh->scale.x, mesh->scale.y, mesh->scale.z);
  } else if (const auto* box = dynamic_cast<const urdf::Box*>(&g)) {
    s.kind = ShapeKind::kBox;
    s.size = Eigen::Vector3d(box->dim.x, box->dim.y, box->dim.z);
  } else if (const auto* cyl = dynamic_cast<const urdf::Cylinder*>(&g)) {
    s.kind = ShapeKind::kCylinder;
    s.radius = cyl->radius;
    s.length = cyl->length;
  } else if (const auto* sphere = dynamic_cast<const urdf::Sphere*>(&g)) {
    s.kind = ShapeKind::kSphere;
    s.radius = sphere->radius;
  } else {
    throw MbdError(origin + ": link " + quote(link) + ": unknown collision geometry");
  }
  return s;
}

}  // namespace

std::string resolve_mesh(const std::string& origin, const std::string& link,
                         const std::string& filename, const std::string& mesh_root) {
  const std::string package = "package://";
  const std::string ours = "package://virtual_planter/";
  const std::string file = "file://";
  if (filename.rfind(ours, 0) == 0) return mesh_root + "/" + filename.substr(ours.size());
  if (filename.rfind(package, 0) == 0)
    throw MbdError(origin + ": link " + quote(link) + ": mesh " + quote(filename) +
                   " is in another package; only package://virtual_planter/, file:// and "
                   "paths relative to the mesh root are allowed");
  if (filename.rfind(file, 0) == 0) return filename.substr(file.size());
  if (!filename.empty() && filename[0] == '/') return filename;
  return mesh_root + "/" + filename;
}

std::vector<CollisionShape> collision_shapes(const std::string& urdf_xml, const std::string& origin,
                                             const std::string& mesh_root) {
  const urdf::ModelInterfaceSharedPtr model = parse_urdf(urdf_xml, origin);
  std::vector<CollisionShape> out;
  // urdfdom keeps links in a map: name order, so the result does not depend on the file's order.
  for (const auto& [name, link] : model->links_) {
    for (const auto& c : link->collision_array) {
      if (!c || !c->geometry) continue;
      CollisionShape s = shape_of(origin, name, *c->geometry, mesh_root);
      s.origin = to_isometry(c->origin);
      out.push_back(s);
    }
  }
  return out;
}

}  // namespace vp::mbd
