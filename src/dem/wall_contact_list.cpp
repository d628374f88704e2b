#include "virtual_planter/dem/wall_contact_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>

#include "virtual_planter/dem/closest_point_triangle.hpp"

namespace vp::dem {

void WallContactList::build(const ParticleStore& p, const std::vector<MeshBody>& bodies,
                            const CellGrid& g, const std::vector<std::int64_t>& cell_start,
                            double skin, double drift, int threads) {
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  // Triangles of all bodies as one index range: body b holds [first_triangle[b], ...[b + 1]).
  std::vector<std::int64_t> first_triangle(bodies.size() + 1, 0);
  for (std::size_t b = 0; b < bodies.size(); ++b)
    first_triangle[b + 1] = first_triangle[b] + std::int64_t(bodies[b].mesh.triangles.size());
  const std::int64_t total = first_triangle.back();
  // The threads take contiguous blocks of triangles; their hits are joined and sorted below,
  // so the list is the same for any thread count.
  std::vector<std::vector<std::array<std::int32_t, 3>>> found(threads);  // (particle, body, tri)
#pragma omp parallel for schedule(static) num_threads(threads) if (total >= 64)
  for (int t = 0; t < threads; ++t) {
    std::int32_t b = 0;
    for (std::int64_t f = total * t / threads; f < total * (t + 1) / threads; ++f) {
      while (f >= first_triangle[b + 1]) ++b;
      const MeshBody& body = bodies[b];
      const std::int32_t tr = std::int32_t(f - first_triangle[b]);
      const auto& tri = body.mesh.triangles[tr];
      const Vec3& va = body.world_vertices[tri[0]];
      const Vec3& vb = body.world_vertices[tri[1]];
      const Vec3& vc = body.world_vertices[tri[2]];
      // Cells hold the particles by their positions at the grid's build, up to `drift` ago.
      const double margin = r_max + skin + drift;
      const Vec3 lo = va.cwiseMin(vb).cwiseMin(vc).array() - margin;
      const Vec3 hi = va.cwiseMax(vb).cwiseMax(vc).array() + margin;
      const Vec3 glo = g.origin, ghi = g.origin + g.cell * Vec3(g.nx, g.ny, g.nz);
      if ((lo.array() > ghi.array()).any() || (hi.array() < glo.array()).any()) continue;
      // A centre farther from the triangle's plane than its reach is farther from the triangle
      // (a cheap test before the closest point; none for a degenerate triangle).
      const Vec3 cross = (vb - va).cross(vc - va);
      const double area2 = cross.norm();
      const Vec3 normal = area2 > 0.0 ? Vec3(cross / area2) : Vec3::Zero();
      const int x0 = g.clamp_coord(lo.x(), g.origin.x(), g.nx);
      const int x1 = g.clamp_coord(hi.x(), g.origin.x(), g.nx);
      const int y0 = g.clamp_coord(lo.y(), g.origin.y(), g.ny);
      const int y1 = g.clamp_coord(hi.y(), g.origin.y(), g.ny);
      const int z0 = g.clamp_coord(lo.z(), g.origin.z(), g.nz);
      const int z1 = g.clamp_coord(hi.z(), g.origin.z(), g.nz);
      for (int ix = x0; ix <= x1; ++ix)
        for (int iy = y0; iy <= y1; ++iy) {
          const std::int64_t base = (std::int64_t(ix) * g.ny + iy) * g.nz;
          for (std::int64_t k = cell_start[base + z0]; k < cell_start[base + z1 + 1]; ++k) {
            const Vec3& x = p.position[k];
            const double reach = p.radius[k] + skin;
            if (std::abs((x - va).dot(normal)) >= reach) continue;
            if ((closest_point_on_triangle(x, va, vb, vc).point - x).squaredNorm() < reach * reach)
              found[t].push_back({std::int32_t(k), b, tr});
          }
        }
    }
  }
  std::vector<std::array<std::int32_t, 3>> hits;
  for (const auto& f : found) hits.insert(hits.end(), f.begin(), f.end());
  std::sort(hits.begin(), hits.end());
  groups.clear();
  triangles.resize(hits.size());
  for (std::size_t k = 0; k < hits.size(); ++k) {
    triangles[k] = hits[k][2];
    if (groups.empty() || groups.back().particle != hits[k][0] || groups.back().body != hits[k][1])
      groups.push_back({hits[k][0], hits[k][1], std::int64_t(k), std::int64_t(k), 0, {}});
    groups.back().last = std::int64_t(k) + 1;
  }
  count_candidates();
}

void WallContactList::split_ranges(const std::vector<std::int32_t>& particle_range) {
  range.resize(particle_range.size());
  for (std::size_t t = 0; t < particle_range.size(); ++t)
    range[t] = std::lower_bound(groups.begin(), groups.end(), particle_range[t],
                                [](const Group& gr, std::int32_t i) { return gr.particle < i; }) -
               groups.begin();
}

void WallContactList::count_candidates() {
  max_candidates = 0;
  for (const Group& gr : groups) max_candidates = std::max(max_candidates, gr.last - gr.first);
}

void WallContactList::take_history(const WallContactList& old,
                                   const std::vector<std::int32_t>& new_to_old) {
  for (Group& gr : groups) {
    const auto key = std::make_tuple(new_to_old[gr.particle], gr.body);
    const auto it = std::lower_bound(
        old.groups.begin(), old.groups.end(), key,
        [](const Group& o, const auto& k) { return std::make_tuple(o.particle, o.body) < k; });
    if (it == old.groups.end() || it->particle != std::get<0>(key) || it->body != gr.body) continue;
    gr.count = it->count;
    std::copy(it->contact, it->contact + it->count, gr.contact);
  }
}

namespace {

// Hit order of step 2: class, then distance, then triangle index.
bool before(const WallHit& a, const WallHit& b) {
  if (a.order != b.order) return a.order < b.order;
  if (a.distance2 != b.distance2) return a.distance2 < b.distance2;
  return a.triangle < b.triangle;
}

bool was_in_contact(const WallContactList::Group& g, std::int32_t triangle) {
  for (int c = 0; c < g.count; ++c)
    if (g.contact[c].triangle == triangle) return true;
  return false;
}

}  // namespace

int select_wall_contacts(const WallContactList& list, const WallContactList::Group& g,
                         const MeshBody& body, const Vec3& x, double r, WallHit* scratch,
                         WallHit* out) {
  const std::vector<Vec3>& v = body.world_vertices;
  int hits = 0;
  for (std::int64_t k = g.first; k < g.last; ++k) {
    const std::int32_t t = list.triangles[k];
    const auto& tri = body.mesh.triangles[t];
    const TrianglePoint q = closest_point_on_triangle(x, v[tri[0]], v[tri[1]], v[tri[2]]);
    const double d2 = (q.point - x).squaredNorm();
    if (!(d2 < r * r)) continue;
    const int order = q.feature == TriangleFeature::kFace ? 0 : was_in_contact(g, t) ? 1 : 2;
    WallHit h{q.point, d2, t, order};
    int m = hits++;  // insertion into the sorted scratch list (a handful of hits)
    for (; m > 0 && before(h, scratch[m - 1]); --m) scratch[m] = scratch[m - 1];
    scratch[m] = h;
  }
  const double tol2 = 1e-16 * r * r;  // (1e-8 r)^2
  int taken = 0;
  for (int k = 0; k < hits && taken < WallContactList::kMaxContacts; ++k) {
    bool duplicate = false;
    for (int a = 0; a < taken && !duplicate; ++a) {
      const auto& tri = body.mesh.triangles[out[a].triangle];
      const Vec3 p =
          closest_point_on_triangle(scratch[k].point, v[tri[0]], v[tri[1]], v[tri[2]]).point;
      duplicate = (p - scratch[k].point).squaredNorm() <= tol2;
    }
    if (!duplicate) out[taken++] = scratch[k];
  }
  return taken;
}

void update_wall_contacts(WallContactList::Group& g, const WallHit* hits, const Vec3* normals,
                          int count) {
  constexpr double kCosMaxTurn = 0.5;  // 60 deg
  const int old_count = g.count;
  if (count == 1 && old_count == 1 && g.contact[0].triangle == hits[0].triangle) {
    g.contact[0].normal = normals[0];  // the common case: one contact going on
    return;
  }
  WallContact old[WallContactList::kMaxContacts];
  bool used[WallContactList::kMaxContacts] = {};
  std::copy(g.contact, g.contact + old_count, old);
  WallContact* next = g.contact;
  int inherit[WallContactList::kMaxContacts];
  for (int c = 0; c < count; ++c) {
    inherit[c] = -1;
    for (int o = 0; o < old_count; ++o)
      if (old[o].triangle == hits[c].triangle) {
        inherit[c] = o;
        used[o] = true;
      }
  }
  for (int c = 0; c < count; ++c) {
    if (inherit[c] >= 0) continue;
    double best = kCosMaxTurn;
    for (int o = 0; o < old_count; ++o) {
      if (used[o]) continue;
      const double cosine = old[o].normal.dot(normals[c]);
      if (cosine > best) {
        best = cosine;
        inherit[c] = o;
      }
    }
    if (inherit[c] >= 0) used[inherit[c]] = true;
  }
  for (int c = 0; c < count; ++c) {
    next[c].triangle = hits[c].triangle;
    next[c].normal = normals[c];
    next[c].history = inherit[c] >= 0 ? old[inherit[c]].history : ContactHistory{};
  }
  g.count = count;
}

}  // namespace vp::dem
