#include <frost/base/input_error.h>
#include <frost/mpm/cell_loop.h>
#include <frost/mpm/heat_transfer.h>
#include <frost/mpm/point_loops.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>

#include <algorithm>
#include <cmath>

namespace frost
{
  namespace mpm
  {


    void
    ThermalParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Heat transfer");
      prm.declare_entry(
          "Enabled",
          "false",
          dealii::Patterns::Bool(),
          "Solve heat conduction with latent heat (Eq. 7). If false, temperatures stay "
          "as they are and the thermal part costs nothing.");
      prm.declare_entry("Fixed temperature",
                        "",
                        dealii::Patterns::Anything(),
                        "Temperatures (C) imposed on boundaries or lines (Eq. 10): 'REGION: "
                        "EXPRESSION; ...' with REGION left, right, bottom, top (or the boundary "
                        "ids 0-3) or segment(x0, y0, x1, y1) (a line heat source: the nodes "
                        "within half a cell of it), and muparser expressions of x, y, t, e.g. "
                        "'top: 5 - 5*sin(2*pi*t)'.");
      prm.declare_entry("Heat flux",
                        "",
                        dealii::Patterns::Anything(),
                        "Heat flux into the body (W/m^2) on boundaries (Eq. 13): 'REGION: "
                        "EXPRESSION; ...' with REGION left, right, bottom, top or 0-3. Boundaries "
                        "in neither list are insulated.");
      prm.declare_entry("Temperature transfer",
                        "APIC",
                        dealii::Patterns::Selection("APIC|FLIP"),
                        "Grid-to-point transfer of temperature: APIC (each point carries a "
                        "temperature gradient; accurate and free of the noise FLIP leaves within "
                        "cells) or FLIP blended with PIC by 'FLIP fraction'. Both conserve heat. "
                        "Only APIC keeps a step-cooled column within 0.15 C of the exact "
                        "solution at 0.2 m cells: FLIP and PIC are off by 0.5-4 C, with or "
                        "without phase change (doc/mpm.md).");
      prm.declare_entry("FLIP fraction",
                        "1",
                        dealii::Patterns::Double(0, 1),
                        "Blend of the grid-to-point temperature transfer: 1 FLIP (increments; "
                        "conserves heat exactly), 0 PIC (interpolated values; smoother).");
      prm.declare_entry(
          "Latent heat form",
          "enthalpy",
          dealii::Patterns::Selection("enthalpy|apparent capacity"),
          "How the nodal update takes the latent heat (Eq. 7 with Eq. 3): 'enthalpy' advances "
          "the node's energy e(T), latent heat included, and takes the temperature of the new "
          "energy, so that a step takes the latent heat in full however far it moves T; "
          "'apparent capacity' divides the heat by C_m + rho_c L_f phi dS_l/dT at the start of "
          "the step, which steps over the latent heat where T moves far in a step (from 0 C, "
          "where dS_l/dT = 0) and is kept for comparison (doc/mpm.md). Without phase change "
          "both are the same.");
      prm.declare_entry("Allow unstable time step",
                        "false",
                        dealii::Patterns::Bool(),
                        "Run even if the time step exceeds the explicit heat-conduction limit.");
      prm.leave_subsection();
    }


    void
    ThermalParameters::parse_parameters(dealii::ParameterHandler &prm, const unsigned int dim)
    {
      prm.enter_subsection("Heat transfer");
      enabled       = prm.get_bool("Enabled");
      flip_fraction = prm.get_double("FLIP fraction");
      transfer      = prm.get("Temperature transfer") == "APIC" ? Transfer::apic : Transfer::flip;
      allow_unstable_step = prm.get_bool("Allow unstable time step");
      latent_heat_form    = prm.get("Latent heat form") == "enthalpy"
                                ? LatentHeatForm::enthalpy
                                : LatentHeatForm::apparent_capacity;
      fixed_temperature   = prm.get("Fixed temperature");
      heat_flux           = prm.get("Heat flux");
      prm.leave_subsection();
      AssertThrow(dim == 2, dealii::ExcNotImplemented());
      const auto fixed =
          parse_scalar_conditions<2>(fixed_temperature, "Heat transfer/Fixed temperature", true);
      const auto flux = parse_scalar_conditions<2>(heat_flux, "Heat transfer/Heat flux", false);
      for (const auto &f : fixed)
        for (const auto &q : flux)
          if (f.region.on_face() && f.region.boundary_id == q.region.boundary_id)
            throw InputError("Subsection 'Heat transfer': boundary '" + f.region.text +
                             "' has both a fixed temperature and a heat flux; give one of them.");
    }


    template <int dim>
    HeatTransfer<dim>::HeatTransfer(const BackgroundGrid<dim>         &grid,
                                    const physics::MaterialParameters &material,
                                    const ThermalParameters           &parameters)
        : grid(grid)
        , material(material)
        , parameters(parameters)
        , enthalpy(material)
        , h_min(smallest_cell_size(grid))
        , enthalpy_form(material.phase_change &&
                        parameters.latent_heat_form == ThermalParameters::LatentHeatForm::enthalpy)
        , capacity_sums(enthalpy_form ? 3 : 2, grid.rank_independent)
        , flow_sums(1, grid.rank_independent)
    {
      fixed = parse_scalar_conditions<dim>(parameters.fixed_temperature,
                                           "Heat transfer/Fixed temperature",
                                           true);
      flux  = parse_scalar_conditions<dim>(parameters.heat_flux, "Heat transfer/Heat flux", false);
      find_grid_data();
      mesh_connection = grid.mesh_changed.connect(
          [this]()
          {
            find_grid_data();
            own_weights.reset();
          });
    }


    template <int dim>
    void
    HeatTransfer<dim>::find_grid_data()
    {
      // The grid does not move: the nodes of each fixed-temperature region change only with the
      // mesh.
      h_min = smallest_cell_size(grid);
      std::map<dealii::types::global_dof_index, dealii::Point<dim>> support;
      dealii::DoFTools::map_dofs_to_support_points(grid.mapping, grid.dof_handler, support);
      fixed_nodes.assign(fixed.size(), {});
      for (unsigned int c = 0; c < fixed.size(); ++c)
        for (const auto &[i, x] : support)
          if (grid.locally_owned_dofs.is_element(i) && fixed[c].region.contains(x, grid, h_min))
            fixed_nodes[c].emplace_back(i, x);
    }


    template <int dim>
    double
    HeatTransfer<dim>::critical_time_step() const
    {
      double ratio = 1e300; // least favourable C / kappa: fully frozen or fully liquid
      for (const double S_l : {0.0, 1.0})
      {
        const auto n = physics::VolumeFractions::of(material.porosity, S_l);
        ratio        = std::min(ratio,
                         physics::heat_capacity(material.phases, n) /
                             physics::thermal_conductivity(material.phases, n));
      }
      return h_min * h_min * ratio / (2 * dim);
    }


    template <int dim>
    double
    HeatTransfer<dim>::heat_content(const MaterialPoints<dim> &points) const
    {
      using Layout = PropertyLayout<dim>;
      double local = 0;
      for (const auto &p : points.particle_handler)
      {
        const auto   props = p.get_properties();
        const double T     = props[Layout::temperature];
        const auto   n =
            physics::VolumeFractions::of(props[Layout::porosity], material.liquid_saturation(T));
        local += props[Layout::volume] * physics::heat_capacity(material.phases, n) * T;
      }
      return dealii::Utilities::MPI::sum(local, grid.comm);
    }


    template <int dim>
    double
    HeatTransfer<dim>::energy(const MaterialPoints<dim> &points) const
    {
      using Layout = PropertyLayout<dim>;
      double local = 0;
      for (const auto &p : points.particle_handler)
      {
        const auto props = p.get_properties();
        local += props[Layout::volume] *
                 enthalpy.energy(props[Layout::temperature], props[Layout::porosity]);
      }
      return dealii::Utilities::MPI::sum(local, grid.comm);
    }


    template <int dim>
    void
    HeatTransfer<dim>::step(MaterialPoints<dim> &points, const double time, const double dt)
    {
      if (!own_weights)
        own_weights = std::make_unique<ParticleGridWeights<dim>>(grid);
      own_weights->compute(points, ShapeFunctionType::standard);
      step(points, *own_weights, time, dt);
    }


    template <int dim>
    void
    HeatTransfer<dim>::step(MaterialPoints<dim>                     &points,
                            const ParticleGridWeights<dim>          &weights,
                            const double                             time,
                            const double                             dt,
                            const PointData<dealii::Tensor<1, dim>> *relative_velocity)
    {
      for (NodalVector *v : {&capacity,
                             &temperature,
                             &conduction_temperature,
                             &heat_flow,
                             &new_temperature,
                             &fixed_marker,
                             &nodal_porosity})
        v->reinit(grid.locally_owned_dofs, grid.locally_relevant_dofs, grid.comm);

      // 1. Heat capacity (or, with phase change, volume and porosity) and temperature to the
      //    grid.
      temperature_to_grid(points, weights);
      // The conduction sees the fixed temperatures from the start of the step; the increments
      // handed back to the points are taken from the transferred field, so that the points next
      // to such a boundary are drawn to its temperature.
      conduction_temperature = temperature;
      impose_fixed_temperatures(conduction_temperature, time);
      conduction_temperature.update_ghost_values();

      // 2. Conduction through the points (Eq. 24), convection by the relative liquid flow when
      //    the hydraulics give it, and the boundary heat flux.
      compute_heat_flow(points, weights, time, dt, relative_velocity);

      // 3. Explicit update; fixed temperatures on their boundary nodes. With phase change in
      //    enthalpy form: the node's energy e(T_I; phi_I) grows by dt F_I / V_I and its new
      //    temperature is the one of that energy, so that however far a step moves T the latent
      //    heat is taken in full (the tangent capacity of the apparent-capacity form steps over
      //    it from 0 C, where dS_l/dT = 0).
      for (const auto i : grid.locally_owned_dofs)
      {
        const double T = conduction_temperature[i];
        if (!(capacity[i] > 0))
          new_temperature[i] = T;
        else if (enthalpy_form)
          new_temperature[i] = enthalpy.temperature(enthalpy.energy(T, nodal_porosity[i]) +
                                                        dt * heat_flow[i] / capacity[i],
                                                    nodal_porosity[i],
                                                    T);
        else
          new_temperature[i] = T + dt * heat_flow[i] / capacity[i];
      }
      impose_fixed_temperatures(new_temperature, time + dt, &fixed_marker);
      fixed_marker.update_ghost_values();
      new_temperature.update_ghost_values();

      // 4. Back to the points: APIC (field and gradient) or FLIP increments blended with PIC
      //    values; liquid saturation.
      temperature_to_points(points, weights);
      temperature.swap(new_temperature);
    }


    template <int dim>
    void
    HeatTransfer<dim>::temperature_to_grid(const MaterialPoints<dim>      &points,
                                           const ParticleGridWeights<dim> &weights)
    {
      using Layout              = PropertyLayout<dim>;
      const bool apic           = parameters.transfer == ThermalParameters::Transfer::apic;
      const bool volume_weights = enthalpy_form;
      const auto point_data     = access(points, weights);
      const auto transfer       = [&]()
      {
        capacity       = 0;
        temperature    = 0;
        nodal_porosity = 0;
        std::vector<NodalVector *> fields{&capacity, &temperature};
        if (volume_weights)
          fields.push_back(&nodal_porosity);
        capacity_scatter.run(weights,
                             capacity_sums,
                             fields,
                             [&](const unsigned int p, NodalScatter::Sink &sink)
                             {
                               const auto   props = point_data.properties(p);
                               const double T     = props[Layout::temperature],
                                            phi   = props[Layout::porosity];
                               // Weights: the heat capacity, so that the heat content is
                               // transferred exactly; with phase change the volume, so that T_I is
                               // the mean temperature of the node's soil and V_I e(T_I; phi_I) its
                               // energy (e is affine in phi).
                               const double V = props[Layout::volume];
                               const double VC =
                                   volume_weights ? V : V * material.apparent_heat_capacity(T, phi);
                               // APIC: the point's temperature field T_p + grad T_p . (x - x_p),
                               // sampled at the node. sum_I S_I (x_I - x_p) = 0, so the weighted
                               // sum of T is transferred exactly.
                               dealii::Tensor<1, dim> grad_T;
                               if (apic)
                                 for (unsigned int d = 0; d < dim; ++d)
                                   grad_T[d] = props[Layout::temperature_gradient + d];
                               for (unsigned int e = weights.begin(p); e < weights.end(p); ++e)
                               {
                                 const double T_i = apic ? T + grad_T * weights.offset[e] : T;
                                 sink.add(0, e, weights.value[e] * VC);
                                 sink.add(1, e, weights.value[e] * VC * T_i);
                                 if (volume_weights)
                                   sink.add(2, e, weights.value[e] * V * phi);
                               }
                             });
        capacity.compress(dealii::VectorOperation::add);
        temperature.compress(dealii::VectorOperation::add);
        if (volume_weights)
          nodal_porosity.compress(dealii::VectorOperation::add);
      };
      capacity_sums.sum(grid.comm, transfer);
      for (const auto i : grid.locally_owned_dofs)
      {
        temperature[i]    = capacity[i] > 0 ? temperature[i] / capacity[i] : 0.0;
        nodal_porosity[i] = capacity[i] > 0 ? nodal_porosity[i] / capacity[i] : 0.0;
      }
      temperature.update_ghost_values();
    }


    template <int dim>
    void
    HeatTransfer<dim>::compute_heat_flow(const MaterialPoints<dim>               &points,
                                         const ParticleGridWeights<dim>          &weights,
                                         const double                             time,
                                         const double                             dt,
                                         const PointData<dealii::Tensor<1, dim>> *relative_velocity)
    {
      using Layout          = PropertyLayout<dim>;
      const auto point_data = access(points, weights);
      const auto flow_pass  = [&]()
      {
        heat_flow = 0;
        flow_scatter.run(
            weights,
            flow_sums,
            {&heat_flow},
            [&](const unsigned int p, NodalScatter::Sink &sink)
            {
              const auto             props = point_data.properties(p);
              const double           phi   = props[Layout::porosity];
              const double           V     = props[Layout::volume];
              const double           kappa = material.conductivity(props[Layout::temperature], phi);
              dealii::Tensor<1, dim> grad_T;
              for (unsigned int e = weights.begin(p); e < weights.end(p); ++e)
                grad_T += conduction_temperature(weights.node[e]) * weights.gradient[e];
              double convection = 0;
              if (relative_velocity != nullptr)
                convection = phi * props[Layout::liquid_saturation] * material.phases.rho_l *
                             material.phases.c_l * ((*relative_velocity)[p] * grad_T);
              for (unsigned int e = weights.begin(p); e < weights.end(p); ++e)
                sink.add(
                    0,
                    e,
                    -V * (kappa * (weights.gradient[e] * grad_T) + weights.value[e] * convection));
            });
        if (!flux.empty())
        {
          const unsigned int                           n_dofs = grid.fe.n_dofs_per_cell();
          std::vector<dealii::types::global_dof_index> dofs(n_dofs);
          dealii::Vector<double>                       cell_f(n_dofs);
          const dealii::QGauss<dim - 1>                face_quadrature(2);
          dealii::FEFaceValues<dim>                    face_values(
              grid.mapping,
              grid.fe,
              face_quadrature,
              dealii::update_values | dealii::update_quadrature_points | dealii::update_JxW_values);
          for_each_cell_with_points(
              grid,
              points,
              [&](const auto &cell, auto &)
              {
                cell_f   = 0;
                bool any = false;
                for (const auto &[region, q_hat] : flux)
                  for (const unsigned int f : cell->face_indices())
                    if (cell->face(f)->at_boundary() &&
                        cell->face(f)->boundary_id() == region.boundary_id)
                    {
                      any = true;
                      face_values.reinit(cell, f);
                      for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                      {
                        const double value =
                            q_hat->value(face_values.quadrature_point(q), time + 0.5 * dt);
                        for (unsigned int i = 0; i < n_dofs; ++i)
                          cell_f(i) += face_values.shape_value(i, q) * value * face_values.JxW(q);
                      }
                    }
                if (!any)
                  return;
                cell->get_dof_indices(dofs);
                add_exactly(grid.constraints, dofs, cell_f, heat_flow, flow_sums, 0);
              });
        }
        heat_flow.compress(dealii::VectorOperation::add);
      };
      flow_sums.sum(grid.comm, flow_pass);
    }


    template <int dim>
    void
    HeatTransfer<dim>::temperature_to_points(MaterialPoints<dim>            &points,
                                             const ParticleGridWeights<dim> &weights) const
    {
      // APIC (field and gradient) or FLIP increments blended with PIC values; liquid saturation.
      using Layout            = PropertyLayout<dim>;
      const bool   apic       = parameters.transfer == ThermalParameters::Transfer::apic;
      const double flip       = parameters.flip_fraction;
      const auto   point_data = access(points, weights);
      for_each_point_on_threads(
          weights,
          [&](const unsigned int p)
          {
            auto   props = point_data.properties(p);
            double T     = 0;
            if (apic)
            {
              dealii::Tensor<1, dim> grad_T;
              for (unsigned int e = weights.begin(p); e < weights.end(p); ++e)
              {
                T += weights.value[e] * new_temperature(weights.node[e]);
                grad_T += new_temperature(weights.node[e]) * weights.gradient[e];
              }
              for (unsigned int d = 0; d < dim; ++d)
                props[Layout::temperature_gradient + d] = grad_T[d];
            }
            else
            {
              // FLIP increments from free nodes; a node with a fixed temperature hands
              // its value (PIC), so the points next to it are drawn to the boundary
              // temperature.
              const double T_p   = props[Layout::temperature];
              double       T_pic = 0, T_flip = 0;
              for (unsigned int e = weights.begin(p); e < weights.end(p); ++e)
              {
                const auto   i   = weights.node[e];
                const double T_i = new_temperature(i);
                T_pic += weights.value[e] * T_i;
                T_flip +=
                    weights.value[e] * (fixed_marker(i) > 0 ? T_i : T_p + T_i - temperature(i));
              }
              T = flip * T_flip + (1 - flip) * T_pic;
            }
            props[Layout::temperature]       = T;
            props[Layout::liquid_saturation] = material.liquid_saturation(T);
          });
    }


    template <int dim>
    void
    HeatTransfer<dim>::impose_fixed_temperatures(NodalVector &T,
                                                 const double time,
                                                 NodalVector *marker) const
    {
      if (fixed.empty())
        return;
      for (unsigned int c = 0; c < fixed.size(); ++c)
        for (const auto &[i, x] : fixed_nodes[c])
          if (capacity[i] > 0)
          {
            T[i] = fixed[c].value->value(x, time);
            if (marker != nullptr)
              (*marker)[i] = 1.0;
          }
    }

    template class HeatTransfer<2>;
  } // namespace mpm
} // namespace frost
