#include <frost/coupling/rve_pool.h>

#include <deal.II/base/exceptions.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace frost
{
  namespace coupling
  {
    RvePool::RvePool(const dem::RveState         &packing,
                     const dem::IncrementControl &control,
                     const double                 beta_s,
                     const double                 p_wave_modulus)
        : packing(packing)
        , control(control)
        , beta_s(beta_s)
        , given_modulus(p_wave_modulus)
    {
      AssertThrow(control.steps > 0, dealii::ExcMessage("An RVE needs at least one DEM step."));
      increment_modulus = measure_increment_modulus(1e-6);
    }


    double
    RvePool::measure_increment_modulus(const double strain) const
    {
      // The stiffness an RVE shows within one increment of this control: the response to a
      // uniaxial compression increment minus its drift under a zero increment (a prepared packing
      // is in equilibrium only to a tolerance). With few DEM steps the grains have no time to
      // rearrange and the answer approaches the affine stiffness.
      dem::Rve   loaded(packing), idle(packing);
      const auto a = loaded.apply(dem::Mat2{0, 0, 0, -strain}, packing.ice_saturation, control);
      const auto b = idle.apply(dem::Mat2{}, packing.ice_saturation, control);
      return std::abs(a.stress.yy - b.stress.yy) / strain;
    }


    dem::Rve &
    RvePool::rve(const unsigned long long id)
    {
      auto it = rves.find(id);
      if (it == rves.end())
        it = rves.emplace(id, std::make_unique<dem::Rve>(packing)).first;
      return *it->second;
    }


    void
    RvePool::initial_stresses(const std::vector<unsigned long long>      &ids,
                              std::vector<dealii::SymmetricTensor<2, 2>> &stresses)
    {
      stresses.resize(ids.size());
      for (std::size_t k = 0; k < ids.size(); ++k)
      {
        const dem::Mat2 s = rve(ids[k]).stress();
        stresses[k][0][0] = s.xx;
        stresses[k][1][1] = s.yy;
        stresses[k][0][1] = 0.5 * (s.xy + s.yx);
      }
    }


    void
    RvePool::update_stresses(const std::vector<unsigned long long>          &ids,
                             const std::vector<physics::StressIncrement<2>> &increments,
                             std::vector<dealii::SymmetricTensor<2, 2>>     &stresses)
    {
      AssertDimension(ids.size(), increments.size());
      AssertDimension(ids.size(), stresses.size());
      // The map is changed (new RVEs) only here, before the parallel part.
      batch.resize(ids.size());
      for (std::size_t k = 0; k < ids.size(); ++k)
        batch[k] = &rve(ids[k]);
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, ids.size()),
                        [&](const tbb::blocked_range<std::size_t> &range)
                        {
                          for (std::size_t k = range.begin(); k < range.end(); ++k)
                          {
                            const auto     &inc = increments[k];
                            const auto     &L   = inc.velocity_gradient_increment;
                            const double    e_T = beta_s * inc.temperature_increment;
                            const dem::Mat2 grad_u{L[0][0] - e_T, L[0][1], L[1][0], L[1][1] - e_T};
                            const auto r = batch[k]->apply(grad_u, inc.ice_saturation, control);
                            stresses[k][0][0] = r.stress.xx;
                            stresses[k][1][1] = r.stress.yy;
                            stresses[k][0][1] = 0.5 * (r.stress.xy + r.stress.yx);
                          }
                        });
    }


    std::uint64_t
    RvePool::dem_steps() const
    {
      std::uint64_t n = 0;
      for (const auto &[id, r] : rves)
        n += r->state().n_steps - packing.n_steps;
      return n;
    }


    std::uint64_t
    RvePool::grain_steps() const
    {
      std::uint64_t n = 0;
      for (const auto &[id, r] : rves)
        n += (r->state().n_steps - packing.n_steps) * r->state().grains.r0.size();
      return n;
    }
  } // namespace coupling
} // namespace frost
