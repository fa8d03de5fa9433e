#include <frost/dem/packing.h>
#include <frost/dem/rve.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace frost
{
  namespace dem
  {
    namespace
    {
      /// A double in [0, 1) from the top 53 bits: the same sequence on every standard library.
      double
      uniform(std::mt19937_64 &rng)
      {
        return (rng() >> 11) * (1.0 / 9007199254740992.0);
      }
    } // namespace


    RveState
    generate_random_packing(const PackingParameters &packing, const ContactParameters &contact)
    {
      if (packing.n_grains < 2 || !(packing.r_min > 0) || packing.r_max < packing.r_min)
        throw std::invalid_argument("packing: need at least 2 grains and 0 < r_min <= r_max");
      RveState state;
      state.parameters = contact;
      Grains &g        = state.grains;
      g.resize(packing.n_grains);

      std::mt19937_64 rng(packing.seed);
      double          area = 0;
      for (unsigned int k = 0; k < packing.n_grains; ++k)
      {
        g.r0[k] = packing.r_min + (packing.r_max - packing.r_min) * uniform(rng);
        area += M_PI * g.r0[k] * g.r0[k];
      }
      // Larger grains first makes random sequential placement succeed at higher density.
      std::sort(g.r0.begin(), g.r0.end(), std::greater<double>());
      for (unsigned int k = 0; k < packing.n_grains; ++k)
      {
        g.r[k]           = g.r0[k];
        const double m   = contact.grain_density * M_PI * g.r0[k] * g.r0[k] * contact.thickness;
        g.inv_mass[k]    = 1.0 / m;
        g.inv_inertia[k] = 1.0 / (0.5 * m * g.r0[k] * g.r0[k]);
      }
      const double side = std::sqrt(area / packing.initial_solid_fraction);
      state.cell        = {side, 0, 0, side};

      for (unsigned int k = 0; k < packing.n_grains; ++k)
      {
        bool placed = false;
        for (unsigned int attempt = 0; attempt < 100000 && !placed; ++attempt)
        {
          const double x = uniform(rng), y = uniform(rng);
          placed = true;
          for (unsigned int q = 0; q < k && placed; ++q)
          {
            double dx = x - g.sx[q], dy = y - g.sy[q];
            dx -= std::round(dx);
            dy -= std::round(dy);
            const double dist = side * std::hypot(dx, dy);
            placed            = dist > g.r0[k] + g.r0[q];
          }
          if (placed)
          {
            g.sx[k] = x;
            g.sy[k] = y;
          }
        }
        if (!placed)
          throw std::runtime_error("packing: could not place grain " + std::to_string(k) +
                                   " without overlap; lower the initial solid fraction");
      }
      state.reference_cell   = state.cell;
      state.initial_porosity = 1.0 - area / (side * side);
      return state;
    }


    namespace
    {
      /// The current cell becomes the packing's reference H_0, with the porosity phi_0 of Eq. 45.
      void
      make_reference(RveState &state)
      {
        state.reference_cell = state.cell;
        double area          = 0;
        for (std::size_t k = 0; k < state.grains.size(); ++k)
          area += M_PI * state.grains.r0[k] * state.grains.r0[k];
        state.initial_porosity = 1.0 - area / std::abs(state.cell.determinant());
      }
    } // namespace


    unsigned long
    compact_isotropically(RveState &state, const PackingParameters &packing, std::ostream *log)
    {
      const ContactParameters final_parameters = state.parameters;
      ContactParameters       compaction       = final_parameters;
      compaction.friction                      = packing.compaction_friction;
      state.time_step                          = 0;
      state.parameters                         = compaction;
      Rve rve(state);

      unsigned long steps = 0;
      for (int stage = 0; stage < 2; ++stage)
      {
        if (stage == 1)
          rve.set_parameters(final_parameters);
        unsigned long settled = 0;
        while (steps < packing.max_steps)
        {
          const double pressure = -mean_stress(rve.stress());
          const double error    = (packing.target_pressure - pressure) / packing.target_pressure;
          // Compress (L < 0) while the pressure is below the target, at most max_strain_per_step.
          const double rate =
              -std::clamp(error, -1.0, 1.0) * packing.max_strain_per_step / rve.time_step();
          rve.step(Mat2{rate, 0, 0, rate});
          ++steps;
          if (steps % 50 == 0)
          {
            const RveResult r = rve.result();
            if (std::abs(error) < packing.pressure_tolerance &&
                r.unbalanced_force < packing.unbalanced_tolerance)
              ++settled;
            else
              settled = 0;
            if (log && steps % 20000 == 0)
              *log << "  compaction stage " << stage << " step " << steps << ": pressure "
                   << pressure << " Pa, porosity " << r.porosity << ", unbalanced "
                   << r.unbalanced_force << ", coordination " << r.coordination << "\n";
            if (settled >= 10)
              break;
          }
        }
      }
      if (steps >= packing.max_steps)
        throw std::runtime_error("packing: compaction did not settle within the step limit");

      // Velocities of the settled packing are left as they are: the prepared state continues.
      state = rve.state();
      make_reference(state);
      return steps;
    }

    unsigned long
    equilibrate_isotropically(RveState           &state,
                              const double        pressure,
                              const double        tolerance,
                              const double        modulus,
                              const unsigned long max_steps)
    {
      Rve           rve(state);
      unsigned long steps = 0, settled = 0;
      // Strain per step proportional to the stress error, at a small fraction of the quasi-static
      // correction (the grains need time to follow), and never above 1e-6.
      const double gain = 0.02 / modulus;
      while (steps < max_steps)
      {
        const Mat2   s   = rve.stress();
        const double sxy = 0.5 * (s.xy + s.yx);
        auto         d   = [&](const double error, const double g)
        { return std::clamp(error * g, -1e-6, 1e-6) / rve.time_step(); };
        // sigma_xx above -pressure (too little compression): compress in x, and so on.
        const double Lxx = -d(s.xx + pressure, gain), Lyy = -d(s.yy + pressure, gain);
        const double Lxy = -d(sxy, 2 * gain);
        rve.step(Mat2{Lxx, Lxy, Lxy, Lyy});
        ++steps;
        if (steps % 50 == 0)
        {
          const double worst =
              std::max({std::abs(s.xx + pressure), std::abs(s.yy + pressure), std::abs(sxy)});
          if (worst < tolerance * pressure && rve.result().unbalanced_force < 0.01)
            ++settled;
          else
            settled = 0;
          if (settled >= 10)
            break;
        }
      }
      if (steps >= max_steps)
        throw std::runtime_error("packing: the stress did not settle at the target within the "
                                 "step limit");
      // Velocities of the settled packing are left as they are: the prepared state continues.
      state = rve.state();
      make_reference(state);
      return steps;
    }
  } // namespace dem
} // namespace frost
