// Restart: the checkpoint is read and checked before anything is written, and its state restored
// once the scene is built. The layout is that of io/checkpoint.h.
#include <frost/base/input_error.h>
#include <frost/io/hdf5_file.h>
#include <frost/mpm/property_fields.h>
#include <frost/scene/scene.h>
#include <frost/scene/scene_state.h>

#include <algorithm>
#include <chrono>
#include <sstream>

namespace frost
{
  template <int dim>
  void
  Scene<dim>::read_restart()
  {
    auto      &s     = *state;
    const auto start = std::chrono::steady_clock::now();
    s.restored       = checkpoint::read(checkpoint_parameters.restart_from, comm);
    s.read_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
    // The field output continues its records: the format cannot change.
    const bool saved_hdf5 = s.saved.output_records.rfind("hdf5\n", 0) == 0;
    if (saved_hdf5 != (output_parameters.format == OutputFormat::hdf5))
      throw InputError("Checkpoint/Restart from = '" + checkpoint_parameters.restart_from +
                       "': the checkpoint's run wrote its fields with 'Output/Format = " +
                       (saved_hdf5 ? "hdf5" : "vtu") + "'; continue it with the same format.");
  }


  template <int dim>
  template <class Records>
  void
  Scene<dim>::insert_points(const Records &records)
  {
    auto &s = *state;
    // Every rank learns whether one of them holds a point in a cell it does not own, so that
    // all stop with the same message.
    s.points.particle_handler.clear();
    std::string error;
    if (s.adaptive)
    {
      // The points come with the forest, which create() loaded.
      s.adaptive->load_points();
      s.adaptive->n_adaptations = static_cast<unsigned int>(s.saved.adaptive[0]);
      s.adaptive->most_cells    = s.saved.adaptive[1];
      s.adaptive->most_points   = s.saved.adaptive[2];
    }
    for (const auto &record : records)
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
    s.points.particle_handler.update_cached_numbers();
    if (s.points.n_global_points() != s.saved.n_points)
      throw InputError("Checkpoint/Restart from: the checkpoint holds " +
                       std::to_string(s.saved.n_points) + " material points, " +
                       std::to_string(s.points.n_global_points()) + " were restored.");
  }


  template <int dim>
  void
  Scene<dim>::read_hdf5_state(const std::string &filename)
  {
    using Layout = mpm::PropertyLayout<dim>;
    auto      &s = *state;
    hdf5::File file(filename, hdf5::File::Mode::read_only, comm);
    if (file.string_attribute("", "format") != "Frost checkpoint state" ||
        file.uint_attribute("", "layout_version") != checkpoint::hdf5_layout_version)
      throw InputError("Checkpoint/Restart from: '" + filename +
                       "' is not the state of a checkpoint of this Frost (layout version " +
                       std::to_string(checkpoint::hdf5_layout_version) + ").");
    if (file.uint_attribute("", "step") != s.saved.step)
      throw InputError("Checkpoint/Restart from: '" + filename +
                       "' belongs to another checkpoint (step " +
                       std::to_string(file.uint_attribute("", "step")) + ", the header's is " +
                       std::to_string(s.saved.step) + ").");
    std::vector<checkpoint::PointRecord<dim, dealii::CellId::binary_type>> records;
    if (!s.adaptive)
    {
      const auto        ids       = file.read<std::uint64_t>("points/id");
      const std::size_t n         = ids.size();
      const auto        location  = file.read<double>("points/location", dim);
      const auto        reference = file.read<double>("points/reference_location", dim);
      const auto        cells     = file.read<std::uint32_t>("points/cell", 4);
      if (location.size() != dim * n || reference.size() != dim * n || cells.size() != 4 * n)
        checkpoint::Reader::malformed();
      records.resize(n);
      for (std::size_t k = 0; k < n; ++k)
      {
        auto &r = records[k];
        r.id    = ids[k];
        for (unsigned int d = 0; d < dim; ++d)
        {
          r.location[d]           = location[dim * k + d];
          r.reference_location[d] = reference[dim * k + d];
        }
        std::copy(cells.begin() + 4 * k, cells.begin() + 4 * k + 4, r.cell.begin());
        r.properties.resize(Layout::n_properties);
      }
      for (const auto &field : mpm::property_fields<dim>())
      {
        const auto values = file.read<double>("points/" + field.name, field.n_components);
        if (values.size() != field.n_components * n)
          checkpoint::Reader::malformed();
        for (std::size_t k = 0; k < n; ++k)
          std::copy(values.begin() + field.n_components * k,
                    values.begin() + field.n_components * (k + 1),
                    records[k].properties.begin() + field.first);
      }
    }
    insert_points(records);
    records.clear();
    const auto bytes = file.read<char>("hydro_mechanics/bytes");
    if (s.hydro_mechanics)
      s.hydro_mechanics->deserialize(std::string(bytes.begin(), bytes.end()));
    if (s.models)
      s.models->load(file, "models/");
  }


  template <int dim>
  void
  Scene<dim>::restore()
  {
    using Layout      = mpm::PropertyLayout<dim>;
    using RankPart    = checkpoint::RankPart<dim, dealii::CellId::binary_type>;
    auto       &s     = *state;
    const auto &saved = s.saved;
    const auto  start = std::chrono::steady_clock::now();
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

      const bool from_hdf5 =
          std::find(s.restored.files.begin(), s.restored.files.end(), "state.h5") !=
          s.restored.files.end();
      if (from_hdf5)
        read_hdf5_state(s.restored.directory + "/state.h5");
      else
      {
        checkpoint::Reader reader(s.restored.part);
        RankPart           part;
        part.n_properties = Layout::n_properties;
        part.walk(reader);
        const std::size_t pos = reader.position();
        if (part.model_state_size > s.restored.part.size() - pos)
          checkpoint::Reader::malformed();
        if (pos + part.model_state_size != s.restored.part.size())
          throw InputError("Checkpoint/Restart from: the checkpoint has trailing data.");
        if (s.adaptive && !part.points.empty())
          checkpoint::Reader::malformed();
        insert_points(part.points);
        part.points.clear();
        if (s.hydro_mechanics)
          s.hydro_mechanics->deserialize(part.hydro_mechanics);
        // The model states come last: they take over the part's buffer in place of a copy of a
        // gigabyte.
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
    // Read: the files checked (checksums) and rank files loaded; restored: the state rebuilt
    // (and an HDF5 checkpoint's state.h5 read).
    s.pcout << "Checkpoint read in " << s.read_seconds << " s, state restored in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
            << " s" << std::endl;
  }


  template void
  Scene<2>::read_restart();
  template void
  Scene<2>::restore();
} // namespace frost
