// Sphere-triangle contacts of the mesh walls, grouped per (particle, body).
//
// Candidates: every triangle of the body closer than r + skin to the particle at the last
// neighbour build. Each step a group yields the contacts of the particle with the body
// (select_wall_contacts() below), at most kMaxContacts, each with its own history.
//
// Method (per-feature contacts with de-duplication; the same aims as LIGGGHTS' per-triangle
// wall contacts with inactive edges and corners, fix_wall_gran / tri_mesh, but decided from the
// geometry of each step instead of flags precomputed on the mesh):
//  1. Every candidate triangle whose closest point q to the sphere centre x is within the
//     radius (|x - q| < r) is a hit, classified by the feature of q: face, or edge/vertex
//     (closest_point_triangle.hpp).
//  2. Hits are taken in the order: face hits, then edge and vertex hits of triangles that were
//     in contact in the previous step, then the other edge and vertex hits; within each class
//     by distance, then triangle index (deterministic).
//  3. A hit is a duplicate, and dropped, when its point q lies on a triangle already taken
//     (closest distance from q to it below 1e-8 r). On a flat or convex surface the sphere's
//     centre lies in the face region of at most one triangle, and every other triangle it
//     reaches has its closest point on an edge or vertex of that triangle: one contact, as with
//     a single nearest triangle. A sphere over a shared edge or vertex gets the same point from
//     every triangle around it: one contact, kept by the triangle that had it before (step 2),
//     so the history follows the sphere across the edge. At a concave corner (an inside edge of
//     a part, the shank on the share, shapes merged into one link mesh) the centre lies in the
//     face region of each face it penetrates, and each face contact is kept: two contacts in a
//     V-groove, three in a trihedral corner, each with the face's normal (no flipping).
//  4. The normal of a contact is (x - q) / |x - q| (the face normal when x lies on the face).
//     Each contact keeps its history (tangential spring, EEPA largest overlap) by triangle; a
//     contact on a triangle that had none in the previous step takes over the history of a
//     previous contact of the group that ended in this step and whose normal is within 60 deg
//     of the new one (the most aligned), so that a sphere sliding or rolling across a shared
//     edge or a ridge keeps its tangential spring; otherwise it starts from zero.
// Limits: more than kMaxContacts distinct contacts with one body keep the first kMaxContacts
// of the order above. At a concave crease much flatter than 90 deg both faces push with
// nearly the full overlap (as in LIGGGHTS); meshes should not have such creases where spheres
// press hard. At an obtuse concave crease a sphere centred over one face and not over the
// other sees that other face only through the crease line, which lies on the first face and is
// dropped; the sliver of overlap beyond the crease is not felt.
#pragma once

#include <cstdint>
#include <vector>

#include "virtual_planter/dem/cell_grid.hpp"
#include "virtual_planter/dem/contact_history.hpp"
#include "virtual_planter/dem/mesh_body.hpp"

namespace vp::dem {

struct WallContact {
  Vec3 normal = Vec3::Zero();  // unit, from the wall to the sphere centre, at the last step
  ContactHistory history;
  std::int32_t triangle = -1;
};

// One accepted sphere-triangle contact of a step.
struct WallHit {
  Vec3 point = Vec3::Zero();  // closest point on the triangle, m, world frame
  double distance2 = 0.0;     // |x - point|^2, m^2
  std::int32_t triangle = -1;
  std::int32_t order = 0;  // 0 face, 1 edge/vertex of a previous contact, 2 other edge/vertex
};

struct WallContactList {
  static constexpr int kMaxContacts = 4;
  struct Group {
    std::int32_t particle;
    std::int32_t body;
    std::int64_t first;  // triangles[first, last)
    std::int64_t last;
    std::int32_t count;  // contacts of the last step, contact[0, count)
    WallContact contact[kMaxContacts];
  };
  std::vector<Group> groups;            // sorted by (particle, body)
  std::vector<std::int32_t> triangles;  // triangle indices of the groups
  std::vector<std::int64_t> range;      // thread t owns groups [range[t], range[t+1])
  std::int64_t max_candidates = 0;      // largest last - first over the groups

  // On `threads` threads (the same list on any); `grid` and `cell_start` sort the particles by
  // their cells at the last neighbour build, which they have left by at most `drift` (m) since.
  // The thread ranges are split_ranges()'s.
  void build(const ParticleStore& p, const std::vector<MeshBody>& bodies, const CellGrid& grid,
             const std::vector<std::int64_t>& cell_start, double skin, double drift, int threads);
  // Sets max_candidates from the groups (build() does; a loaded list needs it).
  void count_candidates();
  // range from the neighbour list's thread ranges of particles (after every build and every new
  // partition: a thread adds the forces of its own particles only, Simulation::apply_staged).
  void split_ranges(const std::vector<std::int32_t>& particle_range);
  // Contacts of the same particle-body pair in `old` (old slots: new_to_old).
  void take_history(const WallContactList& old, const std::vector<std::int32_t>& new_to_old);
};

// Steps 1-3 of the method above for the sphere (centre x, radius r) and the candidates of group
// g: the accepted hits in `out` (at most kMaxContacts), in the order of step 2. `scratch` holds
// at least max_candidates entries (no allocation here).
int select_wall_contacts(const WallContactList& list, const WallContactList::Group& g,
                         const MeshBody& body, const Vec3& x, double r, WallHit* scratch,
                         WallHit* out);

// Step 4: the group's contacts become `hits` with normals `normals`, each with the history of
// its triangle's previous contact or of the best-aligned ended one.
void update_wall_contacts(WallContactList::Group& g, const WallHit* hits, const Vec3* normals,
                          int count);

}  // namespace vp::dem
