#include <frost/base/expression.h>
#include <frost/base/input_error.h>
#include <frost/coupling/mpi_exchange.h>
#include <frost/coupling/rve_pool.h>
#include <frost/dem/packing.h>
#include <frost/dem/state_file.h>
#include <frost/io/particle_snapshot.h>
#include <frost/io/probes.h>
#include <frost/io/progress.h>
#include <frost/io/vtu_output.h>
#include <frost/mpm/hydro_mechanics.h>
#include <frost/mpm/particle_to_grid.h>
#include <frost/mpm/shape_functions.h>
#include <frost/mpm/state_check.h>
#include <frost/scene/scene.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace frost
{
  namespace
  {
    std::string
    scene_signature(dealii::ParameterHandler &prm);
  }


  template <int dim>
  void
  Scene<dim>::declare_parameters(dealii::ParameterHandler &prm)
  {
    mpm::SimulationControl::declare_parameters(prm);
    mpm::GridParameters<dim>::declare_parameters(prm);
    mpm::MaterialPointParameters::declare_parameters(prm);
    physics::MaterialParameters::declare_parameters(prm);
    mpm::ThermalParameters::declare_parameters(prm);
    mpm::MechanicsParameters<dim>::declare_parameters(prm);
    mpm::HydraulicParameters<dim>::declare_parameters(prm);
    physics::DemRveParameters::declare_parameters(prm);
    OutputParameters::declare_parameters(prm);
    CheckpointParameters::declare_parameters(prm);
  }


  template <int dim>
  Scene<dim>::Scene(dealii::ParameterHandler &prm, MPI_Comm comm)
      : comm(comm)
  {
    control.parse_parameters(prm);
    grid_parameters.parse_parameters(prm);
    point_parameters.parse_parameters(prm);
    material.parse_parameters(prm);
    thermal.parse_parameters(prm, dim);
    mechanics.parse_parameters(prm);
    hydraulics.parse_parameters(prm);
    rve_parameters.parse_parameters(prm);
    output_parameters.parse_parameters(prm);
    checkpoint_parameters.parse_parameters(prm);
    signature = scene_signature(prm);
    // Expressions are checked now, not when first evaluated, so that no output is written for a
    // file with a bad one.
    Expression<dim>(point_parameters.region, "Material points/Region");
    Expression<dim>(point_parameters.initial_temperature, "Material points/Initial temperature");
    Expression<dim>(point_parameters.initial_pore_pressure,
                    "Material points/Initial pore pressure");
    for (const auto &text : point_parameters.initial_stress)
      Expression<dim>(text, "Material points/Initial effective stress");
    Probes<dim>(output_parameters.probes, "Output/Probes");
  }


  namespace
  {
    /// The entries a checkpoint must agree with, one "Section/Entry = value" per line.
    std::string
    scene_signature(dealii::ParameterHandler &prm)
    {
      std::ostringstream all;
      prm.print_parameters(all, dealii::ParameterHandler::ShortPRM);
      std::istringstream       in(all.str());
      std::vector<std::string> path;
      std::string              line, out;
      auto                     trim = [](std::string s)
      {
        const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
        return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
      };
      while (std::getline(in, line))
      {
        line = trim(line);
        if (line.rfind("subsection ", 0) == 0)
          path.push_back(trim(line.substr(11)));
        else if (line == "end")
          path.pop_back();
        else if (line.rfind("set ", 0) == 0 && !path.empty())
        {
          const auto  eq    = line.find('=');
          std::string entry = path[0];
          for (std::size_t k = 1; k < path.size(); ++k)
            entry += "/" + path[k];
          entry += "/" + trim(line.substr(4, eq - 4));
          const bool relevant =
              (path[0] == "Grid" || path[0] == "Material points" || path[0] == "Material" ||
               (path[0] == "DEM RVE" && (path.size() < 2 || path[1] != "Failure")) ||
               entry == "Simulation control/Time step" || entry == "Simulation control/Start time");
          if (relevant)
            out += entry + " = " + trim(line.substr(eq + 1)) + "\n";
        }
      }
      return out;
    }


    /// Mass of the grains, n_s rho_s V summed over the points: constant by construction (Eq. 1).
    template <int dim>
    double
    grain_mass(const mpm::MaterialPoints<dim> &points, MPI_Comm comm)
    {
      using Layout = mpm::PropertyLayout<dim>;
      double local = 0;
      for (const auto &p : points.particle_handler)
      {
        const auto props = p.get_properties();
        local += (1 - props[Layout::porosity]) * props[Layout::volume];
      }
      return dealii::Utilities::MPI::sum(local, comm);
    }
  } // namespace


  template <int dim>
  std::unique_ptr<physics::EffectiveStressModel<dim>>
  Scene<dim>::make_stress_model(dealii::ConditionalOStream &pcout) const
  {
    if (material.stress_model == physics::MaterialParameters::StressModel::linear_thermo_elastic)
      return std::make_unique<physics::LinearThermoElastic<dim>>(material.lame_lambda,
                                                                 material.shear_modulus,
                                                                 material.phases.beta_s);
    AssertThrow(dim == 2, dealii::ExcNotImplemented());
    // The packings the points start from: loaded (point id k takes file k mod n), or one prepared
    // here (as the RVE laboratory does). Rank 0 loads or prepares them and sends them to all
    // ranks (every rank may own RVEs).
    std::vector<dem::RveState> packings;
    std::string                bytes, error;
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
      try
      {
        const auto files = rve_parameters.packing_files();
        if (!files.empty())
          for (const auto &file : files)
            packings.push_back(physics::load_packing(rve_parameters, file));
        else
        {
          for (unsigned int k = 0; k < rve_parameters.n_packings; ++k)
          {
            dem::PackingParameters parameters = rve_parameters.packing;
            parameters.seed += k;
            pcout << "Preparing the RVE packing (" << parameters.n_grains << " grains, seed "
                  << parameters.seed << ")" << std::endl;
            packings.push_back(dem::generate_random_packing(parameters, rve_parameters.contact));
            dem::compact_isotropically(packings.back(), parameters, nullptr);
          }
        }
        for (auto &packing : packings)
        {
          {
            // The run's contact law (the packing may have been compacted with another friction).
            dem::Rve rve(packing);
            rve.set_parameters(rve_parameters.contact);
            packing = rve.state();
          }
          if (rve_parameters.equilibrium_tolerance > 0)
          {
            const auto steps =
                dem::equilibrate_isotropically(packing,
                                               rve_parameters.packing.target_pressure,
                                               rve_parameters.equilibrium_tolerance,
                                               material.rve_p_wave_modulus);
            const dem::Mat2 st = dem::Rve(packing).stress();
            char            text[200];
            std::snprintf(text,
                          sizeof(text),
                          "RVE packing equilibrated in %lu DEM steps: stress %.6g, %.6g, %.6g Pa\n",
                          steps,
                          st.xx,
                          st.yy,
                          0.5 * (st.xy + st.yx));
            pcout << text;
          }
          const std::string one = dem::serialize_state(packing);
          coupling::put(bytes, static_cast<std::uint64_t>(one.size()));
          bytes += one;
        }
      }
      catch (const std::runtime_error &e)
      {
        // A refused file, or a packing that does not settle.
        error = e.what();
      }
    // A refused packing stops every rank with the same message.
    error = dealii::Utilities::MPI::broadcast(comm, error, 0);
    if (!error.empty())
      throw InputError(error);
    bytes = dealii::Utilities::MPI::broadcast(comm, bytes, 0);
    packings.clear();
    for (std::size_t pos = 0; pos < bytes.size();)
    {
      const auto size = coupling::get<std::uint64_t>(bytes, pos);
      packings.push_back(
          dem::deserialize_state(bytes.substr(pos, size), "a packing sent by rank 0"));
      pos += size;
    }
    // Eq. 51 removes beta_s dT in the RVE's plane; a 2D RVE then carries 2 (lambda + G) beta_s dT
    // of thermal stress where a plane-strain soil carries (3 lambda + 2 G) beta_s dT.
    double thermal_beta = material.phases.beta_s;
    if (rve_parameters.plane_strain_thermal)
    {
      const double l = material.lame_lambda, G = material.shear_modulus;
      thermal_beta *= (3 * l + 2 * G) / (2 * l + 2 * G);
      char text[200];
      std::snprintf(text,
                    sizeof(text),
                    "RVE thermal strain: plane-strain equivalent, beta_s times %.6g\n",
                    (3 * l + 2 * G) / (2 * l + 2 * G));
      pcout << text;
    }
    if constexpr (dim == 2)
    {
      auto pool = std::make_unique<coupling::RvePool>(packings,
                                                      rve_parameters.increment,
                                                      thermal_beta,
                                                      material.rve_p_wave_modulus,
                                                      comm,
                                                      rve_parameters.health,
                                                      coupling::RvePool::default_rebalance_interval,
                                                      material.phase_change);
      char line[200];
      std::snprintf(
          line,
          sizeof(line),
          "RVE stiffness within one increment of %u DEM steps%s: %.4e Pa (given: %.4e Pa)\n",
          rve_parameters.increment.steps,
          material.phase_change ? ", unfrozen and frozen" : "",
          pool->measured_increment_modulus(),
          material.rve_p_wave_modulus);
      pcout << line;
      return pool;
    }
    else
      return nullptr;
  }


  template <int dim>
  void
  Scene<dim>::run()
  {
    using Layout      = mpm::PropertyLayout<dim>;
    using PointRecord = checkpoint::PointRecord<dim, dealii::CellId::binary_type>;
    dealii::ConditionalOStream pcout(std::cout,
                                     dealii::Utilities::MPI::this_mpi_process(comm) == 0);
    char                       line[400];

    // Everything that can refuse the scene comes before the output directory is made.
    mpm::BackgroundGrid<dim> grid(comm);
    mpm::MaterialPoints<dim> points(grid);
    grid.create(grid_parameters);
    points.generate(point_parameters, material);
    {
      const std::string what = mpm::find_non_finite<dim>(points, {}, nullptr, comm);
      if (!what.empty())
        throw InputError("The initial state is not finite: " + what +
                         ". Check the expressions of subsection 'Material points' (e.g. "
                         "'Initial temperature') for division by zero or the root or logarithm "
                         "of a negative number.");
    }
    Probes<dim> probes(output_parameters.probes, "Output/Probes");

    // A restart reads and checks its checkpoint before anything is written or
    // prepared.
    const bool              restart = !checkpoint_parameters.restart_from.empty();
    checkpoint::Contents    restored;
    checkpoint::SceneHeader saved;
    if (restart)
    {
      restored = checkpoint::read(checkpoint_parameters.restart_from, comm);
      checkpoint::Reader reader(restored.header);
      saved.walk(reader);
      if (reader.position() != restored.header.size())
        checkpoint::Reader::malformed();
      if (saved.signature != signature)
      {
        // Name the first entry that differs.
        std::istringstream a(saved.signature), b(signature);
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

    std::unique_ptr<mpm::HeatTransfer<dim>> heat;
    if (thermal.enabled)
    {
      heat                = std::make_unique<mpm::HeatTransfer<dim>>(grid, material, thermal);
      const double dt_max = heat->critical_time_step();
      std::snprintf(line,
                    sizeof(line),
                    "Explicit heat conduction: critical time step %.4e s (time step %.4e s)\n",
                    dt_max,
                    control.time_step);
      pcout << line;
      if (control.time_step > dt_max && !thermal.allow_unstable_step)
        throw InputError(
            "Entry 'Simulation control/Time step' = " + std::to_string(control.time_step) +
            " s exceeds the critical time step of explicit heat conduction, " +
            std::to_string(dt_max) +
            " s (h_min^2 (C / kappa)_min / (2 dim)). Choose a smaller step, or set "
            "'Heat transfer/Allow unstable time step = true'.");
    }
    std::unique_ptr<mpm::HydroMechanics<dim>> hydro_mechanics;
    if (mechanics.enabled || hydraulics.enabled)
      hydro_mechanics = std::make_unique<mpm::HydroMechanics<dim>>(grid,
                                                                   material,
                                                                   mechanics,
                                                                   hydraulics,
                                                                   make_stress_model(pcout));
    if (hydro_mechanics && !restart)
      hydro_mechanics->initialize_stresses(points);
    if (mechanics.enabled)
    {
      const double dt_max = hydro_mechanics->critical_time_step();
      std::snprintf(line,
                    sizeof(line),
                    "Explicit stress (p-wave, Eq. 20): critical time step %.4e s (time step "
                    "%.4e s)\n",
                    dt_max,
                    control.time_step);
      pcout << line;
      if (control.time_step > dt_max && !mechanics.allow_unstable_step)
        throw InputError(
            "Entry 'Simulation control/Time step' = " + std::to_string(control.time_step) +
            " s exceeds the p-wave critical time step of the explicit stress update, " +
            std::to_string(dt_max) +
            " s (0.6 h_min sqrt(rho_sc / M): Eq. 20 with a Courant factor, least favourable of "
            "frozen "
            "and unfrozen). "

            "Choose a smaller step, or set 'Mechanics/Allow unstable time step = true'.");
    }
    if (mechanics.enabled && hydraulics.enabled)
    {
      // The PPE (Eqs. 32-37) has a zero normal gradient of the pressure increment wherever the
      // pressure is not prescribed, which is consistent only where the corrector does not change
      // the normal velocity: every face the material touches must be drained or have its normal
      // solid velocity prescribed (doc/mpm.md).
      // The same holds for a free surface inside the grid (room for heave): it faces grid face f
      // where a point's domain face carries the surface flag f but does not lie on that face.
      std::vector<unsigned int> touched(2 * dim, 0), free_surface(2 * dim, 0);
      for (const auto &cell : grid.triangulation.active_cell_iterators())
        if (cell->is_locally_owned() && points.particle_handler.n_particles_in_cell(cell) > 0)
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              touched[cell->face(f)->boundary_id()] = 1;
      using Layout = mpm::PropertyLayout<dim>;
      for (const auto &particle : points.particle_handler)
      {
        const auto         props = particle.get_properties();
        const unsigned int faces = static_cast<unsigned int>(props[Layout::boundary_faces]);
        const auto         x     = particle.get_location();
        for (unsigned int f = 0; f < 2 * dim; ++f)
          if ((faces >> f) & 1)
          {
            const unsigned int d = f / 2;
            const double       l = props[Layout::domain_half_length + d];
            const double edge    = f % 2 == 0 ? x[d] - l - grid.lower[d] : grid.upper[d] - x[d] - l;
            if (edge > 1e-9 * l)
              free_surface[f] = 1;
          }
      }
      bool node_set_drainage = false;
      for (const auto &c : hydraulics.pore_pressure)
        node_set_drainage |= !c.region.on_face();
      const char *names[] = {"left", "right", "bottom", "top", "front", "back"};
      for (unsigned int f = 0; f < 2 * dim; ++f)
      {
        touched[f]      = dealii::Utilities::MPI::max(touched[f], comm);
        free_surface[f] = dealii::Utilities::MPI::max(free_surface[f], comm);
        bool drained = false, constrained = false;
        for (const auto &c : hydraulics.pore_pressure)
          drained |= c.region.on_face() && c.region.boundary_id == f;
        for (const auto &c : mechanics.solid_velocity)
          constrained |= c.region.on_face() && c.region.boundary_id == f && c.component == f / 2;
        if (touched[f] && !drained && !constrained)
          throw InputError(
              std::string("Boundary '") + names[f] +
              "' carries material but is neither drained ('Hydraulics/Pore pressure') nor held "
              "in its normal direction ('Mechanics/Solid velocity', component " +
              "xyz"[f / 2] +
              "). The pressure Poisson equation of the semi-implicit scheme needs one of the two "
              "on every face the material touches; a sealed face that moves freely is not "
              "supported.");
        if (free_surface[f] && !node_set_drainage && !constrained)
          throw InputError(
              std::string("The material has a free surface facing the grid's '") + names[f] +
              "' face (room beyond 'Material points/Region'), and it is not drained: a sealed "
              "surface that moves freely is not supported. Drain it through the nodes at and "
              "beyond it, e.g. 'Hydraulics/Pore pressure = where(y > 9 - 1e-9): 0' for a "
              "surface at y = 9.");
      }
    }
    if (!restart)
      prepare_output_directory(output_parameters, comm);
    else if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
      std::filesystem::create_directories(output_parameters.directory);
    MPI_Barrier(comm);

    // Held by a pointer so that a run that stops can end it before the exception leaves run().
    auto timer_holder = std::make_unique<dealii::TimerOutput>(
        comm,
        pcout,
        output_parameters.timer_summary ? dealii::TimerOutput::summary : dealii::TimerOutput::never,
        dealii::TimerOutput::wall_times);
    dealii::TimerOutput &timer      = *timer_holder;
    const auto           wall_start = std::chrono::steady_clock::now();
    auto                *pool       = hydro_mechanics && mechanics.enabled
                                          ? dynamic_cast<coupling::RvePool *>(&hydro_mechanics->model_mutable())
                                          : nullptr;
    if (pool)
      pool->set_timer(&timer);

    VtuOutput<dim>   output(output_parameters.directory);
    mpm::NodalVector nodal_mass, nodal_temperature;
    auto             write_output = [&](const double time)
    {
      dealii::TimerOutput::Scope                                    t(timer, "output");
      std::vector<std::pair<std::string, const mpm::NodalVector *>> fields = {
          {"mass", &nodal_mass},
          {"T", &nodal_temperature}};
      if (hydraulics.enabled && hydro_mechanics->nodal_pressure().size() > 0)
        fields.emplace_back("p", &hydro_mechanics->nodal_pressure());
      output.write(grid, points, fields, time);
    };
    auto transfer = [&]()
    {
      dealii::TimerOutput::Scope t(timer, "output");
      mpm::transfer_mass_and_temperature(grid, points, nodal_mass, nodal_temperature);
    };
    double heat_0       = heat ? heat->heat_content(points) : 0.0;
    double grain_mass_0 = grain_mass(points, comm);

    // Probes, the RVE statistics and snapshots start at t = 0, after a preparation stage if
    // there is one.
    const std::string probe_file = output_parameters.directory + "/probes.csv";
    const std::string rve_file   = output_parameters.directory + "/rves.csv";
    const bool        is_root    = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
    std::ofstream     rve_out;
    auto              record_rves = [&](const double time)
    {
      if (!pool)
        return;
      const auto st = pool->statistics();
      if (is_root)
      {
        char row[400];
        std::snprintf(row,
                      sizeof(row),
                      "%.12g,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%.6g,%.6g\n",
                      time,
                      (unsigned long long)st.n_rves,
                      (unsigned long long)st.n_failed,
                      (unsigned long long)st.intact_bonds,
                      (unsigned long long)st.formed,
                      (unsigned long long)st.broken_tension,
                      (unsigned long long)st.broken_shear,
                      (unsigned long long)st.melted,
                      st.mean_coordination,
                      st.max_unbalanced_force);
        rve_out << row;
        rve_out.flush();
      }
    };
    auto start_records = [&](const double time)
    {
      if (!probes.empty())
      {
        probes.attach(points, probe_file, comm);
        probes.record(points, time, comm);
      }
      if (pool && is_root)
      {
        rve_out.open(rve_file, std::ios::trunc);
        rve_out << "time,rves,failed,intact_bonds,bonds_formed,broken_tension,broken_shear,"
                   "melted,mean_coordination,max_unbalanced_force\n";
      }
      record_rves(time);
    };
    auto read_file = [](const std::string &name)
    {
      std::ifstream      in(name, std::ios::binary);
      std::ostringstream buffer;
      buffer << in.rdbuf();
      return buffer.str();
    };

    mpm::ParticleGridWeights<dim> weights(grid);
    const auto                    shape =
        point_parameters.gimp ? mpm::ShapeFunctionType::gimp : mpm::ShapeFunctionType::standard;
    std::vector<double>                 temperature_increment;
    std::vector<dealii::Tensor<1, dim>> relative_velocity;

    double              time          = control.start_time;
    unsigned int        step          = 0;
    double              next_output   = 0;
    double              next_probe    = 0;
    unsigned int        next_snapshot = 0;
    std::vector<double> snapshots;
    for (const double t : output_parameters.snapshot_times)
      if (t >= control.start_time)
        snapshots.push_back(t);
    // The points, and the RVEs of the probed points (force chains and fabric, plot_packing.py).
    auto write_snapshot = [&](const double t)
    {
      write_particle_snapshot(points, output_parameters.directory, t, comm);
      if (pool && t >= 0 && !probes.empty())
        for (std::size_t k = 0; k < probes.probe_names().size(); ++k)
        {
          std::ostringstream prefix;
          prefix << output_parameters.directory << "/rve_" << probes.probe_names()[k] << "_t=" << t;
          pool->write_snapshot(probes.attached_ids()[k], prefix.str());
        }
    };
    auto snapshot_due = [&](const double t)
    { return next_snapshot < snapshots.size() && t == snapshots[next_snapshot]; };

    // The whole state: header (rank 0) and this rank's points and RVEs.
    const std::string checkpoint_dir   = output_parameters.directory + "/checkpoint";
    auto              write_checkpoint = [&](const std::string &directory)
    {
      dealii::TimerOutput::Scope t(timer, "checkpoint");
      checkpoint::Writer         header;
      if (is_root)
      {
        checkpoint::SceneHeader h;
        h.signature          = signature;
        h.time               = time;
        h.next_output        = next_output;
        h.next_probe         = next_probe;
        h.initial_heat       = heat_0;
        h.initial_grain_mass = grain_mass_0;
        h.step               = step;
        h.next_snapshot      = next_snapshot;
        h.n_points           = points.n_global_points();
        h.probe_ids.assign(probes.attached_ids().begin(), probes.attached_ids().end());
        if (time >= 0 && !probes.empty())
          h.probe_rows = read_file(probe_file);
        if (time >= 0 && pool)
          h.rve_rows = read_file(rve_file);
        h.output_records = output.serialize();
        h.walk(header);
      }
      checkpoint::Writer part;
      part(static_cast<std::uint64_t>(points.particle_handler.n_locally_owned_particles()));
      PointRecord record;
      record.properties.resize(Layout::n_properties);
      for (const auto &particle : points.particle_handler)
      {
        record.id = particle.get_id();
        for (unsigned int d = 0; d < dim; ++d)
        {
          record.location[d]           = particle.get_location()[d];
          record.reference_location[d] = particle.get_reference_location()[d];
        }
        record.cell      = particle.get_surrounding_cell()->id().template to_binary<dim>();
        const auto props = particle.get_properties();
        std::copy(props.begin(), props.end(), record.properties.begin());
        record.walk(part);
      }
      part(hydro_mechanics ? hydro_mechanics->serialize() : std::string());
      // The RVEs (about 1 GB for a paper case) are written as a piece of their own, not appended.
      const std::string rves = pool ? pool->serialize() : std::string();
      part(static_cast<std::uint64_t>(rves.size()));
      checkpoint::write(directory, comm, step, header.bytes, {part.bytes, rves});
      // The restarted run builds its AMG hierarchy afresh; so does this one.
      if (hydro_mechanics)
        hydro_mechanics->reset_preconditioner();
    };

    if (restart)
    {
      // Continue: counters, points, RVEs and records from the checkpoint.
      try
      {
        time          = saved.time;
        next_output   = saved.next_output;
        next_probe    = saved.next_probe;
        heat_0        = saved.initial_heat;
        grain_mass_0  = saved.initial_grain_mass;
        step          = saved.step;
        next_snapshot = saved.next_snapshot;
        output.deserialize(saved.output_records);

        checkpoint::Reader part(restored.part);
        points.particle_handler.clear();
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
          const auto cell = grid.triangulation.create_cell_iterator(dealii::CellId(record.cell));
          if (!cell->is_active() || !cell->is_locally_owned())
            throw InputError("Checkpoint/Restart from: a material point lies in a cell this rank "
                             "does not own; the mesh or its partition differs.");
          points.particle_handler.insert_particle(
              x,
              xi,
              record.id,
              cell,
              dealii::ArrayView<const double>(record.properties.data(), record.properties.size()));
        }
        points.particle_handler.update_cached_numbers();
        if (points.n_global_points() != saved.n_points)
          throw InputError("Checkpoint/Restart from: the checkpoint holds " +
                           std::to_string(saved.n_points) + " material points, " +
                           std::to_string(points.n_global_points()) + " were restored.");
        std::string hydro_state;
        part(hydro_state);
        if (hydro_mechanics)
          hydro_mechanics->deserialize(hydro_state);
        // The RVEs come last: they take over the part's buffer in place of a copy of a gigabyte.
        std::uint64_t n_rves = 0;
        part(n_rves);
        const std::size_t pos = part.position();
        if (n_rves > restored.part.size() - pos)
          checkpoint::Reader::malformed();
        if (pos + n_rves != restored.part.size())
          throw InputError("Checkpoint/Restart from: the checkpoint has trailing data.");
        {
          std::string rves = std::move(restored.part);
          rves.erase(0, pos);
          if (pool)
            pool->deserialize(rves);
        }
        if (time >= 0)
        {
          if (!probes.empty())
            probes.reattach(std::vector<dealii::types::particle_index>(saved.probe_ids.begin(),
                                                                       saved.probe_ids.end()),
                            probe_file,
                            saved.probe_rows,
                            comm);
          if (pool && is_root)
          {
            rve_out.open(rve_file, std::ios::trunc);
            rve_out << saved.rve_rows;
          }
        }
      }
      catch (const std::runtime_error &e)
      {
        if (dynamic_cast<const InputError *>(&e))
          throw;
        throw InputError(std::string("Checkpoint/Restart from: the checkpoint's contents are "
                                     "malformed (") +
                         e.what() + ").");
      }
      restored = checkpoint::Contents();
      pcout << "Restarted from '" << checkpoint_parameters.restart_from << "' at step " << step
            << ", t = " << time << " s" << std::endl;
    }

    pcout << "Grid: " << grid.triangulation.n_global_active_cells() << " cells, "
          << grid.dof_handler.n_dofs() << " nodes; material points: " << points.n_global_points()
          << "; ranks: " << dealii::Utilities::MPI::n_mpi_processes(comm) << std::endl;

    if (!restart)
    {
      transfer();
      write_output(time);
      // Outputs fall on multiples of the interval, counted from t = 0 (a preparation stage of any
      // length keeps them aligned).
      next_output = output_parameters.interval > 0
                        ? std::floor(time / output_parameters.interval + 1 + 1e-9) *
                              output_parameters.interval
                        : time;
      if (time >= 0)
      {
        start_records(time);
        next_probe = time + output_parameters.probe_interval;
      }
      if (snapshot_due(time))
      {
        write_snapshot(time);
        ++next_snapshot;
      }
    }
    const double     end = control.end_time;
    ProgressReporter progress(pcout, time, end);

    // SIGINT and SIGTERM end the run after the current step, with a checkpoint.
    static volatile std::sig_atomic_t received_signal = 0;
    received_signal                                   = 0;
    auto       on_signal                              = [](int s) { received_signal = s; };
    const auto previous_int                           = std::signal(SIGINT, on_signal);
    const auto previous_term                          = std::signal(SIGTERM, on_signal);
    struct RestoreSignals
    {
      decltype(previous_int) a, b;
      ~RestoreSignals()
      {
        std::signal(SIGINT, a);
        std::signal(SIGTERM, b);
      }
    } restore_signals{previous_int, previous_term};
    unsigned int  n_failed_rves = 0;
    std::uint64_t dem_steps_0 = 0, grain_steps_0 = 0;
    if (pool)
    {
      const auto st = pool->statistics();
      dem_steps_0   = st.dem_steps;
      grain_steps_0 = st.grain_steps;
    }

    // Each part of the MPM step runs only if the scene switches it on.
    while (time < end - 1e-6 * control.time_step)
    {
      // The step is shortened to land on t = 0 (end of a preparation stage) and on snapshots.
      double dt = std::min(control.time_step, end - time);
      if (time < 0)
        dt = std::min(dt, -time);
      if (next_snapshot < snapshots.size())
        dt = std::min(dt, snapshots[next_snapshot] - time);
      {
        dealii::TimerOutput::Scope t(timer, "weights");
        weights.compute(points, shape);
      }
      temperature_increment.clear();
      if (heat)
      {
        dealii::TimerOutput::Scope t(timer, "temperature");
        relative_velocity.clear();
        for (const auto &p : points.particle_handler)
        {
          const auto props = p.get_properties();
          if (hydro_mechanics)
            temperature_increment.push_back(props[Layout::temperature]);
          if (hydraulics.enabled)
          {
            dealii::Tensor<1, dim> w;
            for (unsigned int d = 0; d < dim; ++d)
              w[d] = props[Layout::liquid_velocity + d] - props[Layout::solid_velocity + d];
            relative_velocity.push_back(w);
          }
        }
        heat->step(points, weights, time, dt, hydraulics.enabled ? &relative_velocity : nullptr);
        unsigned int k = 0;
        if (hydro_mechanics)
          for (const auto &p : points.particle_handler)
          {
            temperature_increment[k] =
                p.get_properties()[Layout::temperature] - temperature_increment[k];
            ++k;
          }
      }
      if (hydro_mechanics)
      {
        hydro_mechanics->step(points, weights, time, dt, temperature_increment, timer);
        if (mechanics.enabled)
        {
          dealii::TimerOutput::Scope t(timer, "point sorting");
          points.particle_handler.sort_particles_into_subdomains_and_cells();
        }
      }
      const double previous = time;
      time += dt;
      // Round-off of many steps must not leave a sliver of a step before t = 0, a snapshot or
      // the end.
      if (std::abs(time) <= 1e-6 * control.time_step)
        time = 0;
      if (next_snapshot < snapshots.size() &&
          std::abs(time - snapshots[next_snapshot]) <= 1e-6 * control.time_step)
        time = snapshots[next_snapshot];
      if (std::abs(time - end) <= 1e-6 * control.time_step)
        time = end;
      ++step;
      // Nothing that is not finite reaches an output, a probe or a checkpoint.
      std::string non_finite;
      {
        dealii::TimerOutput::Scope t(timer, "state check");
        const mpm::NodalVector    *nodal_T = heat ? &heat->nodal_temperature() : nullptr;
        const mpm::NodalVector    *nodal_p =
            hydro_mechanics ? &hydro_mechanics->nodal_pressure() : nullptr;
        non_finite =
            mpm::find_non_finite<dim>(points,
                                      {{"temperature", nodal_T}, {"pore pressure", nodal_p}},
                                      &weights,
                                      comm);
      }
      if (!non_finite.empty())
      {
        if (pool)
          pool->set_timer(nullptr);
        timer_holder.reset(); // no summary for a stopped run
        std::snprintf(line, sizeof(line), "t = %.9g s (step %u)", time, step);
        throw RunStopped(
            "The state is not finite: " + non_finite + " at the end of the step to " + line +
                ". Nothing of that step was written; the output up to the step before stands. "
                "Usual causes: a time step above the stability limit ('Allow unstable time "
                "step'), a boundary or initial expression that is not finite (the root or "
                "logarithm of a negative number, a division by zero) or material parameters at "
                "the edge of their range.",
            4);
      }
      if (previous < 0 && time >= 0)
      {
        // End of the preparation stage: displacements and strains count from here.
        for (auto &p : points.particle_handler)
        {
          auto props = p.get_properties();
          for (unsigned int d = 0; d < dim; ++d)
            props[Layout::displacement + d] = 0;
          for (unsigned int c = 0; c < Layout::n_sym; ++c)
            props[Layout::strain + c] = 0;
        }
        start_records(time);
        next_probe = time + output_parameters.probe_interval;
      }
      else if (time >= 0 && (!probes.empty() || pool) &&
               time >= next_probe - 1e-9 * control.time_step)
      {
        dealii::TimerOutput::Scope t(timer, "output");
        if (!probes.empty())
          probes.record(points, time, comm);
        record_rves(time);
        next_probe += output_parameters.probe_interval;
        if (next_probe < time)
          next_probe = time;
      }
      if (snapshot_due(time))
      {
        dealii::TimerOutput::Scope t(timer, "output");
        write_snapshot(time);
        ++next_snapshot;
      }
      const bool last = !(time < end - 1e-6 * control.time_step);
      const bool output_due =
          (output_parameters.interval > 0 && time >= next_output - 1e-9 * control.time_step) ||
          last;
      if (output_parameters.progress)
        progress.update(step, time, dt, last);
      if (output_due)
      {
        transfer();
        write_output(time);
        while (next_output <= time + 1e-9 * control.time_step && output_parameters.interval > 0)
          next_output += output_parameters.interval;
      }

      // RVE failures of this step (the same list on every rank).
      if (pool && !pool->new_failures().empty())
      {
        const auto &failures = pool->new_failures();
        n_failed_rves += failures.size();
        for (const auto &f : failures)
        {
          // Where the point is now (its owner knows).
          double x[2] = {0, 0};
          for (const auto &particle : points.particle_handler)
            if (particle.get_id() == f.id)
              for (unsigned int d = 0; d < 2; ++d)
                x[d] = particle.get_location()[d];
          for (double &v : x)
            v = dealii::Utilities::MPI::sum(v, comm);
          std::snprintf(line,
                        sizeof(line),
                        "material point %llu at (%.6g, %.6g), t = %.9g s (step %u)",
                        f.id,
                        x[0],
                        x[1],
                        time,
                        step);
          const std::string what = std::string("the RVE of ") + line +
                                   " failed: " + dem::describe(f.health, pool->health_limits());
          if (rve_parameters.failure_action ==
              physics::DemRveParameters::FailureAction::keep_last_stress)
            pcout << "Warning: " << what << "; the point keeps its last stress." << std::endl;
          else
          {
            const std::string dir = output_parameters.directory + "/failure-checkpoint";
            write_checkpoint(dir);
            pool->set_timer(nullptr);
            timer_holder.reset(); // no summary for a stopped run
            throw RunStopped(what +
                                 (failures.size() > 1 ? " (" + std::to_string(failures.size() - 1) +
                                                            " more RVEs failed in the same step)"
                                                      : std::string()) +
                                 ". The state at the end of that step is in '" + dir +
                                 "' (the failed RVEs are marked and keep their points' last "
                                 "stress if the run continues from it). Set 'DEM RVE/Failure/"
                                 "Action = keep last stress' to go on instead.",
                             3);
          }
        }
      }
      const bool checkpoint_due =
          checkpoint_parameters.interval > 0 && step % checkpoint_parameters.interval == 0 && !last;
      int signal_seen = received_signal;
      if (dealii::Utilities::MPI::n_mpi_processes(comm) > 1)
        signal_seen = dealii::Utilities::MPI::max(signal_seen, comm);
      if (checkpoint_due || signal_seen)
        write_checkpoint(checkpoint_dir);
      if (signal_seen)
      {
        if (pool)
          pool->set_timer(nullptr);
        timer_holder.reset();
      }
      if (signal_seen)
        throw RunStopped("interrupted by signal " + std::to_string(signal_seen) +
                             " at t = " + std::to_string(time) + " s (step " +
                             std::to_string(step) + "). The state is in '" + checkpoint_dir +
                             "'; continue with 'Checkpoint/Restart from = " + checkpoint_dir + "'.",
                         128 + signal_seen);
    }

    // Conservation of mass by the transfer: the nodal masses add up to the points' mass.
    const double point_mass =
        points.global_sum(Layout::solid_mass) + points.global_sum(Layout::liquid_mass);
    const double grid_mass = nodal_mass.l1_norm();
    std::snprintf(line,
                  sizeof(line),
                  "Finished: %u steps to t = %.6g s, %u outputs; mass on points %.9e kg, on grid "
                  "%.9e kg\n",
                  step,
                  time,
                  output.n_outputs(),
                  point_mass,
                  grid_mass);
    pcout << line;
    if (heat)
    {
      std::snprintf(line,
                    sizeof(line),
                    "Heat content of the points (without latent heat): %.9e J at t = 0, %.9e J "
                    "now\n",
                    heat_0,
                    heat->heat_content(points));
      pcout << line;
    }
    if (hydro_mechanics)
    {
      std::snprintf(line,
                    sizeof(line),
                    "Grain mass: %.12e kg at the start, %.12e kg now\n",
                    grain_mass_0,
                    grain_mass(points, comm));
      pcout << line;
    }
    if (pool)
    {
      // Cost split of the slowest rank: DEM (the RVE steps), exchange (increments to the RVEs'
      // owners and stresses back), MPM (all the rest of the run).
      const auto   st = pool->statistics();
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      const double dem_s    = dealii::Utilities::MPI::max(pool->dem_seconds, comm);
      const double exchange = dealii::Utilities::MPI::max(pool->exchange_seconds, comm);
      std::snprintf(line,
                    sizeof(line),
                    "RVEs: %llu (%llu failed), %llu DEM steps in this run; intact bonds %llu, "
                    "formed %llu, broken %llu (tension) + %llu (shear), melted %llu\n",
                    (unsigned long long)st.n_rves,
                    (unsigned long long)n_failed_rves,
                    (unsigned long long)(st.dem_steps - dem_steps_0),
                    (unsigned long long)st.intact_bonds,
                    (unsigned long long)st.formed,
                    (unsigned long long)st.broken_tension,
                    (unsigned long long)st.broken_shear,
                    (unsigned long long)st.melted);
      pcout << line;
      std::snprintf(line,
                    sizeof(line),
                    "Cost (wall s, slowest rank): MPM %.3f, DEM %.3f, exchange %.3f; %.4e RVE "
                    "steps per second, %.4e grain steps per second of DEM time\n",
                    wall - dem_s - exchange,
                    dem_s,
                    exchange,
                    dem_s > 0 ? (st.dem_steps - dem_steps_0) / dem_s : 0.0,
                    dem_s > 0 ? (st.grain_steps - grain_steps_0) / dem_s : 0.0);
      pcout << line;
    }
    if (hydraulics.enabled)
    {
      const auto &solver = hydro_mechanics->pressure_solver();
      std::snprintf(line,
                    sizeof(line),
                    "Pressure Poisson equation: %u solves, %.1f CG iterations per solve, %u AMG "
                    "set-ups\n",
                    solver.n_solves,
                    solver.n_solves ? double(solver.total_iterations) / solver.n_solves : 0.0,
                    solver.n_amg_setups);
      pcout << line;
    }
  }

  template class Scene<2>;
} // namespace frost
