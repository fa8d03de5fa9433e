#pragma once

#include <string>

namespace frost
{
  /**
   * OUTPUT/records.h5 ('Output/Records = hdf5'): the run's records in one HDF5 file, a dataset per
   * probe (/probes/NAME: time and the probe's fields, a row per record) and per snapshot
   * (/snapshots/t=TIME/particles and, with DEM RVEs, /snapshots/t=TIME/rve_PROBE/grains,
   * contacts, cell), and, with @p model_record (the file name of the model's record, e.g. the DEM
   * RVEs' rves.csv), a dataset named by its stem (/rves). Each dataset has the attributes "columns"
   * and "units" (comma-separated), the file the attribute "parameters" with the parameter file of
   * the run.
   *
   * The file is rebuilt from the CSV records (probes.csv and the snapshot files, which the run
   * appends to as it goes and a restart continues) and replaces the previous one atomically, so
   * that a run killed at any moment leaves a complete records.h5 of an earlier output. Called by
   * rank 0 alone. Throws WriteError if it cannot be written.
   */
  void
  write_records_file(const std::string &directory,
                     const std::string &parameters,
                     const std::string &model_record = "");
} // namespace frost
