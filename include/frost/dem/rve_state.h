#pragma once

#include <frost/dem/contact_parameters.h>
#include <frost/dem/tensor2.h>

#include <cstdint>
#include <limits>
#include <vector>

namespace frost
{
  namespace dem
  {
    /**
     * The grains of an RVE, as structure of arrays. Positions are fractional coordinates s of the
     * periodic cell (x = H s); velocities are the fluctuations about the homogeneous flow L x.
     */
    struct Grains
    {
      std::vector<double> sx, sy;         ///< fractional position
      std::vector<double> vx, vy;         ///< fluctuating velocity (m/s)
      std::vector<double> rotation;       ///< rotation angle (rad)
      std::vector<double> omega;          ///< angular velocity (rad/s)
      std::vector<double> r0;             ///< dry radius (m)
      std::vector<double> r;              ///< current (soil-ice, Eq. 45) radius (m)
      std::vector<double> inv_mass;       ///< 1 / m
      std::vector<double> inv_inertia;    ///< 1 / I
      std::vector<double> fx, fy, torque; ///< resultant force and torque of the last step

      std::size_t
      size() const
      {
        return sx.size();
      }
      void
      resize(std::size_t n);
    };

    /// Bit flags of a pair.
    enum PairFlags : std::uint32_t
    {
      pair_bonded = 1u, ///< an intact ice bond joins the two grains
      pair_broken = 2u  ///< a bond broke and may not re-form before the ice melts
    };

    /**
     * A candidate pair of the Verlet list with its persistent contact state. Grain j is seen from
     * grain i at the periodic image (image_x, image_y): d = H (s_j - s_i + image).
     *
     * 32 bytes: the pairs are most of what a coupled run streams through memory for each RVE and
     * step, and the images (whole numbers of cell periods, a few at most) need 16 bits. State
     * files keep their 40-byte record (doc/dem.md).
     */
    struct Pair
    {
      std::uint32_t i, j;
      std::int16_t  image_x, image_y;
      std::uint32_t flags; ///< PairFlags
      double        ft;    ///< tangential force along t = (-n_y, n_x), on grain j (N)
      double        gap0;  ///< gap at bond formation (m): bonded overlap = r_i + r_j - |d| + gap0
    };
    static_assert(sizeof(Pair) == 32);

    /// Whether @p image fits a Pair's image.
    inline bool
    valid_pair_image(const long long image)
    {
      return image >= std::numeric_limits<std::int16_t>::min() &&
             image <= std::numeric_limits<std::int16_t>::max();
    }

    /// Cumulative bond events.
    struct BondCounters
    {
      std::uint64_t formed = 0, broken_tension = 0, broken_shear = 0, melted = 0;
    };

    /**
     * The complete state of an RVE: what a state file holds and what continues a run bitwise.
     */
    struct RveState
    {
      ContactParameters parameters;
      Grains            grains;
      Mat2              cell;                 ///< H: columns are the cell vectors (m)
      Mat2              reference_cell;       ///< H_0 of the prepared packing
      double            initial_porosity = 0; ///< phi_0 of Eq. 45
      double            ice_saturation   = 0; ///< S_c
      double            time_step        = 0; ///< DEM time step (s)
      double            time_step_radius = 0; ///< largest radius the time step was computed for
      Mat2              previous_velocity_gradient; ///< L of the last step (moved the cell to now)
      std::uint64_t     n_steps = 0;
      BondCounters      bonds;
      std::vector<Pair> pairs;              ///< Verlet list with contact state, sorted by (i, j)
      std::vector<double> list_sx, list_sy; ///< positions when the list was built
      std::vector<double> list_r;           ///< radii when the list was built
      Mat2                list_cell;        ///< H when the list was built
      double              list_skin = 0;    ///< skin of the current list (m)
      Mat2                stress;           ///< Love-Weber stress of the last step (Pa), tension +
      double              sum_contact_force = 0; ///< sum of |f| over contacts of the last step
      double              sum_net_force     = 0; ///< sum of |net force| over grains, last step
      double              max_overlap       = 0; ///< largest overlap / harmonic radius, last step
      std::uint32_t       n_contacts        = 0; ///< pairs that carried force in the last step
      std::uint32_t       n_bonds           = 0; ///< intact bonds after the last step
      /// 1 when fx, fy, torque and stress are those of the current positions, radii and law (the
      /// end of the last step); 0 after a change that makes them stale.
      std::uint32_t forces_current = 0;
    };
  } // namespace dem
} // namespace frost
