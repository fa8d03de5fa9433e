#pragma once

namespace frost
{
  namespace mpm
  {
    /**
     * The layout of the macroscale state in a material point's property array. This is the only
     * place that knows the offsets: everything else indexes particle properties through these
     * names.
     *
     * Vectors take dim entries; symmetric tensors take dim (dim + 1) / 2 entries in the order
     * xx, yy, (zz,) xy (, xz, yz).
     */
    template <int dim>
    struct PropertyLayout
    {
      static constexpr unsigned int n_sym = dim * (dim + 1) / 2;

      static constexpr unsigned int material_id = 0; ///< index of the point's material
      static constexpr unsigned int volume      = 1; ///< current volume (m^3, per unit depth in 2D)
      static constexpr unsigned int initial_volume     = 2;
      static constexpr unsigned int solid_mass         = 3; ///< mass of grains + ice (kg)
      static constexpr unsigned int liquid_mass        = 4; ///< mass of pore liquid (kg)
      static constexpr unsigned int temperature        = 5; ///< T (C)
      static constexpr unsigned int pore_pressure      = 6; ///< p (Pa, compression positive)
      static constexpr unsigned int liquid_saturation  = 7; ///< S_l
      static constexpr unsigned int porosity           = 8; ///< n
      static constexpr unsigned int solid_velocity     = 9; ///< v_s, dim
      static constexpr unsigned int liquid_velocity    = solid_velocity + dim;  ///< v_l, dim
      static constexpr unsigned int displacement       = liquid_velocity + dim; ///< u, dim
      static constexpr unsigned int effective_stress   = displacement + dim;    ///< sigma', n_sym
      static constexpr unsigned int domain_half_length = effective_stress + n_sym; ///< GIMP, dim

      /// Total number of doubles per material point.
      static constexpr unsigned int temperature_gradient = domain_half_length + dim; ///< APIC, dim
      /// Accumulated small strain sum sym(dt grad v_s), n_sym (reset at t = 0 after a preparation
      /// stage, like the displacement).
      static constexpr unsigned int strain = temperature_gradient + dim;
      /// grad p of the point (APIC transfer of the pore pressure), dim.
      static constexpr unsigned int pressure_gradient = strain + n_sym;
      /// Bit f set if the point's domain lay on boundary face f of the grid at generation: the
      /// point carries that face's traction (sum of 2^f, stored as a double).
      static constexpr unsigned int boundary_faces = pressure_gradient + dim;
      /// 1 if a DEM RVE gives the point's effective stress, 0 if a continuum law does (set by the
      /// point's stress model: physics::PointHistory).
      static constexpr unsigned int rve = boundary_faces + 1;
      /// The displacement-gradient increments a DEM RVE at the point would have been driven by
      /// since the start, summed (thermal strain out, Eq. 51), dim x dim by rows (its model
      /// keeps it: physics::PointHistory).
      static constexpr unsigned int deformation_history = rve + 1;
      /// S_c at the point's last stress update (physics::PointHistory::ice_saturation).
      static constexpr unsigned int history_ice_saturation = deformation_history + dim * dim;
      static constexpr unsigned int n_properties           = history_ice_saturation + 1;
    };
  } // namespace mpm
} // namespace frost
