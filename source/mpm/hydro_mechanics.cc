#include <frost/mpm/cell_loop.h>
#include <frost/mpm/hydro_mechanics.h>
#include <frost/mpm/point_loops.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/vector.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

namespace frost
{
  namespace mpm
  {
    template <int dim>
    HydroMechanics<dim>::HydroMechanics(const BackgroundGrid<dim>                  &grid,
                                        const physics::MaterialParameters          &material,
                                        const MechanicsParameters<dim>             &mechanics,
                                        const HydraulicParameters<dim>             &hydraulics,
                                        std::unique_ptr<physics::StressModels<dim>> stress_models)
        : grid(grid)
        , material(material)
        , mechanics(mechanics)
        , hydraulics(hydraulics)
        , models(std::move(stress_models))
        , scheme(!hydraulics.enabled  ? Scheme::mechanics
                 : !mechanics.enabled ? Scheme::hydraulics
                                      : Scheme::coupled)
        , pressure(grid, hydraulics)
        , h_min(smallest_cell_size(grid))
        , transfer_sums(transfer_fields, grid.rank_independent)
        , liquid_sums(dim, grid.rank_independent)
        , corrector_sums(2 * dim, grid.rank_independent)
    {
      AssertThrow(mechanics.enabled || hydraulics.enabled,
                  dealii::ExcMessage("HydroMechanics needs the mechanics or the hydraulics."));
      AssertThrow(models && models->n_models() > 0,
                  dealii::ExcMessage("HydroMechanics needs an effective-stress model."));
      batches.resize(models->n_models());
      mesh_connection = grid.mesh_changed.connect([this]() { on_mesh_changed(); });
    }


    template <int dim>
    double
    HydroMechanics<dim>::critical_time_step() const
    {
      double rho = 1e300;
      for (const double S_l : {0.0, 1.0})
      {
        const auto n = physics::VolumeFractions::of(material.porosity, S_l);
        rho          = std::min(rho, n.n_s * material.phases.rho_s + n.n_c * material.phases.rho_c);
      }
      // Eq. 20 is a scale (doc/paper_notes.md). The scheme's measured onset of instability lies
      // between 0.7 and 0.8 of it for a drained column and about 0.9 for a dry one (doc/mpm.md), so
      // the limit carries a Courant factor below both.
      return courant_factor * h_min * std::sqrt(rho / models->p_wave_modulus());
    }


    template <int dim>
    std::vector<dealii::types::global_dof_index>
    HydroMechanics<dim>::nodes_in(const BoundaryRegion<dim> &region,
                                  const dealii::IndexSet    &set) const
    {
      std::vector<dealii::types::global_dof_index> nodes;
      for (const auto i : set)
        if (region.contains(current_weights->position(i), grid, h_min))
          nodes.push_back(i);
      return nodes;
    }


    template <int dim>
    void
    HydroMechanics<dim>::find_boundary_nodes()
    {
      // The grid does not move: the nodes of every region are found once.
      for (const auto &c : mechanics.solid_velocity)
        solid_velocity_nodes.push_back(nodes_in(c.region, grid.locally_owned_dofs));
      for (const auto &c : hydraulics.liquid_velocity)
        liquid_velocity_nodes.push_back(nodes_in(c.region, grid.locally_owned_dofs));
      for (const auto &c : hydraulics.pore_pressure)
        drained_nodes.push_back(nodes_in(c.region, grid.locally_relevant_dofs));
      // Faces without a pore pressure or a liquid traction are impermeable (Eq. 2 with no flux
      // through them, the natural condition of the PPE): the liquid's normal velocity there is
      // the solid's. Without it an unloaded liquid would leave a sealed face.
      impermeable_nodes.resize(2 * dim);
      for (unsigned int f = 0; f < 2 * dim; ++f)
      {
        bool open = false;
        for (const auto &c : hydraulics.pore_pressure)
          open |= c.region.on_face() && c.region.boundary_id == f;
        for (const auto &c : hydraulics.liquid_traction)
          open |= c.region.boundary_id == f;
        BoundaryRegion<dim> face;
        face.boundary_id = f;
        if (!open)
          impermeable_nodes[f] = nodes_in(face, grid.locally_owned_dofs);
      }
      boundary_nodes_found = true;
    }


    template <int dim>
    void
    HydroMechanics<dim>::impose_velocities(
        const std::vector<ComponentCondition<dim>>                      &conditions,
        const std::vector<std::vector<dealii::types::global_dof_index>> &nodes,
        std::array<NodalVector, dim>                                    &v,
        const double                                                     time) const
    {
      for (unsigned int k = 0; k < conditions.size(); ++k)
        for (const auto i : nodes[k])
          if (m_s[i] + m_l[i] > 0)
            v[conditions[k].component][i] =
                conditions[k].value->value(current_weights->position(i), time);
    }


    template <int dim>
    void
    HydroMechanics<dim>::add_point_tractions(const MaterialPoints<dim>      &points,
                                             const ParticleGridWeights<dim> &weights,
                                             const double                    time)
    {
      if (mechanics.traction.empty())
        return;
      using Layout = PropertyLayout<dim>;
      // The mixture traction (Eq. 11) acts where the material is: on the outer faces of the
      // domains of the points that formed a face of the grid at generation, integrated with the
      // shape functions there (2-point Gauss per tangential direction, exact for Q1). A load on
      // the grid's face instead would be carried by a thinner layer once the material has moved
      // off the face, and overstress it.
      std::vector<std::pair<dealii::types::global_dof_index, double>> values;
      for (const auto &[p, particle] : numbered(points, weights))
      {
        const auto         props = particle.get_properties();
        const unsigned int faces = static_cast<unsigned int>(props[Layout::boundary_faces]);
        if (faces != 0)
          for (const auto &c : mechanics.traction)
          {
            const unsigned int f = c.region.boundary_id;
            if (!((faces >> f) & 1))
              continue;
            const unsigned int d      = f / 2;
            dealii::Point<dim> centre = particle.get_location();
            centre[d] += (f % 2 == 0 ? -1.0 : 1.0) * props[Layout::domain_half_length + d];
            for (unsigned int q = 0; q < (1u << (dim - 1)); ++q)
            {
              dealii::Point<dim> x      = centre;
              double             weight = 1;
              for (unsigned int e = 0, bit = 0; e < dim; ++e)
                if (e != d)
                {
                  const double l = props[Layout::domain_half_length + e];
                  x[e] += ((q >> bit) & 1 ? 1.0 : -1.0) * l / std::sqrt(3.0);
                  weight *= l;
                  ++bit;
                }
              values.clear();
              weights.shape_values_at(p, x, values);
              for (unsigned int k = 0; k < dim; ++k)
              {
                const double t = c.value[k]->value(x, time);
                for (const auto &[i, N] : values)
                  f_1[k](i) += transfer_sums(5 + 2 * dim + k, N * t * weight);
              }
            }
          }
      }
    }


    template <int dim>
    void
    HydroMechanics<dim>::add_liquid_tractions(const MaterialPoints<dim> &points, const double time)
    {
      if (hydraulics.liquid_traction.empty())
        return;
      // With the force in gradient form a prescribed liquid traction t_l enters as
      // int S (t_l + n_l p n) ds: the boundary term of the integration by parts of Eq. 31.
      const dealii::QGauss<dim - 1> quadrature(2);
      dealii::FEFaceValues<dim>     face_values(
          grid.mapping,
          grid.fe,
          quadrature,
          dealii::update_values | dealii::update_quadrature_points | dealii::update_normal_vectors |
              dealii::update_JxW_values);
      const unsigned int                           n_dofs = grid.fe.n_dofs_per_cell();
      std::vector<dealii::types::global_dof_index> dofs(n_dofs);
      std::array<dealii::Vector<double>, dim>      local;
      for (auto &l : local)
        l.reinit(n_dofs);
      for_each_cell_with_points(
          grid,
          points,
          [&](const auto &cell, auto &)
          {
            bool any = false;
            for (auto &l : local)
              l = 0;
            cell->get_dof_indices(dofs);
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary())
                for (const auto &c : hydraulics.liquid_traction)
                  if (cell->face(f)->boundary_id() == c.region.boundary_id)
                  {
                    any = true;
                    face_values.reinit(cell, f);
                    for (unsigned int q = 0; q < quadrature.size(); ++q)
                    {
                      double p_q = 0, n_l_q = 0;
                      for (unsigned int j = 0; j < n_dofs; ++j)
                      {
                        p_q += face_values.shape_value(j, q) * nodal_p(dofs[j]);
                        n_l_q += face_values.shape_value(j, q) * nodal_nl(dofs[j]);
                      }
                      for (unsigned int d = 0; d < dim; ++d)
                      {
                        const double t = c.value[d]->value(face_values.quadrature_point(q), time) +
                                         n_l_q * p_q * face_values.normal_vector(q)[d];
                        for (unsigned int i = 0; i < n_dofs; ++i)
                          local[d](i) += face_values.shape_value(i, q) * t * face_values.JxW(q);
                      }
                    }
                  }
            if (!any)
              return;
            for (unsigned int d = 0; d < dim; ++d)
              add_exactly(grid.constraints, dofs, local[d], f_2[d], liquid_sums, d);
          });
    }


    template <int dim>
    void
    HydroMechanics<dim>::impose_impermeability()
    {
      for (unsigned int f = 0; f < 2 * dim; ++f)
        for (const auto i : impermeable_nodes[f])
          if (m_s[i] > 0)
            v_l[f / 2][i] = v_s[f / 2][i];
    }


    template <int dim>
    void
    HydroMechanics<dim>::step(MaterialPoints<dim>            &points,
                              const ParticleGridWeights<dim> &weights,
                              const double                    time,
                              const double                    dt,
                              const PointData<double>        &temperature_increment,
                              dealii::TimerOutput            &timer)
    {
      switch (scheme)
      {
        case Scheme::mechanics:
          advance<true, false>(points, weights, time, dt, temperature_increment, timer);
          break;
        case Scheme::hydraulics:
          advance<false, true>(points, weights, time, dt, temperature_increment, timer);
          break;
        case Scheme::coupled:
          advance<true, true>(points, weights, time, dt, temperature_increment, timer);
          break;
      }
    }


    template <int dim>
    template <bool mech, bool hyd>
    void
    HydroMechanics<dim>::advance(MaterialPoints<dim>            &points,
                                 const ParticleGridWeights<dim> &weights,
                                 const double                    time,
                                 const double                    dt,
                                 const PointData<double>        &temperature_increment,
                                 dealii::TimerOutput            &timer)
    {
      current_weights = &weights;
      if (!boundary_nodes_found)
        find_boundary_nodes();
      {
        dealii::TimerOutput::Scope t(timer, "particle to grid");
        particle_to_grid<mech, hyd>(points, weights, time);
        if constexpr (hyd)
          liquid_force(points, weights, time);
      }
      {
        dealii::TimerOutput::Scope t(timer, "predictor");
        predictor<mech, hyd>(time, dt);
      }
      if constexpr (hyd)
      {
        {
          dealii::TimerOutput::Scope t(timer, "PPE assembly");
          assemble_pressure_equation(points, weights, time, dt, temperature_increment);
        }
        pressure.solve(weights, ppe_points, m_s, prescribed, dp, timer);
        dealii::TimerOutput::Scope t(timer, "corrector");
        corrector<mech>(points, weights, time, dt);
      }
      {
        dealii::TimerOutput::Scope t(timer, "grid to particles");
        grid_to_particles<mech, hyd>(points, weights, dt);
      }
      if constexpr (mech)
      {
        dealii::TimerOutput::Scope t(timer, "stress update");
        update_stresses(points, weights, dt, temperature_increment);
      }
      dealii::TimerOutput::Scope t(timer, "point kinematics");
      update_kinematics<mech>(points, weights, dt);
    }


    template <int dim>
    template <bool mech, bool hyd>
    void
    HydroMechanics<dim>::particle_to_grid(const MaterialPoints<dim>      &points,
                                          const ParticleGridWeights<dim> &weights,
                                          const double                    time)
    {
      using Layout        = PropertyLayout<dim>;
      const auto  &phases = material.phases;
      const double k_a    = material.hydraulic_conductivity;
      auto         reinit = [&](NodalVector &v)
      { v.reinit(grid.locally_owned_dofs, grid.locally_relevant_dofs, grid.comm); };
      for (NodalVector *v : {&m_s, &m_l, &drag, &nodal_p, &nodal_nl})
        reinit(*v);
      for (auto *a : {&p_s, &p_l, &f_1, &f_2, &v_s_old, &v_l_old, &v_s, &v_l, &g_s, &g_l})
        for (auto &v : *a)
          reinit(v);
      auto      &sum           = transfer_sums;
      const auto point_data    = access(points, weights);
      const auto transfer_pass = [&]()
      {
        for (NodalVector *v : {&m_s, &m_l, &drag, &nodal_p, &nodal_nl})
          *v = 0;
        for (auto *a : {&p_s, &p_l, &f_1})
          for (auto &v : *a)
            v = 0;
        std::vector<NodalVector *> fields{&m_s, &m_l, &nodal_p, &nodal_nl, &drag};
        for (auto *a : {&p_s, &p_l, &f_1})
          for (auto &v : *a)
            fields.push_back(&v);
        transfer_scatter.run(
            weights,
            sum,
            fields,
            [&](const unsigned int p, NodalScatter::Sink &sink)
            {
              const auto   props = point_data.properties(p);
              const double V     = props[Layout::volume];
              const auto   n     = physics::VolumeFractions::of(props[Layout::porosity],
                                                          props[Layout::liquid_saturation]);
              const double m_sp = props[Layout::solid_mass], m_lp = props[Layout::liquid_mass];
              const double pressure_p = props[Layout::pore_pressure];
              dealii::Tensor<1, dim> grad_p;
              for (unsigned int d = 0; d < dim; ++d)
                grad_p[d] = props[Layout::pressure_gradient + d];
              dealii::SymmetricTensor<2, dim> sigma;
              for (unsigned int c = 0; c < Layout::n_sym; ++c)
                sigma.access_raw_entry(c) = props[Layout::effective_stress + c];
              for (unsigned int d = 0; d < dim; ++d)
                sigma[d][d] -= pressure_p; // total stress (Eq. 4)
              double drag_p = 0;
              if constexpr (hyd)
              {
                const double k_r = std::max(
                    material.freezing_curve.relative_permeability(props[Layout::liquid_saturation]),
                    1e-30);
                drag_p =
                    V * n.n_l * n.n_l * phases.rho_l * material.conductivity_gravity / (k_a * k_r);
              }
              for (unsigned int e = weights.begin(p); e < weights.end(p); ++e)
              {
                const double                  S = weights.value[e];
                const dealii::Tensor<1, dim> &G = weights.gradient[e];
                sink.add(0, e, S * m_sp);
                sink.add(1, e, S * m_lp);
                // APIC: the point's pressure field sampled at the node.
                const double p_at_node =
                    hydraulics.apic ? pressure_p + grad_p * weights.offset[e] : pressure_p;
                sink.add(2, e, S * (m_sp + m_lp) * p_at_node);
                sink.add(3, e, S * (m_sp + m_lp) * n.n_l);
                const dealii::Tensor<1, dim> sigma_G = sigma * G;
                for (unsigned int d = 0; d < dim; ++d)
                {
                  sink.add(5 + d, e, S * m_sp * props[Layout::solid_velocity + d]);
                  sink.add(5 + dim + d, e, S * m_lp * props[Layout::liquid_velocity + d]);
                  if constexpr (mech)
                    sink.add(5 + 2 * dim + d,
                             e,
                             -V * sigma_G[d] + S * (m_sp + m_lp) * mechanics.gravity[d]);
                }
                if constexpr (hyd)
                  sink.add(4, e, S * drag_p);
              }
            });
        if constexpr (mech)
          add_point_tractions(points, weights, time);
        for (NodalVector *v : {&m_s, &m_l, &drag, &nodal_p, &nodal_nl})
          v->compress(dealii::VectorOperation::add);
        for (auto *a : {&p_s, &p_l, &f_1})
          for (auto &v : *a)
            v.compress(dealii::VectorOperation::add);
      };
      transfer_sums.sum(grid.comm, transfer_pass);
      for (const auto i : grid.locally_owned_dofs)
        if (m_s[i] + m_l[i] > 0)
        {
          nodal_p[i] /= m_s[i] + m_l[i];
          nodal_nl[i] /= m_s[i] + m_l[i];
        }
      nodal_p.update_ghost_values();
      nodal_nl.update_ghost_values();
    }


    template <int dim>
    void
    HydroMechanics<dim>::liquid_force(const MaterialPoints<dim>      &points,
                                      const ParticleGridWeights<dim> &weights,
                                      const double                    time)
    {
      // The liquid's force in gradient form, -int S n_l grad p^k + int S n_l rho_l b (Eq. 31
      // before integration by parts, as K_23 of the corrector): it needs no boundary term, so a
      // sealed face holds the liquid whatever its pressure, and a drained one (p = 0) draws it
      // out.
      using Layout           = PropertyLayout<dim>;
      const auto point_data  = access(points, weights);
      const auto liquid_pass = [&]()
      {
        for (auto &v : f_2)
          v = 0;
        liquid_scatter.run(weights,
                           liquid_sums,
                           pointers_to(f_2),
                           [&](const unsigned int q, NodalScatter::Sink &sink)
                           {
                             const auto   props = point_data.properties(q);
                             const double V     = props[Layout::volume];
                             const double n_l =
                                 props[Layout::porosity] * props[Layout::liquid_saturation];
                             dealii::Tensor<1, dim> grad_p;
                             for (unsigned int e = weights.begin(q); e < weights.end(q); ++e)
                               grad_p += nodal_p(weights.node[e]) * weights.gradient[e];
                             for (unsigned int e = weights.begin(q); e < weights.end(q); ++e)
                             {
                               const double S = weights.value[e];
                               for (unsigned int d = 0; d < dim; ++d)
                                 sink.add(d,
                                          e,
                                          S * (-V * n_l * grad_p[d] +
                                               props[Layout::liquid_mass] * mechanics.gravity[d]));
                             }
                           });
        add_liquid_tractions(points, time);
        for (auto &v : f_2)
          v.compress(dealii::VectorOperation::add);
      };
      liquid_sums.sum(grid.comm, liquid_pass);
    }


    template <int dim>
    template <bool mech, bool hyd>
    void
    HydroMechanics<dim>::predictor(const double time, const double dt)
    {
      // Eqs. 15-16, per node and direction:
      //   m_s a + m_l b = P_s + P_l + dt f_1,  -dt D a + (m_l + dt D) b = P_l + dt f_2.
      // Mechanics alone: the liquid moves with the solid. Hydraulics alone: the solid stays.
      for (const auto i : grid.locally_owned_dofs)
      {
        const double M_s = m_s[i], M_l = m_l[i], M = M_s + M_l;
        if (!(M > 0))
          continue;
        const double c = dt * drag[i];
        for (unsigned int d = 0; d < dim; ++d)
        {
          const double vs0 = M_s > 0 ? p_s[d][i] / M_s : 0.0;
          const double vl0 = M_l > 0 ? p_l[d][i] / M_l : vs0;
          v_s_old[d][i]    = vs0;
          v_l_old[d][i]    = vl0;
          const double R1  = p_s[d][i] + p_l[d][i] + dt * f_1[d][i];
          const double R2  = p_l[d][i] + dt * f_2[d][i];
          double       a = 0, b = 0;
          if constexpr (mech && !hyd)
            a = b = R1 / M;
          else if constexpr (!mech)
            b = M_l > 0 ? R2 / (M_l + c) : 0.0;
          else if (M_l <= 1e-14 * M || M_s <= 1e-14 * M)
            a = b = R1 / M; // one phase alone at the node: no relative motion to solve for
          else
          {
            const double det = M_s * (M_l + c) + M_l * c;
            a                = (R1 * (M_l + c) - M_l * R2) / det;
            b                = (M_s * R2 + c * R1) / det;
          }
          v_s[d][i] = a;
          v_l[d][i] = b;
        }
      }
      for (NodalVector *v : {&m_s, &m_l})
        v->update_ghost_values();
      if constexpr (mech)
        impose_velocities(mechanics.solid_velocity, solid_velocity_nodes, v_s, time + dt);
      if constexpr (hyd)
      {
        impose_impermeability();
        impose_velocities(hydraulics.liquid_velocity, liquid_velocity_nodes, v_l, time + dt);
      }
      for (auto *a : {&v_s, &v_l, &v_s_old, &v_l_old})
        for (auto &v : *a)
          v.update_ghost_values();
    }


    template <int dim>
    void
    HydroMechanics<dim>::assemble_pressure_equation(const MaterialPoints<dim>      &points,
                                                    const ParticleGridWeights<dim> &weights,
                                                    const double                    time,
                                                    const double                    dt,
                                                    const PointData<double> &temperature_increment)
    {
      // The points' coefficients of Eq. 17; PressurePoisson assembles and solves.
      using Layout         = PropertyLayout<dim>;
      const auto  &phases  = material.phases;
      const double zeta    = phases.zeta();
      const bool   thermal = !temperature_increment.empty();
      ppe_points.reinit(weights);
      const auto point_data = access(points, weights);
      for_each_point_on_threads(
          weights,
          [&](const unsigned int p)
          {
            const auto   props  = point_data.properties(p);
            const double T      = props[Layout::temperature];
            const auto   n      = physics::VolumeFractions::of(props[Layout::porosity],
                                                        props[Layout::liquid_saturation]);
            const double rho_sc = n.n_s * phases.rho_s + n.n_c * phases.rho_c;
            auto        &data   = ppe_points[p];
            data.volume         = props[Layout::volume];
            // Eq. 17: the solid velocity enters the mass balance with the factor of Eq. 2 less n_l
            // (n_s + n_c - zeta n_c as printed).
            const double solid_factor =
                material.solid_divergence_factor(props[Layout::porosity],
                                                 props[Layout::liquid_saturation]);
            data.diffusion =
                dt * (n.n_l / phases.rho_l + (solid_factor - n.n_l) * (n.n_s + n.n_c) / rho_sc);
            data.storage                  = n.n_l / (phases.K_l * dt);
            double                 div_vs = 0;
            dealii::Tensor<1, dim> relative;
            for (unsigned int e = weights.begin(p); e < weights.end(p); ++e)
            {
              const auto i = weights.node[e];
              for (unsigned int d = 0; d < dim; ++d)
              {
                div_vs += weights.gradient[e][d] * v_s[d](i);
                relative[d] += weights.value[e] * (v_l[d](i) - v_s[d](i));
              }
            }
            data.source = -solid_factor * div_vs;
            if (thermal)
            {
              // Eq. 17's (dS_l/dT) (T^{k+1} - T^k) as the change of S_l over the step (the secant
              // of Eq. 3): the tangent overshoots where the SFCC bends, just below 0 C, and the
              // water would not get back the volume it gave up on freezing (freeze_thaw_mass). The
              // heat step has already set S_l(T^{k+1}).
              const double dT = temperature_increment[p];
              const double dS_l =
                  props[Layout::liquid_saturation] - material.liquid_saturation(T - dT);
              const double phi = props[Layout::porosity];
              data.source -=
                  (zeta * phi * dS_l - physics::mixture_expansivity(phases, n) * dT) / dt;
            }
            data.flux = n.n_l * relative;
          });
      // A drained node gets p-hat minus the points' pressure projected to it. With FLIP the
      // lumped projection of a field that varies within a cell is not its nodal value, and
      // imposing p-hat on it every step would bend the pressure of the points next to the
      // boundary: then a drained node takes the increment of p-hat once it is drained.
      prescribed.clear();
      std::map<dealii::types::global_dof_index, double>             imposed;
      std::map<dealii::types::global_dof_index, dealii::Point<dim>> imposed_at;
      for (unsigned int k = 0; k < hydraulics.pore_pressure.size(); ++k)
        for (const auto i : drained_nodes[k])
          if (m_s[i] > 0)
          {
            const auto  &c        = hydraulics.pore_pressure[k];
            const double value    = c.value->value(weights.position(i), time + dt);
            const auto   previous = drained_pressure.find(i);
            const bool   memory   = !hydraulics.apic && previous != drained_pressure.end();
            prescribed.emplace_back(i, value - (memory ? previous->second : nodal_p[i]));
            imposed[i]    = value;
            imposed_at[i] = weights.position(i);
          }
      drained_pressure.swap(imposed);
      drained_position.swap(imposed_at);
    }


    template <int dim>
    template <bool mech>
    void
    HydroMechanics<dim>::corrector(const MaterialPoints<dim>      &points,
                                   const ParticleGridWeights<dim> &weights,
                                   const double                    time,
                                   const double                    dt)
    {
      // Eqs. 18-19: m_s dv_s = -dt K_13 dp, m_l dv_l = -dt K_23 dp.
      using Layout              = PropertyLayout<dim>;
      const auto point_data     = access(points, weights);
      const auto corrector_pass = [&]()
      {
        for (auto *a : {&g_s, &g_l})
          for (auto &v : *a)
            v = 0;
        std::vector<NodalVector *> fields;
        for (auto *a : {&g_s, &g_l})
          for (auto &v : *a)
            fields.push_back(&v);
        corrector_scatter.run(weights,
                              corrector_sums,
                              fields,
                              [&](const unsigned int p, NodalScatter::Sink &sink)
                              {
                                const auto props = point_data.properties(p);
                                const auto n =
                                    physics::VolumeFractions::of(props[Layout::porosity],
                                                                 props[Layout::liquid_saturation]);
                                const double           V = props[Layout::volume];
                                dealii::Tensor<1, dim> grad_dp;
                                for (unsigned int e = weights.begin(p); e < weights.end(p); ++e)
                                  grad_dp += dp(weights.node[e]) * weights.gradient[e];
                                for (unsigned int e = weights.begin(p); e < weights.end(p); ++e)
                                {
                                  const double S = weights.value[e];
                                  for (unsigned int d = 0; d < dim; ++d)
                                  {
                                    sink.add(d, e, V * (n.n_s + n.n_c) * S * grad_dp[d]);
                                    sink.add(dim + d, e, V * n.n_l * S * grad_dp[d]);
                                  }
                                }
                              });
        for (auto *a : {&g_s, &g_l})
          for (auto &v : *a)
            v.compress(dealii::VectorOperation::add);
      };
      corrector_sums.sum(grid.comm, corrector_pass);
      for (const auto i : grid.locally_owned_dofs)
        for (unsigned int d = 0; d < dim; ++d)
        {
          if (mech && m_s[i] > 0)
            v_s[d][i] -= dt * g_s[d][i] / m_s[i];
          if (m_l[i] > 0)
            v_l[d][i] -= dt * g_l[d][i] / m_l[i];
        }
      if constexpr (mech)
        impose_velocities(mechanics.solid_velocity, solid_velocity_nodes, v_s, time + dt);
      impose_velocities(hydraulics.liquid_velocity, liquid_velocity_nodes, v_l, time + dt);
      for (auto *a : {&v_s, &v_l})
        for (auto &v : *a)
          v.update_ghost_values();
    }


    template <int dim>
    template <bool mech, bool hyd>
    void
    HydroMechanics<dim>::grid_to_particles(MaterialPoints<dim>            &points,
                                           const ParticleGridWeights<dim> &weights,
                                           const double                    dt)
    {
      // Velocities (FLIP blended with PIC), velocity gradient, position, pore pressure.
      using Layout      = PropertyLayout<dim>;
      const double flip = mechanics.flip_fraction;
      velocity_gradient.reinit(weights);
      const auto point_data = access(points, weights);
      for_each_point_on_threads(
          weights,
          [&](const unsigned int p)
          {
            auto                   props = point_data.properties(p);
            dealii::Tensor<1, dim> vs, vl, dvs, dvl;
            dealii::Tensor<2, dim> L;
            double                 dp_p = 0, p_new = 0;
            dealii::Tensor<1, dim> grad_p_new;
            for (unsigned int e = weights.begin(p); e < weights.end(p); ++e)
            {
              const auto   i = weights.node[e];
              const double S = weights.value[e];
              for (unsigned int d = 0; d < dim; ++d)
              {
                vs[d] += S * v_s[d](i);
                vl[d] += S * v_l[d](i);
                dvs[d] += S * (v_s[d](i) - v_s_old[d](i));
                dvl[d] += S * (v_l[d](i) - v_l_old[d](i));
                for (unsigned int k = 0; k < dim; ++k)
                  L[d][k] += v_s[d](i) * weights.gradient[e][k];
              }
              if constexpr (hyd)
              {
                dp_p += S * dp(i);
                p_new += S * (nodal_p(i) + dp(i));
                grad_p_new += (nodal_p(i) + dp(i)) * weights.gradient[e];
              }
            }
            velocity_gradient[p] = L;
            if constexpr (hyd)
            {
              if (hydraulics.apic)
              {
                props[Layout::pore_pressure] = p_new;
                for (unsigned int d = 0; d < dim; ++d)
                  props[Layout::pressure_gradient + d] = grad_p_new[d];
              }
              else
                props[Layout::pore_pressure] += dp_p;
            }
            dealii::Point<dim> x = point_data.location(p);
            for (unsigned int d = 0; d < dim; ++d)
            {
              const double new_vs =
                  flip * (props[Layout::solid_velocity + d] + dvs[d]) + (1 - flip) * vs[d];
              const double new_vl =
                  hyd ? flip * (props[Layout::liquid_velocity + d] + dvl[d]) + (1 - flip) * vl[d]
                      : new_vs;
              props[Layout::solid_velocity + d]  = mech ? new_vs : 0.0;
              props[Layout::liquid_velocity + d] = new_vl;
              if constexpr (mech)
              {
                x[d] += dt * vs[d];
                props[Layout::displacement + d] += dt * vs[d];
              }
            }
            if constexpr (mech)
              point_data.set_location(p, x);
          });
    }


    template <int dim>
    template <bool mech>
    void
    HydroMechanics<dim>::update_kinematics(MaterialPoints<dim>            &points,
                                           const ParticleGridWeights<dim> &weights,
                                           const double                    dt)
    {
      // The new stresses, strain, volume, porosity and GIMP domain from the deformation, then
      // the masses of the phases.
      using Layout           = PropertyLayout<dim>;
      const auto &phases     = material.phases;
      const auto  point_data = access(points, weights);
      for_each_point_on_threads(
          weights,
          [&](const unsigned int p)
          {
            auto props = point_data.properties(p);
            if constexpr (mech)
            {
              const dealii::Tensor<2, dim> dF =
                  dealii::unit_symmetric_tensor<dim>() + dt * velocity_gradient[p];
              const double J = dealii::determinant(dF);
              for (unsigned int c = 0; c < Layout::n_sym; ++c)
                props[Layout::effective_stress + c] = stresses[p].access_raw_entry(c);
              const auto de = dealii::symmetrize(dt * velocity_gradient[p]);
              for (unsigned int c = 0; c < Layout::n_sym; ++c)
                props[Layout::strain + c] += de.access_raw_entry(c);
              props[Layout::volume] *= J;
              // Grains are incompressible: n_s V stays, the pores take the volume
              // change.
              props[Layout::porosity] = 1 - (1 - props[Layout::porosity]) / J;
              for (unsigned int d = 0; d < dim; ++d)
                props[Layout::domain_half_length + d] *= dF[d][d];
            }
            const auto n = physics::VolumeFractions::of(props[Layout::porosity],
                                                        props[Layout::liquid_saturation]);
            props[Layout::solid_mass] =
                (n.n_s * phases.rho_s + n.n_c * phases.rho_c) * props[Layout::volume];
            props[Layout::liquid_mass] = n.n_l * phases.rho_l * props[Layout::volume];
          });
    }


    template class HydroMechanics<2>;
  } // namespace mpm
} // namespace frost
