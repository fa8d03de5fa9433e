// The time loop of a scene: one step of the physics the scene switches on, then the outputs,
// records and snapshots due, the models' failures and the checkpoint schedule.
#include <frost/base/input_error.h>
#include <frost/io/particle_snapshot.h>
#include <frost/io/progress.h>
#include <frost/io/records_file.h>
#include <frost/mpm/particle_to_grid.h>
#include <frost/mpm/state_check.h>
#include <frost/scene/scene.h>
#include <frost/scene/scene_state.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <sstream>

namespace frost
{
  namespace
  {
    /// The signal (SIGINT, SIGTERM) that asked the run to end after the current step; 0: none.
    volatile std::sig_atomic_t received_signal = 0;

    void
    on_signal(int s)
    {
      received_signal = s;
    }

    /// Catches SIGINT and SIGTERM while it lives, and restores the previous handlers.
    struct SignalGuard
    {
      SignalGuard()
          : previous_int(std::signal(SIGINT, on_signal))
          , previous_term(std::signal(SIGTERM, on_signal))
      {
        received_signal = 0;
      }
      ~SignalGuard()
      {
        std::signal(SIGINT, previous_int);
        std::signal(SIGTERM, previous_term);
      }
      void (*previous_int)(int);
      void (*previous_term)(int);
    };
  } // namespace


  int
  received_signal_number()
  {
    return received_signal;
  }


  template <int dim>
  void
  Scene<dim>::time_loop()
  {
    auto            &s   = *state;
    const double     end = control.end_time;
    ProgressReporter progress(s.pcout, s.time, end);
    // SIGINT and SIGTERM end the run after the current step, with a checkpoint.
    const SignalGuard signals;
    if (s.models)
      for (unsigned int k = 0; k < s.models->n_models(); ++k)
        (*s.models)[k].start_run(s.timer.get());

    while (s.time < end - 1e-6 * control.time_step)
    {
      // The step is shortened to land on t = 0 (end of a preparation stage) and on snapshots.
      double dt = std::min(control.time_step, end - s.time);
      if (s.time < 0)
        dt = std::min(dt, -s.time);
      if (s.next_snapshot < s.snapshots.size())
        dt = std::min(dt, s.snapshots[s.next_snapshot] - s.time);
      advance(dt);
      const double previous = s.time;
      s.time += dt;
      // Round-off of many steps must not leave a sliver of a step before t = 0, a snapshot or
      // the end.
      if (std::abs(s.time) <= 1e-6 * control.time_step)
        s.time = 0;
      if (s.next_snapshot < s.snapshots.size() &&
          std::abs(s.time - s.snapshots[s.next_snapshot]) <= 1e-6 * control.time_step)
        s.time = s.snapshots[s.next_snapshot];
      if (std::abs(s.time - end) <= 1e-6 * control.time_step)
        s.time = end;
      ++s.step;
      check_state();
      if (s.adaptive && s.adaptive->due(s.step))
      {
        dealii::TimerOutput::Scope t(*s.timer, "adaptive refinement");
        if (s.adaptive->adapt(s.time))
        {
          s.probes.rename(s.adaptive->renamed);
          // A merged point goes on with the RVE its group kept, the others go; split points
          // continue from copies of their parents' RVEs (the lists are the same on every rank).
          const auto &a = *s.adaptive;
          if (s.models && !a.merge_from.empty())
            s.models->copy_states(a.merge_from);
          if (s.models && !a.renamed.empty())
          {
            std::vector<unsigned long long> gone;
            for (const auto &[id, into] : a.renamed)
              gone.push_back(id);
            s.models->forget_states(gone);
          }
          if (s.models && !a.split_from.empty())
            s.models->copy_states(a.split_from);
        }
      }
      write_due_records(previous);
      if (output_parameters.progress)
      {
        std::string note;
        for (unsigned int m = 0; s.models && m < s.models->n_models(); ++m)
        {
          const std::string n = (*s.models)[m].progress_note();
          if (!n.empty())
            note += (note.empty() ? "" : "  ") + n;
        }
        progress.update(s.step, s.time, dt, !(s.time < end - 1e-6 * control.time_step), note);
      }
      write_due_output();
      report_failures();
      checkpoint_or_stop();
    }
  }


  template <int dim>
  void
  Scene<dim>::advance(const double dt)
  {
    using Layout = mpm::PropertyLayout<dim>;
    auto &s      = *state;
    auto &timer  = *s.timer;
    {
      dealii::TimerOutput::Scope t(timer, "weights");
      s.weights.compute(s.points, s.shape);
    }
    s.temperature_increment.clear();
    if (s.heat)
    {
      dealii::TimerOutput::Scope t(timer, "temperature");
      // T^k per point, kept to form T^{k+1} - T^k; v_l - v_s for the convection.
      if (s.hydro_mechanics)
        s.temperature_increment.reinit(s.weights);
      if (hydraulics.enabled)
        s.relative_velocity.reinit(s.weights);
      else
        s.relative_velocity.clear();
      for (const auto &[p, particle] : mpm::numbered(s.points, s.weights))
      {
        const auto props = particle.get_properties();
        if (s.hydro_mechanics)
          s.temperature_increment[p] = props[Layout::temperature];
        if (hydraulics.enabled)
          for (unsigned int d = 0; d < dim; ++d)
            s.relative_velocity[p][d] =
                props[Layout::liquid_velocity + d] - props[Layout::solid_velocity + d];
      }
      s.heat->step(s.points,
                   s.weights,
                   s.time,
                   dt,
                   hydraulics.enabled ? &s.relative_velocity : nullptr);
      if (s.hydro_mechanics)
        for (const auto &[p, particle] : mpm::numbered(s.points, s.weights))
        {
          s.temperature_increment[p] =
              particle.get_properties()[Layout::temperature] - s.temperature_increment[p];
        }
    }
    if (s.hydro_mechanics)
    {
      s.hydro_mechanics->step(s.points, s.weights, s.time, dt, s.temperature_increment, timer);
      std::string                   lost; // the first point of this rank that left the grid
      dealii::types::particle_index n_lost = 0;
      if (mechanics.enabled)
      {
        dealii::TimerOutput::Scope t(timer, "point sorting");
        const auto                 before = s.points.n_global_points();
        const auto connection             = s.points.particle_handler.signals.particle_lost.connect(
            [&lost, time = s.time + dt](const auto &particle, const auto &)
            {
              if (!lost.empty())
                return;
              char line[200];
              std::snprintf(line,
                            sizeof(line),
                            "material point %llu left the grid at (%.6g, %.6g), t = %.9g s",
                            static_cast<unsigned long long>(particle->get_id()),
                            particle->get_location()[0],
                            particle->get_location()[1],
                            time);
              lost = line;
            });
        s.points.particle_handler.sort_particles_into_subdomains_and_cells();
        connection.disconnect();
        n_lost = before - s.points.n_global_points();
      }
      if (n_lost > 0)
      {
        // Its mass, heat and water would vanish without a trace: stop instead.
        lost = first_message(lost, comm);
        stop_timing();
        throw RunStopped(std::to_string(n_lost) + " material point(s) left the grid; " + lost +
                             ". Nothing of that step was written. Enlarge the grid beyond the "
                             "material (room to heave into), or hold the material at the grid's "
                             "faces ('Mechanics/Solid velocity').",
                         4);
      }
    }
  }


  template <int dim>
  void
  Scene<dim>::check_state()
  {
    // Nothing that is not finite reaches an output, a probe or a checkpoint.
    auto       &s = *state;
    std::string non_finite;
    {
      dealii::TimerOutput::Scope t(*s.timer, "state check");
      const mpm::NodalVector    *nodal_T = s.heat ? &s.heat->nodal_temperature() : nullptr;
      const mpm::NodalVector    *nodal_p =
          s.hydro_mechanics ? &s.hydro_mechanics->nodal_pressure() : nullptr;
      non_finite = mpm::find_non_finite<dim>(s.points,
                                             {{"temperature", nodal_T}, {"pore pressure", nodal_p}},
                                             &s.weights,
                                             comm);
    }
    if (non_finite.empty())
    {
      dealii::TimerOutput::Scope t(*s.timer, "state check");
      s.extremes.update(s.points, s.time);
      return;
    }
    stop_timing();
    char when[100];
    std::snprintf(when, sizeof(when), "t = %.9g s (step %u)", s.time, s.step);
    throw RunStopped(
        "The state is not finite: " + non_finite + " at the end of the step to " + when +
            ". Nothing of that step was written; the output up to the step before stands. "
            "Usual causes: a time step above the stability limit ('Allow unstable time "
            "step'), a boundary or initial expression that is not finite (the root or "
            "logarithm of a negative number, a division by zero) or material parameters at "
            "the edge of their range.",
        4);
  }


  template <int dim>
  void
  Scene<dim>::write_due_records(const double previous)
  {
    using Layout      = mpm::PropertyLayout<dim>;
    auto        &s    = *state;
    const double tick = control.time_step;
    if (previous < 0 && s.time >= 0)
    {
      // End of the preparation stage: displacements and strains count from here.
      for (auto &p : s.points.particle_handler)
      {
        auto props = p.get_properties();
        for (unsigned int d = 0; d < dim; ++d)
          props[Layout::displacement + d] = 0;
        for (unsigned int c = 0; c < Layout::n_sym; ++c)
          props[Layout::strain + c] = 0;
      }
      start_records();
      s.next_probe = s.time + output_parameters.probe_interval;
    }
    else if (s.time >= 0 && (!s.probes.empty() || s.recording_model) &&
             s.time >= s.next_probe - 1e-9 * tick)
    {
      dealii::TimerOutput::Scope t(*s.timer, "output");
      if (!s.probes.empty())
        s.probes.record(s.points, s.time, comm);
      record_model();
      s.next_probe += output_parameters.probe_interval;
      if (s.next_probe < s.time)
        s.next_probe = s.time;
    }
    if (snapshot_due())
    {
      dealii::TimerOutput::Scope t(*s.timer, "output");
      write_snapshot();
      ++s.next_snapshot;
    }
  }


  template <int dim>
  void
  Scene<dim>::write_due_output()
  {
    auto        &s    = *state;
    const double tick = control.time_step;
    const bool   last = !(s.time < control.end_time - 1e-6 * tick);
    const bool   output_due =
        (output_parameters.interval > 0 && s.time >= s.next_output - 1e-9 * tick) || last;
    if (output_due)
    {
      write_output();
      while (s.next_output <= s.time + 1e-9 * tick && output_parameters.interval > 0)
        s.next_output += output_parameters.interval;
    }
  }


  template <int dim>
  void
  Scene<dim>::start_output()
  {
    auto &s = *state;
    if (!s.probes.empty() && s.probes.attached_ids().empty())
      s.probes.select(s.points, comm);
    write_output();
    // Outputs fall on multiples of the interval, counted from t = 0 (a preparation stage of any
    // length keeps them aligned).
    s.next_output = output_parameters.interval > 0
                        ? std::floor(s.time / output_parameters.interval + 1 + 1e-9) *
                              output_parameters.interval
                        : s.time;
    if (s.time >= 0)
    {
      start_records();
      s.next_probe = s.time + output_parameters.probe_interval;
    }
    if (snapshot_due())
    {
      write_snapshot();
      ++s.next_snapshot;
    }
  }


  template <int dim>
  void
  Scene<dim>::write_output()
  {
    auto &s = *state;
    {
      dealii::TimerOutput::Scope t(*s.timer, "output");
      mpm::transfer_mass_and_temperature(s.grid, s.points, s.nodal_mass, s.nodal_temperature);
    }
    // A section of its own: what the field output's format costs (contrib/benchmarks/hdf5_io.py).
    dealii::TimerOutput::Scope                                    t(*s.timer, "field output");
    std::vector<std::pair<std::string, const mpm::NodalVector *>> fields = {
        {"mass", &s.nodal_mass},
        {"T", &s.nodal_temperature}};
    if (hydraulics.enabled && s.hydro_mechanics->nodal_pressure().size() > 0)
      fields.emplace_back("p", &s.hydro_mechanics->nodal_pressure());
    s.output->write(s.grid, s.points, fields, s.time);
    if (output_parameters.records == RecordFormat::hdf5)
    {
      // Rank 0 writes the records; every rank stops if it cannot.
      std::string error;
      if (s.is_root)
      {
        // The records written so far must be on disk to be read back.
        s.probes.flush();
        if (s.record_out.is_open())
          s.record_out.flush();
        try
        {
          write_records_file(output_parameters.directory,
                             parameter_text,
                             s.recording_model ? s.recording_model->record_file() : "");
        }
        catch (const WriteError &e)
        {
          error = e.what();
        }
      }
      throw_write_error_on_every_rank(error, comm);
    }
  }


  template <int dim>
  void
  Scene<dim>::start_records()
  {
    // Probes, the model's record and snapshots start at t = 0, after a preparation stage if
    // there is one.
    auto &s = *state;
    if (!s.probes.empty())
    {
      s.probes.attach(s.points, s.probe_file, comm);
      s.probes.record(s.points, s.time, comm);
    }
    if (s.recording_model && s.is_root)
    {
      s.record_out.open(s.record_file, std::ios::trunc);
      s.record_out << "time," << s.recording_model->record_header();
    }
    record_model();
  }


  template <int dim>
  void
  Scene<dim>::record_model() const
  {
    auto &s = *state;
    if (!s.recording_model)
      return;
    const std::string row = s.recording_model->record_row();
    std::string       error;
    if (s.is_root)
    {
      char time[40];
      std::snprintf(time, sizeof(time), "%.12g,", s.time);
      s.record_out << time << row;
      error = write_failure(s.record_out, s.record_file);
    }
    throw_write_error_on_every_rank(error, comm);
  }


  template <int dim>
  void
  Scene<dim>::write_snapshot()
  {
    // The points, and the microstructure of the probed points (force chains and fabric,
    // plot_packing.py).
    auto        &s = *state;
    const double t = s.time;
    write_particle_snapshot(s.points, output_parameters.directory, t, comm);
    if (s.models && t >= 0 && !s.probes.empty())
      for (std::size_t k = 0; k < s.probes.probe_names().size(); ++k)
      {
        std::ostringstream prefix;
        prefix << output_parameters.directory << "/rve_" << s.probes.probe_names()[k] << "_t=" << t;
        for (unsigned int m = 0; m < s.models->n_models(); ++m)
          (*s.models)[m].write_snapshot(s.probes.attached_ids()[k], prefix.str());
      }
  }


  template <int dim>
  bool
  Scene<dim>::snapshot_due() const
  {
    const auto &s = *state;
    return s.next_snapshot < s.snapshots.size() && s.time == s.snapshots[s.next_snapshot];
  }


  template void
  Scene<2>::time_loop();
  template void
  Scene<2>::advance(double);
  template void
  Scene<2>::check_state();
  template void
  Scene<2>::write_due_records(double);
  template void
  Scene<2>::write_due_output();
  template void
  Scene<2>::start_output();
  template void
  Scene<2>::write_output();
  template void
  Scene<2>::start_records();
  template void
  Scene<2>::record_model() const;
  template void
  Scene<2>::write_snapshot();
  template bool
  Scene<2>::snapshot_due() const;
} // namespace frost
