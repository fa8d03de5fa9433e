#pragma once

#include <frost/mpm/exact_sum.h>
#include <frost/mpm/hydraulic_parameters.h>
#include <frost/mpm/mechanics_parameters.h>
#include <frost/mpm/particle_to_grid.h>
#include <frost/mpm/point_data.h>
#include <frost/mpm/point_loops.h>
#include <frost/mpm/pressure_poisson.h>
#include <frost/mpm/shape_functions.h>
#include <frost/physics/effective_stress_model.h>
#include <frost/physics/material_parameters.h>
#include <frost/physics/stress_model_registry.h>

#include <deal.II/base/timer.h>

#include <array>
#include <map>
#include <memory>
#include <vector>

namespace frost
{
  namespace mpm
  {
    /**
     * The hydro-mechanical part of one semi-implicit MPM step (paper Sec. 3.1, steps 2-4 of its
     * Fig. 5; doc/architecture.md, "One step of the MPM scene", step 3), after the temperature:
     * 1. masses, momenta, drag and forces of solid (grains + ice) and liquid to the grid
     *    (lumped Eqs. 27-31);
     * 2. predictor (Eqs. 15-16, 25-26): per node and direction a 2 x 2 solve with the drag
     *    implicit, so a low permeability does not limit the step;
     * 3. the pressure Poisson equation (Eqs. 17, 32-37) for the pressure increment;
     * 4. corrector (Eqs. 18-19, 38-41) and the velocity boundary conditions;
     * 5. back to the points: velocities (FLIP/PIC), positions, velocity gradient, pressure;
     * 6. the effective stress of all points in one batched call with dt grad v_s and dT
     *    (Eq. 51), then volume, porosity, masses and the GIMP domain from the deformation.
     * With mechanics off the solid stays in place (v_s = 0); with hydraulics off the liquid moves
     * with the solid and the pore pressure is kept.
     */
    template <int dim>
    class HydroMechanics
    {
    public:
      /// @p stress_models are the effective-stress models of the materials (owned from then on).
      HydroMechanics(const BackgroundGrid<dim>                  &grid,
                     const physics::MaterialParameters          &material,
                     const MechanicsParameters<dim>             &mechanics,
                     const HydraulicParameters<dim>             &hydraulics,
                     std::unique_ptr<physics::StressModels<dim>> stress_models);

      /// Connected to the grid's mesh_changed signal with its address: neither copied nor moved.
      HydroMechanics(const HydroMechanics &) = delete;
      HydroMechanics &
      operator=(const HydroMechanics &) = delete;

      /// Sets the points' effective stress to what the model starts from (initial_stresses).
      void
      initialize_stresses(MaterialPoints<dim> &points);

      /// The effective-stress models of the materials.
      physics::StressModels<dim> &
      stress_models()
      {
        return *models;
      }

      /**
       * Advances the points from @p time to @p time + @p dt. @p weights are those of the points'
       * current positions; @p temperature_increment holds T^{k+1} - T^k per point (in the weights'
       * numbering), empty when the thermal part is off.
       */
      void
      step(MaterialPoints<dim>            &points,
           const ParticleGridWeights<dim> &weights,
           double                          time,
           double                          dt,
           const PointData<double>        &temperature_increment,
           dealii::TimerOutput            &timer);

      /// Courant factor on the p-wave scale of Eq. 20 (measured, doc/mpm.md).
      static constexpr double courant_factor = 0.6;

      /// The p-wave part of Eq. 20: 0.6 h_min sqrt(rho_sc / M), the least favourable of the
      /// frozen and unfrozen states.
      double
      critical_time_step() const;

      const PressurePoisson<dim> &
      pressure_solver() const
      {
        return pressure;
      }

      /// State kept between steps beyond the points' properties (for a checkpoint): the pore
      /// pressures last imposed on drained nodes (FLIP transfer of p).
      std::string
      serialize() const;

      /// Restores serialize()'s state and drops the AMG hierarchy (see PressurePoisson).
      void
      deserialize(const std::string &bytes);

      /// Drops the AMG hierarchy of the pressure solver.
      void
      reset_preconditioner()
      {
        pressure.reset_preconditioner();
      }

      /// Nodal fields of the last step (for output).
      const NodalVector &
      nodal_pressure() const
      {
        return nodal_p;
      }

    private:
      /// The three schemes of the step, chosen once from the two switches: the liquid moving
      /// with the solid (mechanics alone), the solid at rest (hydraulics alone), or both.
      enum class Scheme
      {
        mechanics,
        hydraulics,
        coupled
      };

      /// The step of one scheme; each phase below is compiled for it, so no loop tests the
      /// switches.
      template <bool mech, bool hyd>
      void
      advance(MaterialPoints<dim>            &points,
              const ParticleGridWeights<dim> &weights,
              double                          time,
              double                          dt,
              const PointData<double>        &temperature_increment,
              dealii::TimerOutput            &timer);

      /// 1. Masses, momenta, drag, nodal pressure and porosity, and the mixture force to the
      ///    grid (lumped Eqs. 27-31).
      template <bool mech, bool hyd>
      void
      particle_to_grid(const MaterialPoints<dim>      &points,
                       const ParticleGridWeights<dim> &weights,
                       double                          time);

      /// 1. The liquid's force f_2 in gradient form, with the prescribed liquid tractions.
      void
      liquid_force(const MaterialPoints<dim>      &points,
                   const ParticleGridWeights<dim> &weights,
                   double                          time);

      /// 2. The predictor (Eqs. 15-16) and the velocity conditions.
      template <bool mech, bool hyd>
      void
      predictor(double time, double dt);

      /// 3. The points' coefficients of the pressure Poisson equation (Eq. 17) and the increments
      ///    prescribed on drained nodes.
      void
      assemble_pressure_equation(const MaterialPoints<dim>      &points,
                                 const ParticleGridWeights<dim> &weights,
                                 double                          time,
                                 double                          dt,
                                 const PointData<double>        &temperature_increment);

      /// 4. The corrector (Eqs. 18-19) and the velocity conditions.
      template <bool mech>
      void
      corrector(const MaterialPoints<dim>      &points,
                const ParticleGridWeights<dim> &weights,
                double                          time,
                double                          dt);

      /// 5. Velocities, velocity gradient, position and pore pressure back to the points.
      template <bool mech, bool hyd>
      void
      grid_to_particles(MaterialPoints<dim>            &points,
                        const ParticleGridWeights<dim> &weights,
                        double                          dt);

      /// 6. The effective stress of all points, in one call per model (Eq. 51); the points'
      /// histories (PropertyLayout::rve, ::deformation_history) as their models keep them.
      void
      update_stresses(MaterialPoints<dim>            &points,
                      const ParticleGridWeights<dim> &weights,
                      double                          dt,
                      const PointData<double>        &temperature_increment);

      /// 6. Stress, strain, volume, porosity, GIMP domain and masses from the deformation.
      template <bool mech>
      void
      update_kinematics(MaterialPoints<dim>            &points,
                        const ParticleGridWeights<dim> &weights,
                        double                          dt);

      /// The locally owned or relevant (@p set) nodes of @p region.
      std::vector<dealii::types::global_dof_index>
      nodes_in(const BoundaryRegion<dim> &region, const dealii::IndexSet &set) const;

      /// Finds the nodes of every boundary condition and of the impermeable faces.
      void
      find_boundary_nodes();

      /// After the mesh changed (BackgroundGrid::mesh_changed): the smallest cell, the boundary
      /// node lists (found again at the next step), the pressure equation's pattern and AMG, and
      /// the drained-node pressures carried to the nodes at the same positions.
      void
      on_mesh_changed();

      /// Sets the prescribed components of @p v at @p time on the nodes of each condition that
      /// carry material.
      void
      impose_velocities(const std::vector<ComponentCondition<dim>>                      &conditions,
                        const std::vector<std::vector<dealii::types::global_dof_index>> &nodes,
                        std::array<NodalVector, dim>                                    &v,
                        double time) const;

      /// The mixture tractions (Eq. 11) on the surface points' domain faces.
      void
      add_point_tractions(const MaterialPoints<dim>      &points,
                          const ParticleGridWeights<dim> &weights,
                          double                          time);

      /// The prescribed liquid tractions (Eq. 12) with the boundary term of the gradient form.
      void
      add_liquid_tractions(const MaterialPoints<dim> &points, double time);

      /// On the faces with neither a pore pressure nor a liquid traction: v_l . n = v_s . n.
      void
      impose_impermeability();

      const BackgroundGrid<dim>                  &grid;
      MeshChangedSignal::Connection               mesh_connection;
      const physics::MaterialParameters          &material;
      const MechanicsParameters<dim>             &mechanics;
      const HydraulicParameters<dim>             &hydraulics;
      std::unique_ptr<physics::StressModels<dim>> models;
      Scheme                                      scheme;
      PressurePoisson<dim>                        pressure;
      double                                      h_min;

      /// Fields of the first transfer: m_s, m_l, p, n_l, drag, then P_s, P_l and f_1 by
      /// component.
      static constexpr unsigned int transfer_fields = 5 + 3 * dim;
      /// Exact sums (ExactSums) of the first transfer, of f_2 and of the corrector's K dp.
      ExactSums transfer_sums, liquid_sums, corrector_sums;
      /// The per-thread arrays of those sums.
      NodalScatter transfer_scatter, liquid_scatter, corrector_scatter;

      NodalVector                  m_s, m_l, drag, nodal_p, nodal_nl, dp;
      std::array<NodalVector, dim> p_s, p_l, f_1, f_2, v_s_old, v_l_old, v_s, v_l, g_s, g_l;
      // Per-point scratch, reused between steps.
      PointData<PressurePointData<dim>>          ppe_points;
      PointData<unsigned long long>              ids;
      PointData<physics::StressIncrement<dim>>   increments;
      PointData<dealii::SymmetricTensor<2, dim>> stresses;
      PointData<physics::PointHistory<dim>>      histories;
      PointData<dealii::Tensor<2, dim>>          velocity_gradient;
      /// The model of each point (StressModels::model_index of its material id).
      PointData<unsigned int> point_model;
      /// Per model, the points' ids, increments and stresses of one call (several models only).
      struct Batch
      {
        std::vector<unsigned int>                    points;
        std::vector<unsigned long long>              ids;
        std::vector<physics::StressIncrement<dim>>   increments;
        std::vector<dealii::SymmetricTensor<2, dim>> stresses;
        std::vector<physics::PointHistory<dim>>      histories;

        void
        clear()
        {
          points.clear();
          ids.clear();
          increments.clear();
          stresses.clear();
          histories.clear();
        }
      };
      std::vector<Batch>                                              batches;
      std::vector<std::pair<dealii::types::global_dof_index, double>> prescribed;
      const ParticleGridWeights<dim>                                 *current_weights = nullptr;
      /// Pore pressure last imposed on each drained node (locally relevant), and where the node
      /// lies (to carry the pressure over a mesh change).
      std::map<dealii::types::global_dof_index, double>             drained_pressure;
      std::map<dealii::types::global_dof_index, dealii::Point<dim>> drained_position;
      /// Nodes of each velocity and pore-pressure condition, and of each impermeable face.
      std::vector<std::vector<dealii::types::global_dof_index>> solid_velocity_nodes,
          liquid_velocity_nodes, drained_nodes, impermeable_nodes;
      bool boundary_nodes_found = false;
    };
  } // namespace mpm
} // namespace frost
