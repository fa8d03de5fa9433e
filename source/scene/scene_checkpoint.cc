// Checkpoints of a scene: the whole state in the layout of io/checkpoint.h, on schedule, on
// SIGINT/SIGTERM (which then end the run) and on a model failure.
#include <frost/io/hdf5_file.h>
#include <frost/mpm/property_fields.h>
#include <frost/scene/scene.h>
#include <frost/scene/scene_state.h>

#include <fstream>
#include <sstream>

namespace frost
{
  namespace
  {
    std::string
    read_file(const std::string &name)
    {
      std::ifstream      in(name, std::ios::binary);
      std::ostringstream buffer;
      buffer << in.rdbuf();
      return buffer.str();
    }
  } // namespace


  template <int dim>
  void
  Scene<dim>::write_checkpoint(const std::string &directory)
  {
    using Layout                 = mpm::PropertyLayout<dim>;
    using RankPart               = checkpoint::RankPart<dim, dealii::CellId::binary_type>;
    auto                      &s = *state;
    dealii::TimerOutput::Scope t(*s.timer, "checkpoint");
    checkpoint::Writer         header;
    if (s.is_root)
    {
      checkpoint::SceneHeader h;
      h.signature          = signature;
      h.time               = s.time;
      h.next_output        = s.next_output;
      h.next_probe         = s.next_probe;
      h.initial_heat       = s.heat_0;
      h.initial_grain_mass = s.grain_mass_0;
      h.step               = s.step;
      h.next_snapshot      = s.next_snapshot;
      h.n_points           = s.points.n_global_points();
      if (s.adaptive)
        h.adaptive = {{s.adaptive->n_adaptations, s.adaptive->most_cells, s.adaptive->most_points}};
      h.probe_ids.assign(s.probes.attached_ids().begin(), s.probes.attached_ids().end());
      if (s.time >= 0 && !s.probes.empty())
        h.probe_rows = read_file(s.probe_file);
      if (s.time >= 0 && s.recording_model)
        h.rve_rows = read_file(s.record_file);
      h.output_records = s.output->serialize();
      h.walk(header);
    }
    const bool hdf5 = checkpoint_parameters.format == CheckpointFormat::hdf5;
    RankPart   part;
    part.n_properties = Layout::n_properties;
    // With an adapted forest the points are attached to its cells instead (files.bin).
    part.points.resize(s.adaptive || hdf5 ? 0
                                          : s.points.particle_handler.n_locally_owned_particles());
    std::size_t k = 0;
    for (const auto &particle : s.points.particle_handler)
    {
      if (s.adaptive || hdf5)
        break;
      auto &record = part.points[k++];
      record.id    = particle.get_id();
      for (unsigned int d = 0; d < dim; ++d)
      {
        record.location[d]           = particle.get_location()[d];
        record.reference_location[d] = particle.get_reference_location()[d];
      }
      record.cell      = particle.get_surrounding_cell()->id().template to_binary<dim>();
      const auto props = particle.get_properties();
      record.properties.assign(props.begin(), props.end());
    }
    part.hydro_mechanics = s.hydro_mechanics ? s.hydro_mechanics->serialize() : std::string();
    // The model states (the RVEs: about 1 GB for a paper case) are written as a piece of their
    // own, not appended.
    const std::string model_states = s.models && !hdf5 ? s.models->serialize() : std::string();
    part.model_state_size          = model_states.size();
    checkpoint::Writer writer;
    part.walk(writer);
    std::function<void(const std::string &)> write_files;
    if (s.adaptive || hdf5)
      write_files = [&](const std::string &tmp)
      {
        // The grid goes with the triangulation's own save(): with an adapted forest, the points
        // are attached to its cells.
        if (s.adaptive)
          s.adaptive->save(tmp + "/forest");
        else
          s.grid.triangulation.save(tmp + "/forest");
        if (hdf5)
          write_hdf5_state(tmp + "/state.h5");
      };
    checkpoint::write(directory,
                      comm,
                      s.step,
                      header.bytes,
                      hdf5 ? std::vector<std::string_view>()
                           : std::vector<std::string_view>{writer.bytes, model_states},
                      write_files);
    // The restarted run builds its AMG hierarchy afresh; so does this one.
    if (s.hydro_mechanics)
      s.hydro_mechanics->reset_preconditioner();
    // And it continues on the forest it loads, with its cells numbered afresh and its points in
    // the order they were saved in: so does this one (BackgroundGrid::reload). Without it, a
    // restart with 'Rank-independent results = false' wrote other probes from t = 0.05 s on
    // (tests/scene/adaptive_restart).
    if (s.adaptive)
    {
      s.points.particle_handler.clear();
      s.grid.reload(grid_parameters, directory + "/forest");
      s.adaptive->load_points();
    }
  }


  template <int dim>
  void
  Scene<dim>::write_hdf5_state(const std::string &filename) const
  {
    auto      &s = *state;
    hdf5::File file(filename,
                    hdf5::File::Mode::create,
                    comm,
                    hdf5::StorageOptions{checkpoint_parameters.compression});
    // What a reader needs to know without Frost: the header.bin beside it is what a restart
    // checks (the same values, in Frost's framing).
    file.set_attribute("", "format", std::string("Frost checkpoint state"));
    file.set_attribute("", "layout_version", checkpoint::hdf5_layout_version);
    file.set_attribute("", "step", static_cast<std::uint64_t>(s.step));
    file.set_attribute("", "time", s.time);
    file.set_attribute("",
                       "n_ranks",
                       static_cast<std::uint64_t>(dealii::Utilities::MPI::n_mpi_processes(comm)));
    file.set_attribute("", "parameters", signature);
    // The points, a dataset per field (with an adapted forest they are attached to its cells,
    // saved by deal.II in the forest's files).
    if (!s.adaptive)
    {
      const std::size_t          n = s.points.particle_handler.n_locally_owned_particles();
      std::vector<std::uint64_t> ids;
      std::vector<double>        location, reference;
      std::vector<std::uint32_t> cells;
      ids.reserve(n);
      location.reserve(dim * n);
      reference.reserve(dim * n);
      cells.reserve(4 * n);
      for (const auto &particle : s.points.particle_handler)
      {
        ids.push_back(particle.get_id());
        for (unsigned int d = 0; d < dim; ++d)
        {
          location.push_back(particle.get_location()[d]);
          reference.push_back(particle.get_reference_location()[d]);
        }
        const auto cell = particle.get_surrounding_cell()->id().template to_binary<dim>();
        cells.insert(cells.end(), cell.begin(), cell.end());
      }
      file.write("points/id", ids);
      file.write("points/location", location, dim);
      file.unit("points/location", "m");
      file.write("points/reference_location", reference, dim);
      file.write("points/cell", cells, 4);
      for (const auto &field : mpm::property_fields<dim>())
      {
        std::vector<double> values;
        values.reserve(field.n_components * n);
        for (const auto &particle : s.points.particle_handler)
        {
          const auto props = particle.get_properties();
          values.insert(values.end(),
                        props.begin() + field.first,
                        props.begin() + field.first + field.n_components);
        }
        file.write("points/" + field.name, values, field.n_components);
        file.unit("points/" + field.name, field.unit);
      }
    }
    file.write("hydro_mechanics/bytes",
               s.hydro_mechanics ? s.hydro_mechanics->serialize() : std::string(),
               1);
    if (s.models)
      s.models->save(file, "models/");
    file.close();
  }


  template <int dim>
  void
  Scene<dim>::checkpoint_or_stop()
  {
    auto      &s    = *state;
    const bool last = !(s.time < control.end_time - 1e-6 * control.time_step);
    const bool checkpoint_due =
        checkpoint_parameters.interval > 0 && s.step % checkpoint_parameters.interval == 0 && !last;
    int signal_seen = received_signal_number();
    if (dealii::Utilities::MPI::n_mpi_processes(comm) > 1)
      signal_seen = dealii::Utilities::MPI::max(signal_seen, comm);
    if (checkpoint_due || signal_seen)
      write_checkpoint(s.checkpoint_dir);
    if (!signal_seen)
      return;
    stop_timing();
    throw RunStopped("interrupted by signal " + std::to_string(signal_seen) +
                         " at t = " + std::to_string(s.time) + " s (step " +
                         std::to_string(s.step) + "). The state is in '" + s.checkpoint_dir +
                         "'; continue with 'Checkpoint/Restart from = " + s.checkpoint_dir + "'.",
                     128 + signal_seen);
  }


  template void
  Scene<2>::write_checkpoint(const std::string &);
  template void
  Scene<2>::checkpoint_or_stop();
  template void
  Scene<2>::write_hdf5_state(const std::string &) const;
} // namespace frost
