#pragma once

#include <frost/dem/rve.h>
#include <frost/physics/effective_stress_model.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace frost
{
  namespace coupling
  {
    /**
     * The DEM RVE effective-stress model (paper Secs. 4-5): one frost-dem RVE per material point,
     * keyed by the point's global id, each a copy of one prepared packing when it is first needed.
     * Each MPM step hands every RVE its displacement-gradient increment with the thermal part
     * removed, grad u = dt grad v_s - beta_s dT I (Eq. 51), and its ice saturation S_c. The RVE
     * applies it over its DEM steps (IncrementControl) and returns its homogenised stress (Eq. 53).
     * An RVE keeps its history (contacts, bonds, cell) from step to step.
     *
     * The RVEs of one call run on all threads of the rank (TBB): each is deterministic given its
     * inputs, so results do not depend on the number of threads.
     */
    class RvePool final : public physics::EffectiveStressModel<2>
    {
    public:
      /**
       * @p packing is the prepared packing every RVE starts from; @p beta_s the grains' linear
       * expansivity (Eq. 51); @p p_wave_modulus the modulus the critical time step uses.
       */
      RvePool(const dem::RveState         &packing,
              const dem::IncrementControl &control,
              double                       beta_s,
              double                       p_wave_modulus);

      void
      update_stresses(const std::vector<unsigned long long>          &ids,
                      const std::vector<physics::StressIncrement<2>> &increments,
                      std::vector<dealii::SymmetricTensor<2, 2>>     &stresses) override;

      void
      initial_stresses(const std::vector<unsigned long long>      &ids,
                       std::vector<dealii::SymmetricTensor<2, 2>> &stresses) override;

      /// The larger of the given modulus and the one measured for one increment of this control
      /// (the RVE's unrelaxed stiffness with few DEM steps per increment).
      double
      p_wave_modulus() const override
      {
        return std::max(given_modulus, increment_modulus);
      }

      /// Constrained modulus of one increment, measured on a copy of the packing.
      double
      measured_increment_modulus() const
      {
        return increment_modulus;
      }

      std::string
      name() const override
      {
        return "DEM RVE";
      }

      /// The RVE of point @p id (created from the packing if it does not exist yet).
      dem::Rve &
      rve(unsigned long long id);

      std::size_t
      size() const
      {
        return rves.size();
      }

      /// DEM steps run by all RVEs of this pool so far (since they were copied from the packing).
      std::uint64_t
      dem_steps() const;

      /// Grain steps (DEM steps times grains) run so far.
      std::uint64_t
      grain_steps() const;

    private:
      dem::RveState         packing;
      dem::IncrementControl control;
      /// Stiffness within one increment: d sigma_yy / d eps_yy of a uniaxial increment @p strain.
      double
      measure_increment_modulus(double strain) const;

      double beta_s, given_modulus, increment_modulus = 0;
      std::map<unsigned long long, std::unique_ptr<dem::Rve>> rves;
      std::vector<dem::Rve *>                                 batch;
    };
  } // namespace coupling
} // namespace frost
