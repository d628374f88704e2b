#include "virtual_planter/dem/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>

namespace vp::dem {

namespace {

// The slot ranges [first, last) of the 27 cells around i's cell that can hold a partner j > i,
// in ascending order (so j ascends): a column of three cells along z is one contiguous range
// (cells are numbered z fastest). Returns how many (at most 9).
struct SlotRange {
  std::int32_t first, last;
};
int candidate_ranges(const Vec3& x, const CellGrid& g, const std::vector<std::int64_t>& cell_start,
                     std::int32_t i, SlotRange* out) {
  const int cx = g.clamp_coord(x.x(), g.origin.x(), g.nx);
  const int cy = g.clamp_coord(x.y(), g.origin.y(), g.ny);
  const int cz = g.clamp_coord(x.z(), g.origin.z(), g.nz);
  int count = 0;
  for (int ix = std::max(cx - 1, 0); ix <= std::min(cx + 1, g.nx - 1); ++ix)
    for (int iy = std::max(cy - 1, 0); iy <= std::min(cy + 1, g.ny - 1); ++iy) {
      const std::int64_t base = (std::int64_t(ix) * g.ny + iy) * g.nz;
      const std::int64_t c0 = base + std::max(cz - 1, 0), c1 = base + std::min(cz + 1, g.nz - 1);
      const std::int64_t first = std::max<std::int64_t>(cell_start[c0], i + 1);
      if (first < cell_start[c1 + 1])
        out[count++] = {std::int32_t(first), std::int32_t(cell_start[c1 + 1])};
    }
  return count;
}

}  // namespace

void NeighborList::build(const ParticleStore& p, const CellGrid& grid,
                         const std::vector<std::int64_t>& cell_start, double skin, int threads) {
  const std::int32_t n = std::int32_t(p.size());
  const double* pos = p.position.empty() ? nullptr : p.position.front().data();
  const double* rad = p.radius.data();
  const bool clumps =
      std::any_of(p.clump.begin(), p.clump.end(), [](std::int32_t c) { return c >= 0; });
  std::vector<std::int32_t> count(n, 0);
  // Each of `threads` contiguous ranges of particles collects its partners in order, then the
  // ranges are joined. Every candidate is written and kept where it is close: no branch on the
  // distance, which a bed's mix of neighbours and non-neighbours mispredicts.
  std::vector<std::vector<std::int32_t>> found(threads);
  std::vector<std::int64_t> used(threads, 0);
  auto first_of = [&](int t) { return std::int32_t(std::int64_t(n) * t / threads); };
#pragma omp parallel num_threads(threads) if (n >= 4096)
  {
    const int team = omp_get_num_threads(), me = omp_get_thread_num();
    for (int t = me; t < threads; t += team) {
      std::vector<std::int32_t>& buf = found[t];
      buf.resize(8 * std::size_t(first_of(t + 1) - first_of(t)) + 64);
      std::int64_t end = 0;
      for (std::int32_t i = first_of(t); i < first_of(t + 1); ++i) {
        SlotRange ranges[9];
        const int nr = candidate_ranges(p.position[i], grid, cell_start, i, ranges);
        std::int64_t candidates = 0;
        for (int r = 0; r < nr; ++r) candidates += ranges[r].last - ranges[r].first;
        if (buf.size() < std::size_t(end + candidates)) buf.resize(2 * buf.size() + candidates);
        std::int32_t* const out = buf.data() + end;
        const double xi = pos[3 * i], yi = pos[3 * i + 1], zi = pos[3 * i + 2], ri = rad[i];
        std::int64_t kept = 0;
        for (int r = 0; r < nr; ++r)
          for (std::int32_t j = ranges[r].first; j < ranges[r].last; ++j) {
            const double dx = xi - pos[3 * j], dy = yi - pos[3 * j + 1], dz = zi - pos[3 * j + 2];
            const double cut = ri + rad[j] + skin;
            out[kept] = j;
            kept += dx * dx + dy * dy + dz * dz < cut * cut;
          }
        // Spheres of one clump never touch each other: they are one rigid body.
        if (clumps && p.clump[i] >= 0)
          kept = std::remove_if(out, out + kept,
                                [&](std::int32_t j) { return p.clump[j] == p.clump[i]; }) -
                 out;
        count[i] = std::int32_t(kept);
        end += kept;
      }
      used[t] = end;
    }
  }
  offset.assign(n + 1, 0);
  for (std::int32_t i = 0; i < n; ++i) offset[i + 1] = offset[i] + count[i];
  partner.resize(offset[n]);
  for (int t = 0; t < threads; ++t)
    std::copy(found[t].begin(), found[t].begin() + used[t], partner.begin() + offset[first_of(t)]);
  history.resize(partner.size());
  active.assign(partner.size(), 0);
}

void NeighborList::partition(const std::vector<std::uint8_t>& evaluate,
                             const std::vector<std::int64_t>& extra, int threads) {
  const std::int32_t n = std::int32_t(offset.size()) - 1;
  std::vector<std::int64_t> work(n + 1, 0);
#pragma omp parallel for schedule(static) num_threads(threads) if (n >= 4096)
  for (std::int32_t i = 0; i < n; ++i) {
    std::int64_t w = extra[i];
    if (evaluate[i])
      for (std::int64_t k = offset[i]; k < offset[i + 1]; ++k) w += 1 + kContactCost * active[k];
    work[i + 1] = w;
  }
  for (std::int32_t i = 0; i < n; ++i) work[i + 1] += work[i];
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
