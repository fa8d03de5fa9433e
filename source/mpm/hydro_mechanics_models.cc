// The hydro-mechanics' dealings with the effective-stress models (the batched calls per model)
// and the state it keeps across steps and mesh changes (drained-node pressures, boundary node
// lists). Apart from the step's hot loops (hydro_mechanics.cc), whose inlining the compiler
// decides per file.
#include <frost/mpm/hydro_mechanics.h>

#include <deal.II/dofs/dof_tools.h>

#include <cstring>
#include <map>

namespace frost
{
  namespace mpm
  {
    template <int dim>
    void
    HydroMechanics<dim>::on_mesh_changed()
    {
      h_min = smallest_cell_size(grid);
      for (auto *lists :
           {&solid_velocity_nodes, &liquid_velocity_nodes, &drained_nodes, &impermeable_nodes})
        lists->clear();
      boundary_nodes_found = false;
      pressure.on_mesh_changed();
      // A drained node keeps its memory (FLIP transfer of p) where a node of the new mesh lies at
      // the same position; a new node starts without one.
      const auto at_position = [](const dealii::Point<dim> &a, const dealii::Point<dim> &b)
      {
        for (unsigned int d = 0; d < dim; ++d)
          if (a[d] != b[d])
            return a[d] < b[d];
        return false;
      };
      std::map<dealii::Point<dim>, dealii::types::global_dof_index, decltype(at_position)> node_at(
          at_position);
      std::map<dealii::types::global_dof_index, dealii::Point<dim>> support;
      dealii::DoFTools::map_dofs_to_support_points(grid.mapping, grid.dof_handler, support);
      for (const auto &[i, x] : support)
        if (grid.locally_relevant_dofs.is_element(i))
          node_at.emplace(x, i);
      std::map<dealii::types::global_dof_index, double>             pressures;
      std::map<dealii::types::global_dof_index, dealii::Point<dim>> positions;
      for (const auto &[i, value] : drained_pressure)
      {
        const auto x    = drained_position.find(i);
        const auto node = x == drained_position.end() ? node_at.end() : node_at.find(x->second);
        if (node != node_at.end())
        {
          pressures[node->second] = value;
          positions[node->second] = x->second;
        }
      }
      drained_pressure.swap(pressures);
      drained_position.swap(positions);
    }


    namespace
    {
      /// The history a point carries for its model (physics::PointHistory).
      template <int dim, typename Properties>
      physics::PointHistory<dim>
      history_of(const Properties &props)
      {
        using Layout = PropertyLayout<dim>;
        physics::PointHistory<dim> h;
        h.rve = props[Layout::rve];
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            h.deformation[i][j] = props[Layout::deformation_history + dim * i + j];
        h.ice_saturation = props[Layout::history_ice_saturation];
        return h;
      }


      template <int dim, typename Properties>
      void
      store_history(const physics::PointHistory<dim> &h, Properties &props)
      {
        using Layout       = PropertyLayout<dim>;
        props[Layout::rve] = h.rve;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            props[Layout::deformation_history + dim * i + j] = h.deformation[i][j];
        props[Layout::history_ice_saturation] = h.ice_saturation;
      }
    } // namespace


    template <int dim>
    void
    HydroMechanics<dim>::initialize_stresses(MaterialPoints<dim> &points)
    {
      // Called once, before any weights exist: the loops share the handler's order. Every model
      // is called (collective), with the points of its materials.
      using Layout = PropertyLayout<dim>;
      for (auto &b : batches)
        b.clear();
      unsigned int p = 0;
      for (const auto &particle : points.particle_handler)
      {
        const auto props = particle.get_properties();
        auto      &b     = batches[models->model_index(props[Layout::material_id])];
        b.points.push_back(p++);
        b.ids.push_back(particle.get_id());
        physics::StressIncrement<dim> at;
        at.temperature    = props[Layout::temperature];
        at.ice_saturation = 1 - props[Layout::liquid_saturation];
        at.position       = particle.get_location();
        b.increments.push_back(at);
        dealii::SymmetricTensor<2, dim> s;
        for (unsigned int c = 0; c < Layout::n_sym; ++c)
          s.access_raw_entry(c) = props[Layout::effective_stress + c];
        b.stresses.push_back(s);
        b.histories.push_back(history_of<dim>(props));
      }
      std::vector<dealii::SymmetricTensor<2, dim>> initial(p);
      std::vector<physics::PointHistory<dim>>      history(p);
      for (unsigned int m = 0; m < models->n_models(); ++m)
      {
        auto &b = batches[m];
        (*models)[m].initial_stresses(b.ids, b.increments, b.stresses, b.histories);
        for (std::size_t k = 0; k < b.points.size(); ++k)
        {
          initial[b.points[k]] = b.stresses[k];
          history[b.points[k]] = b.histories[k];
        }
      }
      p = 0;
      for (auto &particle : points.particle_handler)
      {
        auto props = particle.get_properties();
        for (unsigned int c = 0; c < Layout::n_sym; ++c)
          props[Layout::effective_stress + c] = initial[p].access_raw_entry(c);
        store_history(history[p], props);
        ++p;
      }
    }


    template <int dim>
    void
    HydroMechanics<dim>::update_stresses(MaterialPoints<dim>            &points,
                                         const ParticleGridWeights<dim> &weights,
                                         const double                    dt,
                                         const PointData<double>        &temperature_increment)
    {
      // The effective stress of all points in one call per model (Eq. 51).
      using Layout       = PropertyLayout<dim>;
      const bool thermal = !temperature_increment.empty();
      ids.reinit(weights);
      increments.reinit(weights);
      stresses.reinit(weights);
      histories.reinit(weights);
      const bool several = models->n_models() > 1;
      if (several)
        point_model.reinit(weights);
      for (const auto &[p, particle] : numbered(points, weights))
      {
        const auto props = particle.get_properties();
        ids[p]           = particle.get_id();
        if (several)
          point_model[p] = models->model_index(props[Layout::material_id]);
        increments[p].velocity_gradient_increment = dt * velocity_gradient[p];
        increments[p].temperature_increment       = thermal ? temperature_increment[p] : 0.0;
        increments[p].temperature                 = props[Layout::temperature];
        increments[p].ice_saturation              = 1 - props[Layout::liquid_saturation];
        increments[p].position                    = particle.get_location();
        for (unsigned int c = 0; c < Layout::n_sym; ++c)
          stresses[p].access_raw_entry(c) = props[Layout::effective_stress + c];
        histories[p] = history_of<dim>(props);
      }
      if (!several)
        (*models)[0].update_stresses(ids.vector(),
                                     increments.vector(),
                                     stresses.vector(),
                                     histories.vector());
      else
      {
        // Several models: each gets its points (every model is called: the calls are
        // collective).
        for (auto &b : batches)
          b.clear();
        for (unsigned int p = 0; p < weights.n_points(); ++p)
        {
          auto &b = batches[point_model[p]];
          b.points.push_back(p);
          b.ids.push_back(ids[p]);
          b.increments.push_back(increments[p]);
          b.stresses.push_back(stresses[p]);
          b.histories.push_back(histories[p]);
        }
        for (unsigned int m = 0; m < models->n_models(); ++m)
        {
          auto &b = batches[m];
          (*models)[m].update_stresses(b.ids, b.increments, b.stresses, b.histories);
          for (std::size_t k = 0; k < b.points.size(); ++k)
          {
            stresses[b.points[k]]  = b.stresses[k];
            histories[b.points[k]] = b.histories[k];
          }
        }
      }
      // The histories go back to the points now; the stresses with the kinematics.
      for (const auto &[p, particle] : numbered(points, weights))
      {
        auto props = particle.get_properties();
        store_history(histories[p], props);
      }
    }


    template <int dim>
    std::string
    HydroMechanics<dim>::serialize() const
    {
      std::string out;
      for (const auto &[node, value] : drained_pressure)
      {
        out.append(reinterpret_cast<const char *>(&node), sizeof(node));
        out.append(reinterpret_cast<const char *>(&value), sizeof(value));
      }
      return out;
    }


    template <int dim>
    void
    HydroMechanics<dim>::deserialize(const std::string &bytes)
    {
      constexpr std::size_t record = sizeof(dealii::types::global_dof_index) + sizeof(double);
      AssertThrow(bytes.size() % record == 0,
                  dealii::ExcMessage("The checkpoint's drained-node pressures are malformed."));
      drained_pressure.clear();
      for (std::size_t pos = 0; pos < bytes.size(); pos += record)
      {
        dealii::types::global_dof_index node;
        double                          value;
        std::memcpy(&node, bytes.data() + pos, sizeof(node));
        std::memcpy(&value, bytes.data() + pos + sizeof(node), sizeof(value));
        drained_pressure[node] = value;
      }
      // Where the nodes lie, for a later mesh change.
      std::map<dealii::types::global_dof_index, dealii::Point<dim>> support;
      dealii::DoFTools::map_dofs_to_support_points(grid.mapping, grid.dof_handler, support);
      drained_position.clear();
      for (const auto &[node, value] : drained_pressure)
        if (const auto x = support.find(node); x != support.end())
          drained_position[node] = x->second;
      pressure.reset_preconditioner();
    }


    template void
    HydroMechanics<2>::on_mesh_changed();
    template void
    HydroMechanics<2>::initialize_stresses(MaterialPoints<2> &);
    template void
    HydroMechanics<2>::update_stresses(MaterialPoints<2> &,
                                       const ParticleGridWeights<2> &,
                                       double,
                                       const PointData<double> &);
    template std::string
    HydroMechanics<2>::serialize() const;
    template void
    HydroMechanics<2>::deserialize(const std::string &);
  } // namespace mpm
} // namespace frost
