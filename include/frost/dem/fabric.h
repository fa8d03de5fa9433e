#pragma once

#include <frost/dem/contact_force.h>
#include <frost/dem/rve_state.h>

#include <string>
#include <vector>

namespace frost
{
  namespace dem
  {
    /**
     * Contact-normal fabric of an RVE over the contacts that carry force. In 2D the density of
     * normals is fitted by E(theta) = (1 + a cos 2(theta - theta_a)) / (2 pi) (the second-order
     * Fourier approximation of the paper's rose diagrams); with the fabric tensor
     * F = <n (x) n>, a cos 2 theta_a = 2 (F_xx - F_yy) and a sin 2 theta_a = 4 F_xy.
     */
    struct Fabric
    {
      Mat2         tensor;                  ///< <n (x) n>, trace 1
      double       anisotropy          = 0; ///< a
      double       principal_direction = 0; ///< theta_a (rad, in (-pi/2, pi/2])
      unsigned int n_contacts          = 0;
      /// Fraction of contact normals in each of the equal bins of [0, pi) (normals are
      /// directions: theta and theta + pi are the same).
      std::vector<double> histogram;
    };

    Fabric
    contact_fabric(const RveState &state, unsigned int n_bins = 18);

    /// One contact as seen in a snapshot: the branch from grain i to grain j's periodic image.
    struct ContactRecord
    {
      std::uint32_t i, j;
      Vec2          xi, xj;           ///< centres (m), xj at the image that touches i
      double        normal_force;     ///< N, compression positive
      double        tangential_force; ///< N
      bool          bonded;
    };

    /// The force-carrying contacts of @p state under @p law.
    std::vector<ContactRecord>
    contact_records(const RveState &state, const ContactLaw &law);

    /**
     * Writes PREFIX_grains.csv (id,x,y,r0,r) and PREFIX_contacts.csv
     * (i,j,xi,yi,xj,yj,fn,ft,bonded) and PREFIX_cell.csv (the cell vectors), for force-chain
     * and rose-diagram plots. Positions are Cartesian, grains wrapped into the cell.
     */
    void
    write_snapshot(const RveState &state, const ContactLaw &law, const std::string &prefix);
  } // namespace dem
} // namespace frost
