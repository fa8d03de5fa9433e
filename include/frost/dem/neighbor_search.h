#pragma once

#include <frost/dem/rve_state.h>

#include <vector>

namespace frost
{
  namespace dem
  {
    /**
     * Verlet list of an RVE: every pair of grains closer than r_i + r_j + skin, found with a cell
     * list binned in fractional coordinates. The bins are at least one interaction range wide in
     * the direction normal to each pair of cell faces, so the search stays exact in sheared and
     * rotated cells. The persistent contact state (tangential force, bond) of pairs already in
     * the list is carried over.
     */
    class NeighborSearch
    {
    public:
      /// Rebuilds state.pairs; wraps fractional positions into [0, 1).
      void
      rebuild(RveState &state);

      /// Whether grains have moved (or grown, or the cell deformed) enough that a pair closer
      /// than contact could be missing from the list.
      /// With @p reserve > 0: whether a pair closer than that gap could be missing.
      static bool
      needs_rebuild(const RveState &state, double reserve = 0);

      /// Number of rebuilds since construction.
      unsigned long n_rebuilds = 0;

    private:
      /**
       * The work arrays of a rebuild: one set per thread, not per RVE. A rebuild overwrites
       * them before reading them, so they carry nothing from one RVE to another; held by each
       * of 10,800 RVEs they were a third of a coupled run's memory (doc/dem.md).
       */
      struct Scratch
      {
        std::vector<unsigned int> bin_start, bin_of, sorted, next;
        std::vector<int>          wrap_x, wrap_y;
        std::vector<Pair>         kept;
        std::vector<Pair>         new_pairs;
      };
      static Scratch &
      scratch();
    };
  } // namespace dem
} // namespace frost
