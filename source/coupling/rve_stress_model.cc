// The DEM RVE effective-stress model: its registration, and the preparation of the packings its
// RVEs start from (loaded or prepared on rank 0 and sent to every rank).
#include <frost/base/input_error.h>
#include <frost/coupling/mpi_exchange.h>
#include <frost/coupling/rve_pool.h>
#include <frost/coupling/rve_where_needed.h>
#include <frost/dem/packing.h>
#include <frost/dem/state_file.h>
#include <frost/physics/dem_rve_parameters.h>
#include <frost/physics/material_parameters.h>
#include <frost/physics/stress_model_registry.h>

#include <deal.II/base/mpi.h>

#include <cstdio>
#include <memory>
#include <stdexcept>

namespace frost
{
  namespace coupling
  {
    namespace
    {
      /// The packings the points start from: loaded (point id k takes file k mod n), or prepared
      /// here as the RVE laboratory does, equilibrated at the run's contact law. Rank 0 makes them
      /// and sends them to all ranks (every rank may own RVEs); a refused file stops every rank
      /// with the same message.
      std::vector<dem::RveState>
      prepare_packings(const physics::StressModelContext &context)
      {
        const auto                &rve = context.rve;
        std::vector<dem::RveState> packings;
        std::string                bytes, error;
        if (dealii::Utilities::MPI::this_mpi_process(context.comm) == 0)
          try
          {
            const auto files = rve.packing_files();
            if (!files.empty())
              for (const auto &file : files)
                packings.push_back(physics::load_packing(rve, file));
            else
              for (unsigned int k = 0; k < rve.n_packings; ++k)
              {
                dem::PackingParameters parameters = rve.packing;
                parameters.seed += k;
                context.log << "Preparing the RVE packing (" << parameters.n_grains
                            << " grains, seed " << parameters.seed << ")" << std::endl;
                packings.push_back(dem::generate_random_packing(parameters, rve.contact));
                dem::compact_isotropically(packings.back(), parameters, nullptr);
                physics::check_packing(packings.back(),
                                       "The packing prepared with seed " +
                                           std::to_string(parameters.seed),
                                       " (subsections 'DEM RVE/Packing' and 'DEM RVE/Contact')");
              }
            for (auto &packing : packings)
            {
              {
                // The run's contact law (the packing may have been compacted with another
                // friction).
                dem::Rve one(packing);
                one.set_parameters(rve.contact);
                packing = one.state();
              }
              if (rve.equilibrium_tolerance > 0)
              {
                const auto steps =
                    dem::equilibrate_isotropically(packing,
                                                   rve.packing.target_pressure,
                                                   rve.equilibrium_tolerance,
                                                   context.material.rve_p_wave_modulus);
                const dem::Mat2 st = dem::Rve(packing).stress();
                char            text[200];
                std::snprintf(text,
                              sizeof(text),
                              "RVE packing equilibrated in %lu DEM steps: stress %.6g, %.6g, "
                              "%.6g Pa\n",
                              steps,
                              st.xx,
                              st.yy,
                              0.5 * (st.xy + st.yx));
                context.log << text;
              }
              const std::string one = dem::serialize_state(packing);
              put(bytes, static_cast<std::uint64_t>(one.size()));
              bytes += one;
            }
          }
          catch (const std::runtime_error &e)
          {
            // A refused file, or a packing that does not settle.
            error = e.what();
          }
        error = dealii::Utilities::MPI::broadcast(context.comm, error, 0);
        if (!error.empty())
          throw InputError(error);
        bytes = dealii::Utilities::MPI::broadcast(context.comm, bytes, 0);
        packings.clear();
        for (std::size_t pos = 0; pos < bytes.size();)
        {
          const auto size = get<std::uint64_t>(bytes, pos);
          packings.push_back(
              dem::deserialize_state(bytes.substr(pos, size), "a packing sent by rank 0"));
          pos += size;
        }
        return packings;
      }


      std::unique_ptr<RvePool>
      make_pool(const physics::StressModelContext &context)
      {
        const auto &material = context.material;
        const auto &rve      = context.rve;
        const auto  packings = prepare_packings(context);
        // Eq. 51 removes beta_s dT in the RVE's plane; a 2D RVE then carries 2 (lambda + G)
        // beta_s dT of thermal stress where a plane-strain soil carries (3 lambda + 2 G) beta_s dT.
        double thermal_beta = material.phases.beta_s;
        if (rve.plane_strain_thermal)
        {
          const double l = material.lame_lambda, G = material.shear_modulus;
          thermal_beta *= (3 * l + 2 * G) / (2 * l + 2 * G);
          char text[200];
          std::snprintf(text,
                        sizeof(text),
                        "RVE thermal strain: plane-strain equivalent, beta_s times %.6g\n",
                        (3 * l + 2 * G) / (2 * l + 2 * G));
          context.log << text;
        }
        auto pool = std::make_unique<RvePool>(packings,
                                              rve.increment,
                                              thermal_beta,
                                              material.rve_p_wave_modulus,
                                              context.comm,
                                              rve.health,
                                              RvePool::default_rebalance_interval,
                                              material.phase_change);
        pool->set_continue_after_failure(
            rve.failure_action == physics::DemRveParameters::FailureAction::keep_last_stress);
        char line[200];
        std::snprintf(
            line,
            sizeof(line),
            "RVE stiffness within one increment of %u DEM steps%s: %.4e Pa (given: %.4e Pa)\n",
            rve.increment.steps,
            material.phase_change ? ", unfrozen and frozen" : "",
            pool->measured_increment_modulus(),
            material.rve_p_wave_modulus);
        context.log << line;
        return pool;
      }


      std::unique_ptr<physics::EffectiveStressModel<2>>
      make_rve_pool(const physics::StressModelContext &context)
      {
        return make_pool(context);
      }


      std::unique_ptr<physics::EffectiveStressModel<2>>
      make_rve_where_needed(const physics::StressModelContext &context)
      {
        using Criterion   = physics::PromotionParameters::Criterion;
        const auto &where = context.rve.where_needed;
        // The continuum law holds no ice: freezing soil must have its RVE before it freezes.
        if (context.material.phase_change && !where.has(Criterion::temperature) &&
            !where.has(Criterion::ice_saturation))
          throw InputError("Entry 'DEM RVE/Where needed/Criteria' must include temperature or ice "
                           "saturation with 'Material/Phase change = true': the continuum law of "
                           "a point without its RVE knows no ice (no heave, no bonds).");
        auto        model = std::make_unique<RveWhereNeeded>(make_pool(context), where);
        const auto &C     = model->tangent(0).C;
        char        line[400];
        std::snprintf(line,
                      sizeof(line),
                      "Continuum law until promotion: the packing's tangent under slow loading "
                      "(%u DEM steps), C_11 %.4e, C_22 %.4e, C_12 %.4e, C_33 %.4e Pa; ice "
                      "stress per unit S_c %.4e, %.4e, %.4e Pa",
                      where.tangent_steps,
                      C[0][0],
                      C[1][1],
                      0.5 * (C[0][1] + C[1][0]),
                      C[2][2],
                      model->ice_stress(0)[0],
                      model->ice_stress(0)[1],
                      model->ice_stress(0)[2]);
        context.log << line;
        if (where.softening_strain > 0)
        {
          std::snprintf(line,
                        sizeof(line),
                        "; shear softening 2G_0 / (1 + gamma / gamma_r), 2G_0 %.4e Pa, gamma_r "
                        "%.4e",
                        model->softening(0).two_G0,
                        model->softening(0).gamma_r);
          context.log << line;
        }
        context.log << '\n';
        return model;
      }
    } // namespace
  }   // namespace coupling
} // namespace frost


FROST_REGISTER_STRESS_MODEL(
    "DEM RVE",
    "a DEM RVE at every point (subsection 'DEM RVE'; the points start from the RVE's stress; "
    "2D only).",
    frost::coupling::make_rve_pool,
    nullptr)


FROST_REGISTER_STRESS_MODEL(
    "DEM RVE where needed",
    "a continuum law with its packing's tangent until a criterion of 'DEM RVE/Where needed' "
    "fires at the point, then a DEM RVE of its own, started from the point's history (2D only).",
    frost::coupling::make_rve_where_needed,
    nullptr)
