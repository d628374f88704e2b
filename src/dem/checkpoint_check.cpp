// Simulation::check_restored: the invariants of a state read back from a checkpoint, so that a
// file whose frame and checksum are right but whose contents are not (a writer's bug, a file of
// another build, a fuzzer's input) is refused with a DemError instead of indexing out of range
// in the next step. Checked: every array's length against the particles, clumps and bodies it
// belongs to, every index into them (materials, clumps, members, partners, triangles,
// vertices, cells, thread ranges) and the counters that the next step adds to; a list that the next
// step rebuilds (needs_build_) may be of the previous build, whose particles are a prefix of the
// present ones.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "virtual_planter/dem/binary_io.hpp"
#include "virtual_planter/dem/simulation.hpp"

namespace vp::dem {

namespace {

// offsets is a CSR offset array of `rows` rows into `entries` entries: starts at 0, never
// decreases, ends at `entries`.
bool valid_offsets(const std::vector<std::int64_t>& offsets, std::size_t rows,
                   std::size_t entries) {
  if (offsets.size() != rows + 1 || offsets.front() != 0 || offsets.back() != std::int64_t(entries))
    return false;
  return std::is_sorted(offsets.begin(), offsets.end());
}

template <typename T>
bool all_within(const std::vector<T>& v, std::int64_t lo, std::int64_t hi) {
  return std::all_of(v.begin(), v.end(), [&](T x) { return x >= lo && x < hi; });
}

}  // namespace

void Simulation::check_restored(const BinaryReader& r) const {
  const ParticleStore& p = particles_;
  const ClumpStore& c = clumps_;
  const std::size_t n = p.size(), nc = c.size();
  for (std::size_t len :
       {p.velocity.size(), p.omega.size(), p.force.size(), p.torque.size(), p.radius.size(),
        p.mass.size(), p.inv_mass.size(), p.inv_inertia.size(), p.material.size(), p.id.size(),
        p.clump.size(), p.body_offset.size(), p.awake.size(), p.rest_time.size(),
        p.rest_anchor.size(), position_at_build_.size()})
    if (len != n) r.fail("particle arrays of different lengths");
  if (n > std::size_t(INT32_MAX)) r.fail("particle count " + std::to_string(n));
  if (retiring_.size() > n) r.fail("retiring flags beyond the particles");
  // Counters: the next rebuild adds to lost_ and retired_, so they must be counts, not any int64.
  constexpr std::int64_t kCountMax = std::int64_t(1) << 53;
  for (std::int64_t v : {next_id_, lost_, retired_, steps_, builds_, wall_builds_})
    if (v < 0 || v >= kCountMax)
      r.fail("a counter (particle ids, lost, retired, steps or builds) " + std::to_string(v) +
             " is not in [0, 2^53)");
  if (retiring_count_ < 0 || std::size_t(retiring_count_) > n)
    r.fail("retiring count " + std::to_string(retiring_count_) + " is not in [0, " +
           std::to_string(n) + "]");
  if (!all_within(p.material, 0, n_materials_))
    r.fail("a particle's material index is beyond the " + std::to_string(n_materials_) +
           " materials");
  if (!all_within(p.clump, -1, std::int64_t(nc)))
    r.fail("a particle's clump index is out of range");
  for (std::size_t i = 0; i < n; ++i)
    if (!(std::isfinite(p.radius[i]) && p.radius[i] > 0 && std::isfinite(p.mass[i]) &&
          p.mass[i] > 0))
      r.fail("particle " + std::to_string(i) + ": radius and mass must be in (0, inf)");

  for (std::size_t len : {c.orientation.size(), c.velocity.size(), c.angular_momentum.size(),
                          c.force.size(), c.torque.size(), c.mass.size(), c.inertia.size(),
                          c.alive.size(), c.awake.size(), c.rest_time.size()})
    if (len != nc) r.fail("clump arrays of different lengths");
  const bool no_members = nc == 0 && c.member_offset.size() <= 1 && c.member.empty();
  if (!no_members &&
      (!valid_offsets(c.member_offset, nc, c.member.size()) || !all_within(c.member, 0, n)))
    r.fail("clump members out of range");

  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const MeshBody& b = bodies_[k];
    const std::size_t nv = b.mesh.vertices.size();
    bool ok = nv > 0 && b.world_vertices.size() == nv &&
              (b.vertices_at_build.empty() || b.vertices_at_build.size() == nv) &&
              b.material >= 0 && b.material < n_materials_;
    for (const auto& t : b.mesh.triangles)
      for (int v : t) ok = ok && v >= 0 && std::size_t(v) < nv;
    if (!ok)
      r.fail("body " + std::to_string(k) + " '" + b.name + "': mesh or material out of range");
  }

  // Neighbour list: CSR over the particles of its build, partners among them.
  const NeighborList& nl = neighbors_;
  if (!nl.offset.empty() || !nl.partner.empty()) {
    const std::size_t built = nl.offset.empty() ? 0 : nl.offset.size() - 1;
    if (built > n || !valid_offsets(nl.offset, built, nl.partner.size()) ||
        !all_within(nl.partner, 0, std::int64_t(built)) || nl.history.size() != nl.partner.size() ||
        nl.active.size() != nl.partner.size())
      r.fail("neighbour list does not match the particles");
  }
  const std::size_t threads = std::size_t(settings_.threads);
  if (!needs_build_) {
    bool ok = nl.offset.size() == n + 1 && evaluate_.size() == n &&
              nl.range.size() == threads + 1 && nl.range.front() == 0 &&
              nl.range.back() == std::int32_t(n) &&
              std::is_sorted(nl.range.begin(), nl.range.end());
    if (!ok) r.fail("neighbour list does not match the particles");
    const CellGrid& g = grid_;
    if (!(g.nx >= 1 && g.ny >= 1 && g.nz >= 1 && g.count() <= (std::int64_t(1) << 26) &&
          std::isfinite(g.cell) && g.cell > 0 && g.origin.allFinite()) ||
        cell_start_.size() != std::size_t(g.count()) + 1 || cell_start_.front() != 0 ||
        cell_start_.back() > std::int64_t(n) ||
        !std::is_sorted(cell_start_.begin(), cell_start_.end()))
      r.fail("cell grid out of range");
  }

  // Wall contact groups: particle, body, triangle range and the contacts' triangles.
  const WallContactList& w = walls_;
  for (const WallContactList::Group& g : w.groups) {
    bool ok = g.particle >= 0 && std::size_t(g.particle) < n && g.body >= 0 &&
              std::size_t(g.body) < bodies_.size() && g.count >= 0 &&
              g.count <= WallContactList::kMaxContacts && g.first >= 0 && g.first <= g.last &&
              g.last <= std::int64_t(w.triangles.size());
    const std::int64_t nt = ok ? std::int64_t(bodies_[g.body].mesh.triangles.size()) : 0;
    for (std::int64_t k = g.first; ok && k < g.last; ++k)
      ok = w.triangles[k] >= 0 && w.triangles[k] < nt;
    for (int k = 0; ok && k < g.count; ++k)
      ok = g.contact[k].triangle >= -1 && g.contact[k].triangle < nt;
    if (!ok) r.fail("wall contact group out of range");
  }
  const bool ranges_ok = w.range.size() == threads + 1 && w.range.front() == 0 &&
                         w.range.back() == std::int64_t(w.groups.size()) &&
                         std::is_sorted(w.range.begin(), w.range.end());
  if ((!needs_build_ || !w.range.empty()) && !ranges_ok)
    r.fail("wall contact thread ranges out of range");
}

}  // namespace vp::dem
