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
    using PointRecord = checkpoint::PointRecord<dim, dealii::CellId::binary_type>;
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

      checkpoint::Reader part(s.restored.part);
      s.points.particle_handler.clear();
      std::uint64_t n_local = 0;
      part(n_local);
      PointRecord record;
      record.properties.resize(Layout::n_properties);
      for (std::uint64_t k = 0; k < n_local; ++k)
      {
        record.walk(part);
        dealii::Point<dim> x, xi;
        for (unsigned int d = 0; d < dim; ++d)
        {
          x[d]  = record.location[d];
          xi[d] = record.reference_location[d];
        }
        const auto cell = s.grid.triangulation.create_cell_iterator(dealii::CellId(record.cell));
        if (!cell->is_active() || !cell->is_locally_owned())
          throw InputError("Checkpoint/Restart from: a material point lies in a cell this rank "
                           "does not own; the mesh or its partition differs.");
        s.points.particle_handler.insert_particle(
            x,
            xi,
            record.id,
            cell,
            dealii::ArrayView<const double>(record.properties.data(), record.properties.size()));
      }
      s.points.particle_handler.update_cached_numbers();
      if (s.points.n_global_points() != saved.n_points)
        throw InputError("Checkpoint/Restart from: the checkpoint holds " +
                         std::to_string(saved.n_points) + " material points, " +
                         std::to_string(s.points.n_global_points()) + " were restored.");
      std::string hydro_state;
      part(hydro_state);
      if (s.hydro_mechanics)
        s.hydro_mechanics->deserialize(hydro_state);
      // The model states come last: they take over the part's buffer in place of a copy of a
      // gigabyte.
      std::uint64_t n_model_bytes = 0;
      part(n_model_bytes);
      const std::size_t pos = part.position();
      if (n_model_bytes > s.restored.part.size() - pos)
        checkpoint::Reader::malformed();
      if (pos + n_model_bytes != s.restored.part.size())
        throw InputError("Checkpoint/Restart from: the checkpoint has trailing data.");
      {
        std::string model_states = std::move(s.restored.part);
        model_states.erase(0, pos);
        if (s.models)
          s.models->deserialize(model_states);
      }
      if (s.time >= 0)
      {
        if (!s.probes.empty())
          s.probes.reattach(std::vector<dealii::types::particle_index>(saved.probe_ids.begin(),
                                                                       saved.probe_ids.end()),
                            s.probe_file,
                            saved.probe_rows,
                            comm);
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
    s.restored = checkpoint::Contents();
    s.pcout << "Restarted from '" << checkpoint_parameters.restart_from << "' at step " << s.step
            << ", t = " << s.time << " s" << std::endl;
  }


  template void
  Scene<2>::read_restart();
  template void
  Scene<2>::restore();
} // namespace frost
