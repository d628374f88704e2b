#include "virtual_planter/dem/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>

namespace vp::dem {

namespace {

// Calls f(j) for every particle j > i of the 27 cells around i's cell, in ascending cell order
// (so j ascends).
template <typename F>
void for_each_candidate(const ParticleStore& p, const CellGrid& g,
                        const std::vector<std::int64_t>& cell_start, std::int32_t i, F&& f) {
  const Vec3& x = p.position[i];
  const int cx = g.clamp_coord(x.x(), g.origin.x(), g.nx);
  const int cy = g.clamp_coord(x.y(), g.origin.y(), g.ny);
  const int cz = g.clamp_coord(x.z(), g.origin.z(), g.nz);
  for (int ix = std::max(cx - 1, 0); ix <= std::min(cx + 1, g.nx - 1); ++ix)
    for (int iy = std::max(cy - 1, 0); iy <= std::min(cy + 1, g.ny - 1); ++iy) {
      const std::int64_t base = (std::int64_t(ix) * g.ny + iy) * g.nz;
      const std::int64_t c0 = base + std::max(cz - 1, 0), c1 = base + std::min(cz + 1, g.nz - 1);
      for (std::int64_t k = std::max<std::int64_t>(cell_start[c0], i + 1); k < cell_start[c1 + 1];
           ++k)
        f(std::int32_t(k));
    }
}

}  // namespace

void NeighborList::build(const ParticleStore& p, const CellGrid& grid,
                         const std::vector<std::int64_t>& cell_start, double skin, int threads) {
  const std::int32_t n = std::int32_t(p.size());
  std::vector<std::int32_t> count(n, 0);
  // Spheres of one clump never touch each other: they are one rigid body.
  auto close = [&](std::int32_t i, std::int32_t j) {
    const double cut = p.radius[i] + p.radius[j] + skin;
    return (p.position[i] - p.position[j]).squaredNorm() < cut * cut &&
           (p.clump[i] < 0 || p.clump[i] != p.clump[j]);
  };
  // One pass over the candidates: each of `threads` contiguous ranges of particles collects
  // its partners in order, then the ranges are joined (the same list as two passes, for half
  // the distance checks).
  std::vector<std::vector<std::int32_t>> found(threads);
  auto first_of = [&](int t) { return std::int32_t(std::int64_t(n) * t / threads); };
#pragma omp parallel num_threads(threads) if (n >= 4096)
  {
    const int team = omp_get_num_threads(), me = omp_get_thread_num();
    for (int t = me; t < threads; t += team) {
      std::vector<std::int32_t>& buf = found[t];
      for (std::int32_t i = first_of(t); i < first_of(t + 1); ++i) {
        const std::size_t before = buf.size();
        for_each_candidate(p, grid, cell_start, i, [&](std::int32_t j) {
          if (close(i, j)) buf.push_back(j);
        });
        count[i] = std::int32_t(buf.size() - before);
      }
    }
  }
  offset.assign(n + 1, 0);
  for (std::int32_t i = 0; i < n; ++i) offset[i + 1] = offset[i] + count[i];
  partner.resize(offset[n]);
  for (int t = 0; t < threads; ++t)
    std::copy(found[t].begin(), found[t].end(), partner.begin() + offset[first_of(t)]);
  history.resize(partner.size());
  active.assign(partner.size(), 0);

  partition(std::vector<std::uint8_t>(n, 1), threads);
}

void NeighborList::partition(const std::vector<std::uint8_t>& evaluate, int threads) {
  const std::int32_t n = std::int32_t(offset.size()) - 1;
  std::vector<std::int64_t> work(n + 1, 0);
  for (std::int32_t i = 0; i < n; ++i) {
    std::int64_t w = 0;
    if (evaluate[i])
      for (std::int64_t k = offset[i]; k < offset[i + 1]; ++k) w += 1 + kContactCost * active[k];
    work[i + 1] = work[i] + w;
  }
  // Thread ranges of about equal work (at least one particle each where possible).
  range.assign(threads + 1, n);
  range[0] = 0;
  for (int t = 1; t < threads; ++t) {
    const std::int64_t target = work[n] * t / threads;
    range[t] = std::int32_t(std::lower_bound(work.begin(), work.end(), target) - work.begin());
    range[t] = std::max(range[t], range[t - 1]);
  }
}

void NeighborList::take_history(const NeighborList& old,
                                const std::vector<std::int32_t>& new_to_old, int threads) {
  if (old.partner.empty()) return;
  const std::int32_t n = std::int32_t(offset.size()) - 1;
  // Particles added since the old build have slots beyond its lists: they had no contacts.
  const std::int32_t old_n = std::int32_t(old.offset.size()) - 1;
  auto find = [&](std::int32_t a, std::int32_t b) -> std::int64_t {
    if (a >= old_n || b >= old_n) return -1;
    for (std::int64_t k = old.offset[a]; k < old.offset[a + 1]; ++k)
      if (old.partner[k] == b) return k;
    return -1;
  };
#pragma omp parallel for schedule(static) num_threads(threads) if (n >= 4096)
  for (std::int32_t i = 0; i < n; ++i)
    for (std::int64_t k = offset[i]; k < offset[i + 1]; ++k) {
      const std::int32_t oi = new_to_old[i], oj = new_to_old[partner[k]];
      if (const std::int64_t a = find(oi, oj); a >= 0) {
        history[k] = old.history[a];
        active[k] = old.active[a];
      } else if (const std::int64_t b = find(oj, oi); b >= 0) {
        history[k].shear = -old.history[b].shear;
        history[k].delta_max = old.history[b].delta_max;
        active[k] = old.active[b];
      }
    }
}

}  // namespace vp::dem
