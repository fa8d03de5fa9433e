// Restart: the checkpoint is read and checked before anything is written, and its state restored
// once the scene is built. The layout is that of io/checkpoint.h.
#include <frost/base/input_error.h>
#include <frost/scene/scene.h>
#include <frost/scene/scene_state.h>

#include <sstream>

namespace frost
{
  template <int dim>
  void
  Scene<dim>::read_restart()
  {
    auto &s    = *state;
    s.restored = checkpoint::read(checkpoint_parameters.restart_from, comm);
    checkpoint::Reader reader(s.restored.header);
    s.saved.walk(reader);
    if (reader.position() != s.restored.header.size())
      checkpoint::Reader::malformed();
    if (s.saved.signature != signature)
    {
      // Name the first entry that differs.
      std::istringstream a(s.saved.signature), b(signature);
      std::string        la, lb;
      while (std::getline(a, la) && std::getline(b, lb) && la == lb)
        ;
      throw InputError("Checkpoint/Restart from = '" + checkpoint_parameters.restart_from +
                       "' was written for another scene: it has '" + la +
                       "' where this file has '" + lb +
                       "'. The grid, points, material, DEM RVE and time step must not "
                       "change on a restart.");
    }
  }


  template <int dim>
  void
  Scene<dim>::restore()
  {
    using Layout      = mpm::PropertyLayout<dim>;
    using RankPart    = checkpoint::RankPart<dim, dealii::CellId::binary_type>;
    auto       &s     = *state;
    const auto &saved = s.saved;
    // Continue: counters, points, model states and records from the checkpoint.
    try
    {
      s.time          = saved.time;
      s.next_output   = saved.next_output;
      s.next_probe    = saved.next_probe;
      s.heat_0        = saved.initial_heat;
      s.grain_mass_0  = saved.initial_grain_mass;
      s.step          = saved.step;
      s.next_snapshot = saved.next_snapshot;
      s.output->deserialize(saved.output_records);

      checkpoint::Reader reader(s.restored.part);
      RankPart           part;
      part.n_properties = Layout::n_properties;
      part.walk(reader);
      const std::size_t pos = reader.position();
      if (part.model_state_size > s.restored.part.size() - pos)
        checkpoint::Reader::malformed();
      if (pos + part.model_state_size != s.restored.part.size())
        throw InputError("Checkpoint/Restart from: the checkpoint has trailing data.");
      // Every rank learns whether one of them holds a point in a cell it does not own, so that
      // all stop with the same message.
      s.points.particle_handler.clear();
      std::string error;
      if (s.adaptive)
      {
        // The points come with the forest, which create() loaded.
        if (!part.points.empty())
          checkpoint::Reader::malformed();
        s.adaptive->load_points();
        s.adaptive->n_adaptations = static_cast<unsigned int>(saved.adaptive[0]);
        s.adaptive->most_cells    = saved.adaptive[1];
        s.adaptive->most_points   = saved.adaptive[2];
      }
      for (const auto &record : part.points)
      {
        dealii::Point<dim> x, xi;
        for (unsigned int d = 0; d < dim; ++d)
        {
          x[d]  = record.location[d];
          xi[d] = record.reference_location[d];
        }
        const auto cell = s.grid.triangulation.create_cell_iterator(dealii::CellId(record.cell));
        if (!cell->is_active() || !cell->is_locally_owned())
        {
          error = "Checkpoint/Restart from: a material point lies in a cell this rank does not "
                  "own; the mesh or its partition differs.";
          break;
        }
        s.points.particle_handler.insert_particle(
            x,
            xi,
            record.id,
            cell,
            dealii::ArrayView<const double>(record.properties.data(), record.properties.size()));
      }
      throw_on_every_rank(error, comm);
      part.points.clear();
      s.points.particle_handler.update_cached_numbers();
      if (s.points.n_global_points() != saved.n_points)
        throw InputError("Checkpoint/Restart from: the checkpoint holds " +
                         std::to_string(saved.n_points) + " material points, " +
                         std::to_string(s.points.n_global_points()) + " were restored.");
      if (s.hydro_mechanics)
        s.hydro_mechanics->deserialize(part.hydro_mechanics);
      // The model states come last: they take over the part's buffer in place of a copy of a
      // gigabyte.
      {
        std::string model_states = std::move(s.restored.part);
        model_states.erase(0, pos);
        if (s.models)
          s.models->deserialize(model_states);
      }
      // Probes chosen in a preparation stage follow the same points after the restart (chosen
      // again at t = 0, they were the points nearest their locations then, and the probes of a
      // restart from t < 0 were other points': contrib/faults/full_disk.py).
      const std::vector<dealii::types::particle_index> probe_ids(saved.probe_ids.begin(),
                                                                 saved.probe_ids.end());
      if (s.time < 0 && !s.probes.empty() && !probe_ids.empty())
        s.probes.follow(probe_ids);
      if (s.time >= 0)
      {
        if (!s.probes.empty())
          s.probes.reattach(probe_ids, s.probe_file, saved.probe_rows, comm);
        if (s.recording_model && s.is_root)
        {
          s.record_out.open(s.record_file, std::ios::trunc);
          s.record_out << saved.rve_rows;
        }
      }
    }
    catch (const InputError &)
    {
      throw;
    }
    catch (const std::runtime_error &e)
    {
      throw InputError(std::string("Checkpoint/Restart from: the checkpoint's contents are "
                                   "malformed (") +
                       e.what() + ").");
    }
    const std::string from = s.restored.directory;
    s.restored             = checkpoint::Contents();
    s.pcout << "Restarted from '" << from << "' at step " << s.step << ", t = " << s.time << " s"
            << std::endl;
  }


  template void
  Scene<2>::read_restart();
  template void
  Scene<2>::restore();
} // namespace frost
