#pragma once

#include <frost/base/columns.h>
#include <frost/dem/rve_state.h>

#include <string>
#include <vector>

namespace frost
{
  namespace dem
  {
    /**
     * Writes RVE states as named columns under @p prefix (for example "rves/"), one column per
     * field: per RVE (prefix + "n_grains", "cell", "ice_saturation", ...), per grain of all of them
     * one after the other (prefix + "grains/sx", ...) and per contact pair (prefix + "pairs/ft",
     * ...). Collective over the ranks of @p out, each giving its own states. A column is gathered
     * from all states at a time and released before the next, so that writing costs the memory
     * of the largest field, not of the whole state (doc/checkpoints.md).
     */
    void
    write_state_columns(ColumnWriter                        &out,
                        const std::string                   &prefix,
                        const std::vector<const RveState *> &states);

    /**
     * Reads back the states write_state_columns() wrote on this rank. Each is checked as a state
     * file is (state_defect()); throws StateFileError naming @p source and the reason.
     */
    std::vector<RveState>
    read_state_columns(ColumnReader &in, const std::string &prefix, const std::string &source);
  } // namespace dem
} // namespace frost
