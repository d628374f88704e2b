// Half neighbour list (each pair once, partner j > i) of particles sorted by cell, in CSR form,
// with the per-contact history stored beside each entry. Built from the cell grid with a
// Verlet skin: pairs closer than r_i + r_j + skin are listed, so the list stays valid until some
// particle has moved more than skin / 2 (Verlet 1967; Allen & Tildesley, ch. 5.3).
//
// For OpenMP without atomics, particles are split into contiguous thread ranges; the entries of
// i whose partner lies beyond i's range are "boundary" entries (a suffix of i's list, since
// partners are ascending): the thread of i computes them and stages the partner's force, which
// the partner's thread adds after the others (Simulation::apply_staged), so forces are summed in
// the same order on every run with the same thread count.
#pragma once

#include <cstdint>
#include <vector>

#include "virtual_planter/dem/cell_grid.hpp"
#include "virtual_planter/dem/contact_history.hpp"
#include "virtual_planter/dem/particle_store.hpp"

namespace vp::dem {

struct NeighborList {
  std::vector<std::int64_t> offset;     // size n + 1
  std::vector<std::int32_t> partner;    // j > i, ascending within each i
  std::vector<ContactHistory> history;  // valid where active
  std::vector<std::uint8_t> active;     // 1: the pair overlapped at the last evaluation
  std::vector<std::int32_t> range;      // thread t owns particles [range[t], range[t+1])

  // Lists every pair of `p` (already sorted by cell; cell_start is the CSR of particles per
  // cell) closer than r_i + r_j + skin, every entry inactive, on `threads` threads; partition()
  // then makes the thread ranges.
  void build(const ParticleStore& p, const CellGrid& grid,
             const std::vector<std::int64_t>& cell_start, double skin, int threads);

  // Thread ranges of about equal work over the entries that are evaluated (those of particles
  // with evaluate[i] != 0): an entry costs 1, and kContactCost more where its pair overlapped at
  // the last evaluation (the gather, the contact law and the scatter); particle i adds
  // extra[i] (its wall contacts, Simulation::refresh_evaluation). Costs measured on the
  // planter-in-soil case (docs/benchmarks.md).
  static constexpr std::int64_t kContactCost = 4;
  void partition(const std::vector<std::uint8_t>& evaluate, const std::vector<std::int64_t>& extra,
                 int threads);

  // Copies the history of `old` (built on the previous slot order) onto the pairs of this list;
  // new_to_old maps this list's slots to the old slots. A pair found under the other particle
  // of the old list gets the negated tangential spring (the spring is i's relative to j).
  void take_history(const NeighborList& old, const std::vector<std::int32_t>& new_to_old,
                    int threads);
};

}  // namespace vp::dem
