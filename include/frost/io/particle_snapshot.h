#pragma once

#include <frost/mpm/material_points.h>

#include <string>

namespace frost
{
  /**
   * Writes OUTPUT/particles_t=TIME.csv (doc/architecture.md, Outputs): one row per material point,
   * sorted by global id so the file does not depend on the partition, with the columns
   * x,y,ux,uy,T,p,Sl,sxx,syy,sxy,phi,V,rve (m, C, Pa; effective stress tension positive; porosity
   * and volume, so that the masses of the phases follow from the file; rve 1 where a DEM RVE
   * gives the point's stress). Rank 0 writes a
   * temporary file and renames it, so a file of this name is always complete. Collective.
   * Returns the file name.
   */
  template <int dim>
  std::string
  write_particle_snapshot(const mpm::MaterialPoints<dim> &points,
                          const std::string              &directory,
                          double                          time,
                          MPI_Comm                        comm);
} // namespace frost
