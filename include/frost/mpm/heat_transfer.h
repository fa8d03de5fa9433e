#pragma once

#include <frost/base/expression.h>
#include <frost/mpm/background_grid.h>
#include <frost/mpm/boundary_conditions.h>
#include <frost/mpm/exact_sum.h>
#include <frost/mpm/material_points.h>
#include <frost/mpm/particle_to_grid.h>
#include <frost/mpm/point_data.h>
#include <frost/mpm/point_loops.h>
#include <frost/mpm/shape_functions.h>
#include <frost/physics/enthalpy.h>
#include <frost/physics/material_parameters.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace frost
{
  namespace mpm
  {
    /**
     * Subsection "Heat transfer": the thermal part of the scheme (Eq. 7, step 2 of the paper's
     * Fig. 5) and its boundary conditions (Eqs. 10 and 13).
     */
    struct ThermalParameters
    {
      bool enabled = false;
      /// How temperatures go from the grid back to the points: APIC (the points carry a
      /// temperature gradient: no null-space noise, little smoothing) or FLIP blended with PIC.
      enum class Transfer
      {
        apic,
        flip
      };
      Transfer transfer = Transfer::apic;
      /// How the nodal update takes the latent heat: the energy with its inverse (robust), or
      /// the apparent heat capacity at the start of the step (the tangent form, for comparison).
      enum class LatentHeatForm
      {
        enthalpy,
        apparent_capacity
      };
      LatentHeatForm latent_heat_form    = LatentHeatForm::enthalpy;
      double         flip_fraction       = 1.0;
      bool           allow_unstable_step = false;
      /// 'REGION: EXPRESSION; ...' as given; checked by parse_parameters.
      std::string fixed_temperature, heat_flux;

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// @p dim bounds the boundary ids (0 .. 2 dim - 1) and the expression variables.
      void
      parse_parameters(dealii::ParameterHandler &prm, unsigned int dim);
    };


    /**
     * Explicit heat conduction on the background grid with the material points as quadrature
     * points (Eq. 7; paper Eq. 14):
     * - without phase change, nodal heat capacity C_I = sum_p N_I(x_p) V_p C_p and nodal
     *   temperature T_I = sum_p N_I V_p C_p T_p / C_I; T_I += dt F_I / C_I;
     * - with phase change, in enthalpy form (default): nodal volume V_I = sum_p N_I V_p, T_I the
     *   volume-weighted mean and phi_I likewise; the node's energy e(T_I; phi_I) (latent heat
     *   included, physics::Enthalpy) grows by dt F_I / V_I and T_I becomes the temperature of the
     *   new energy. The apparent-capacity form (C_p = C_m + rho_c L_f phi dS_l/dT in C_I) is kept
     *   for comparison: it steps over the latent heat where a step moves T far from 0 C;
     * - nodal heat flow F_I = -sum_p V_p kappa_p grad N_I . grad T(x_p) plus the boundary flux;
     *   fixed temperatures imposed on their boundary nodes;
     * - back to the points by APIC (value and gradient) or FLIP (increments) blended with PIC,
     *   then S_l = SFCC(T).
     * Without phase change FLIP changes the points' heat content exactly by the heat that
     * crosses the boundary. With phase change the energy is kept to about 3e-3 of the heat
     * exchanged over a freeze-thaw cycle (tests/mpm/freeze_thaw_energy): the nodes' energies
     * are those of their mean temperatures. doc/mpm.md has the verification against an
     * independent solution. Cells must be axis-parallel boxes (the gradients use the cell
     * extents).
     */
    template <int dim>
    class HeatTransfer
    {
    public:
      HeatTransfer(const BackgroundGrid<dim>         &grid,
                   const physics::MaterialParameters &material,
                   const ThermalParameters           &parameters);

      /// Connected to the grid's mesh_changed signal with its address: neither copied nor moved.
      HeatTransfer(const HeatTransfer &) = delete;
      HeatTransfer &
      operator=(const HeatTransfer &) = delete;

      /**
       * Advances the points' temperature from @p time to @p time + @p dt with the weights of
       * the step (GIMP or standard). @p relative_velocity, v_l - v_s per point in the weights'
       * order, adds the convection of Eq. 14 when the hydraulics give it.
       */
      void
      step(MaterialPoints<dim>                     &points,
           const ParticleGridWeights<dim>          &weights,
           double                                   time,
           double                                   dt,
           const PointData<dealii::Tensor<1, dim>> *relative_velocity = nullptr);

      /// The same with standard MPM weights computed here.
      void
      step(MaterialPoints<dim> &points, double time, double dt);

      /// dt <= h_min^2 (C / kappa)_min / (2 dim), over frozen and unfrozen states
      /// (doc/paper_notes.md on Eq. 20: the explicit heat step is the binding one, not the scale
      /// the paper prints).
      double
      critical_time_step() const;

      /// sum_p V_p C_m(T_p) T_p (J; per unit depth in 2D): the heat content without latent heat.
      double
      heat_content(const MaterialPoints<dim> &points) const;

      /// sum_p V_p e(T_p; phi_p) (J): the energy with latent heat, at each point's porosity
      /// (physics::Enthalpy).
      double
      energy(const MaterialPoints<dim> &points) const;

      /// Nodal temperature of the last step (for output).
      const NodalVector &
      nodal_temperature() const
      {
        return temperature;
      }

    private:
      /// Step 1: C_I = sum_p S_I V_p C_p and T_I = sum_p S_I V_p C_p T_p / C_I; with phase change
      /// the volume V_I = sum_p S_I V_p instead of C_I, and phi_I = sum_p S_I V_p phi_p / V_I.
      void
      temperature_to_grid(const MaterialPoints<dim>      &points,
                          const ParticleGridWeights<dim> &weights);

      /// Step 2: the nodal heat flow F_I.
      void
      compute_heat_flow(const MaterialPoints<dim>               &points,
                        const ParticleGridWeights<dim>          &weights,
                        double                                   time,
                        double                                   dt,
                        const PointData<dealii::Tensor<1, dim>> *relative_velocity);

      /// Step 4: the points' temperatures from the nodal ones.
      void
      temperature_to_points(MaterialPoints<dim>            &points,
                            const ParticleGridWeights<dim> &weights) const;

      /// The owned nodes of each fixed-temperature region and the smallest cell: after set-up and
      /// after the mesh changed (BackgroundGrid::mesh_changed).
      void
      find_grid_data();

      /// Sets the fixed temperatures of @p time on the owned boundary nodes that carry material.
      void
      impose_fixed_temperatures(NodalVector &T, double time, NodalVector *marker = nullptr) const;

      const BackgroundGrid<dim>         &grid;
      MeshChangedSignal::Connection      mesh_connection;
      const physics::MaterialParameters &material;
      const ThermalParameters           &parameters;
      physics::Enthalpy                  enthalpy;
      std::vector<ScalarCondition<dim>>  fixed, flux;
      double                             h_min;
      /// Phase change in enthalpy form: volume weights and the nodal energy update.
      bool enthalpy_form;
      std::vector<std::vector<std::pair<dealii::types::global_dof_index, dealii::Point<dim>>>>
                                                fixed_nodes;
      std::unique_ptr<ParticleGridWeights<dim>> own_weights;
      /// Exact sums (ExactSums) of the capacity and temperature transfer and of the heat flow.
      ExactSums capacity_sums, flow_sums;
      /// The per-thread arrays of those sums.
      NodalScatter capacity_scatter, flow_scatter;
      /// capacity holds C_I, or V_I in enthalpy form; nodal_porosity phi_I (enthalpy form only).
      NodalVector capacity, temperature, conduction_temperature, heat_flow, new_temperature,
          fixed_marker, nodal_porosity;
    };
  } // namespace mpm
} // namespace frost
