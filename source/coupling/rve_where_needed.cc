#include <frost/base/expression.h>
#include <frost/base/input_error.h>
#include <frost/coupling/mpi_exchange.h>
#include <frost/coupling/rve_where_needed.h>
#include <frost/dem/rve.h>
#include <frost/dem/shear_stiffness.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <unordered_map>

namespace frost
{
  namespace coupling
  {
    namespace
    {
      constexpr std::uint64_t where_needed_magic = 0x4445454e45524857ull; // "WHERENEED"

      /// The symmetric part of an accumulated deformation (xx, yy, xy).
      std::array<double, 3>
      strain_of(const dealii::Tensor<2, 2> &H)
      {
        return {{H[0][0], H[1][1], 0.5 * (H[0][1] + H[1][0])}};
      }

      /// A promoted point's stress jump and id, for the largest over the ranks.
      struct Jump
      {
        double             size;
        unsigned long long id;
      };
    } // namespace


    RveWhereNeeded::RveWhereNeeded(std::unique_ptr<RvePool>            pool,
                                   const physics::PromotionParameters &where)
        : pool(std::move(pool))
        , where(where)
        , region(std::make_unique<Expression<2>>(where.region, "DEM RVE/Where needed/Region"))
        , beta_s(this->pool->thermal_expansivity())
    {
      // The continuum law of each packing: its tangent under slow loading (a strain of 1e-6
      // spread over many DEM steps, then relaxed as long), the stiffness its RVE would show to a
      // point that deforms over many MPM steps.
      const dem::IncrementControl slow{where.tangent_steps, where.tangent_steps};
      for (const auto &packing : this->pool->starting_packings())
      {
        tangents.push_back(this->pool->measure_tangent(packing, 1e-6, false, slow));
        ice_stresses.push_back(
            this->pool->measure_ice_stress(packing,
                                           packing.ice_saturation + ice_stress_saturation,
                                           slow));
        // The shear softening: the secant at the softening strain, loaded as slowly as the
        // tangent (1e-6 per DEM step at most), against the tangent's shear stiffness.
        const auto    &C = tangents.back().C;
        ShearSoftening soft;
        soft.two_G0 = dem::tangent_shear_stiffness(C);
        if (where.softening_strain > 0)
        {
          const double       g = where.softening_strain;
          const unsigned int n =
              std::max(where.tangent_steps, static_cast<unsigned int>(std::ceil(g / 1e-6 - 1e-9)));
          const double f =
              dem::shear_secant(packing, packing.ice_saturation, g, {n, where.tangent_steps}) /
              soft.two_G0;
          if (!(f > 0.05))
            throw InputError("The packing " + std::to_string(softenings.size()) + " keeps only " +
                             std::to_string(f) + " of its shear stiffness at a shear strain of " +
                             std::to_string(g) +
                             ": it fails in shear before that. Choose a smaller 'DEM RVE/Where "
                             "needed/Softening shear strain' (0: no softening).");
          if (f < 1)
            soft.gamma_r = dem::hyperbolic_reference_strain(g, f);
        }
        softenings.push_back(soft);
      }
    }


    std::array<double, 3>
    RveWhereNeeded::ShearSoftening::correction(const std::array<double, 3> &e) const
    {
      const double m     = 0.5 * (e[0] + e[1]);
      const double d[3]  = {e[0] - m, e[1] - m, e[2]};
      const double gamma = std::sqrt(0.5 * (d[0] * d[0] + d[1] * d[1]) + d[2] * d[2]);
      // 1 - 1 / (1 + x) = x / (1 + x): continuous and exact down to gamma = 0.
      const double x = gamma / gamma_r;
      const double c = -two_G0 * x / (1 + x);
      return {{c * d[0], c * d[1], c * d[2]}};
    }


    RveWhereNeeded::~RveWhereNeeded() = default;


    double
    RveWhereNeeded::p_wave_modulus() const
    {
      double M = pool->p_wave_modulus();
      for (const auto &t : tangents)
        M = std::max({M, t.C[0][0], t.C[1][1]});
      return M;
    }


    bool
    RveWhereNeeded::fires(const physics::StressIncrement<2>   &point,
                          const dealii::SymmetricTensor<2, 2> &s,
                          const physics::PointHistory<2>      &h) const
    {
      using C = physics::PromotionParameters::Criterion;
      for (const auto c : where.criteria)
        switch (c)
        {
          case C::temperature:
            if (point.temperature < where.temperature_band)
              return true;
            break;
          case C::ice_saturation:
            if (point.ice_saturation > where.ice_saturation)
              return true;
            break;
          case C::strain:
          {
            const auto e = dealii::symmetrize(h.deformation);
            if (std::sqrt(e * e) > where.strain)
              return true;
            break;
          }
          case C::stress_ratio:
          {
            const double p = -0.5 * (s[0][0] + s[1][1]);
            const double q =
                std::sqrt(0.25 * (s[0][0] - s[1][1]) * (s[0][0] - s[1][1]) + s[0][1] * s[0][1]);
            if (!(p > 0) || q > where.stress_ratio * p)
              return true;
            break;
          }
          case C::region:
            if (region->value(point.position, 0.0) != 0.0)
              return true;
            break;
        }
      return false;
    }


    void
    RveWhereNeeded::add_neighbours(const std::vector<physics::StressIncrement<2>> &points,
                                   const std::vector<physics::PointHistory<2>>    &histories,
                                   const std::vector<char>                        &fire,
                                   std::vector<char>                              &promote) const
    {
      const double d = where.neighbourhood;
      if (!(d > 0))
        return;
      // Every rank's firing points, in buckets of side d: a point within d of one lies in its
      // bucket or in one of the eight around it.
      std::vector<dealii::Point<2>> local;
      for (std::size_t k = 0; k < points.size(); ++k)
        if (fire[k])
          local.push_back(points[k].position);
      const auto seeds = all_gather_concatenated(pool->communicator(), local);
      if (seeds.empty())
        return;
      const auto key = [d](const long i, const long j)
      { return (static_cast<std::uint64_t>(i) << 32) ^ static_cast<std::uint32_t>(j); };
      std::unordered_map<std::uint64_t, std::vector<dealii::Point<2>>> buckets;
      for (const auto &x : seeds)
        buckets[key(std::lround(std::floor(x[0] / d)), std::lround(std::floor(x[1] / d)))]
            .push_back(x);
      for (std::size_t k = 0; k < points.size(); ++k)
      {
        if (promote[k] || histories[k].rve != 0)
          continue;
        const auto &x = points[k].position;
        const long  i = std::lround(std::floor(x[0] / d)), j = std::lround(std::floor(x[1] / d));
        for (long a = i - 1; a <= i + 1 && !promote[k]; ++a)
          for (long b = j - 1; b <= j + 1 && !promote[k]; ++b)
          {
            const auto it = buckets.find(key(a, b));
            if (it == buckets.end())
              continue;
            for (const auto &y : it->second)
              if (x.distance_square(y) <= d * d)
              {
                promote[k] = 1;
                break;
              }
          }
      }
    }


    void
    RveWhereNeeded::initial_stresses(const std::vector<unsigned long long>          &ids,
                                     const std::vector<physics::StressIncrement<2>> &points,
                                     std::vector<dealii::SymmetricTensor<2, 2>>     &stresses,
                                     std::vector<physics::PointHistory<2>>          &histories)
    {
      AssertDimension(ids.size(), points.size());
      const std::size_t n = ids.size();
      fire.assign(n, 0);
      for (std::size_t k = 0; k < n; ++k)
      {
        histories[k].ice_saturation = points[k].ice_saturation;
        fire[k]                     = fires(points[k], stresses[k], histories[k]);
      }
      promote = fire;
      add_neighbours(points, histories, fire, promote);
      rve_ids.clear();
      rve_points.clear();
      for (std::size_t k = 0; k < n; ++k)
        if (promote[k] || histories[k].rve != 0)
        {
          rve_ids.push_back(ids[k]);
          rve_points.push_back(k);
        }
      // Collective: the pool creates the RVEs at their owners and returns the packings' stress.
      pool->initial_stresses(rve_ids, rve_stresses);
      for (std::size_t r = 0; r < rve_points.size(); ++r)
      {
        stresses[rve_points[r]]      = rve_stresses[r];
        histories[rve_points[r]].rve = 1;
      }
      const MPI_Comm comm = pool->communicator();
      stats.n_points      = dealii::Utilities::MPI::sum(static_cast<unsigned long long>(n), comm);
      stats.n_rves =
          dealii::Utilities::MPI::sum(static_cast<unsigned long long>(rve_ids.size()), comm);
      stats.at_start  = stats.n_rves;
      rves_at_balance = stats.n_rves;
    }


    void
    RveWhereNeeded::update_stresses(const std::vector<unsigned long long>          &ids,
                                    const std::vector<physics::StressIncrement<2>> &increments,
                                    std::vector<dealii::SymmetricTensor<2, 2>>     &stresses,
                                    std::vector<physics::PointHistory<2>>          &histories)
    {
      AssertDimension(ids.size(), increments.size());
      AssertDimension(ids.size(), stresses.size());
      AssertDimension(ids.size(), histories.size());
      const std::size_t n    = ids.size();
      const MPI_Comm    comm = pool->communicator();

      // The history of every point (what its RVE would be driven by, Eq. 51), the continuum law
      // of those without one (the tangent of their packing, with the Jaumann terms), and the
      // increments of those with one for the pool.
      rve_ids.clear();
      rve_increments.clear();
      rve_stresses.clear();
      rve_points.clear();
      const std::size_t n_packings = tangents.size();
      for (std::size_t k = 0; k < n; ++k)
      {
        const auto                 &inc    = increments[k];
        const dealii::Tensor<2, 2> &L      = inc.velocity_gradient_increment;
        const double                e_T    = beta_s * inc.temperature_increment;
        dealii::Tensor<2, 2>        grad_u = L;
        grad_u[0][0] -= e_T;
        grad_u[1][1] -= e_T;
        const std::array<double, 3> e_old = strain_of(histories[k].deformation);
        histories[k].deformation += grad_u;
        const double dS_c           = inc.ice_saturation - histories[k].ice_saturation;
        histories[k].ice_saturation = inc.ice_saturation;
        if (histories[k].rve != 0)
        {
          rve_ids.push_back(ids[k]);
          rve_increments.push_back(inc);
          rve_stresses.push_back(stresses[k]);
          rve_points.push_back(k);
          continue;
        }
        const unsigned int            p    = ids[k] % n_packings;
        const auto                   &C    = tangents[p].C;
        const auto                    de   = dealii::symmetrize(grad_u);
        const double                  e[3] = {de[0][0], de[1][1], de[0][1]};
        dealii::SymmetricTensor<2, 2> ds;
        ds[0][0] = C[0][0] * e[0] + C[0][1] * e[1] + C[0][2] * e[2];
        ds[1][1] = C[1][0] * e[0] + C[1][1] * e[1] + C[1][2] * e[2];
        ds[0][1] = C[2][0] * e[0] + C[2][1] * e[1] + C[2][2] * e[2];
        // The shear softening, as the change of its correction at the accumulated strain: the
        // corrections telescope, so the deviatoric stress is that of the secant law whatever
        // the steps.
        if (std::isfinite(softenings[p].gamma_r))
        {
          const auto a = softenings[p].correction(e_old);
          const auto b = softenings[p].correction(strain_of(histories[k].deformation));
          ds[0][0] += b[0] - a[0];
          ds[1][1] += b[1] - a[1];
          ds[0][1] += b[2] - a[2];
        }
        // The ice of Eq. 45 expands the grains: its stress per unit S_c, measured on the packing.
        const auto &h = ice_stresses[p];
        ds[0][0] += h[0] * dS_c;
        ds[1][1] += h[1] * dS_c;
        ds[0][1] += h[2] * dS_c;
        const dealii::Tensor<2, 2> W = 0.5 * (L - dealii::transpose(L));
        const dealii::Tensor<2, 2> s = stresses[k];
        stresses[k] += ds + dealii::symmetrize(W * s - s * W);
      }
      pool->update_stresses(rve_ids, rve_increments, rve_stresses);
      for (std::size_t r = 0; r < rve_points.size(); ++r)
        stresses[rve_points[r]] = rve_stresses[r];

      // Which points a criterion promotes, here or (neighbourhood) nearby. Points with an RVE
      // take part as neighbours only.
      fire.assign(n, 0);
      const bool neighbours = where.neighbourhood > 0;
      for (std::size_t k = 0; k < n; ++k)
        if (neighbours || histories[k].rve == 0)
          fire[k] = fires(increments[k], stresses[k], histories[k]);
      promote.assign(n, 0);
      for (std::size_t k = 0; k < n; ++k)
        promote[k] = fire[k] && histories[k].rve == 0;
      add_neighbours(increments, histories, fire, promote);

      std::vector<unsigned long long>            new_ids;
      std::vector<dealii::Tensor<2, 2>>          drive;
      std::vector<unsigned int>                  n_increments;
      std::vector<double>                        S_c;
      std::vector<dealii::SymmetricTensor<2, 2>> new_stresses;
      std::vector<std::size_t>                   new_points;
      for (std::size_t k = 0; k < n; ++k)
        if (promote[k])
        {
          const auto &H       = histories[k].deformation;
          double      largest = 0;
          for (unsigned int i = 0; i < 2; ++i)
            for (unsigned int j = 0; j < 2; ++j)
              largest = std::max(largest, std::abs(H[i][j]));
          new_ids.push_back(ids[k]);
          drive.push_back(H);
          n_increments.push_back(
              std::max(1u, static_cast<unsigned int>(std::ceil(largest / where.drive_strain))));
          S_c.push_back(increments[k].ice_saturation);
          new_stresses.push_back(stresses[k]);
          new_points.push_back(k);
        }
      const auto n_new =
          dealii::Utilities::MPI::sum(static_cast<unsigned long long>(new_ids.size()), comm);
      stats.n_points = dealii::Utilities::MPI::sum(static_cast<unsigned long long>(n), comm);
      if (n_new == 0)
        return;
      pool->promote(new_ids, drive, n_increments, S_c, where.relaxation_steps, new_stresses);
      Jump   largest{0, 0};
      double sum = 0;
      for (std::size_t r = 0; r < new_points.size(); ++r)
      {
        const std::size_t k    = new_points[r];
        const auto        d    = new_stresses[r] - stresses[k];
        const double      size = std::sqrt(d * d);
        sum += size;
        if (size > largest.size)
          largest = {size, ids[k]};
        stresses[k]      = new_stresses[r];
        histories[k].rve = 1;
      }
      jump_sum += dealii::Utilities::MPI::sum(sum, comm);
      for (const auto &j : all_gather_concatenated(comm, std::vector<Jump>{largest}))
        if (j.size > stats.max_jump ||
            (j.size == stats.max_jump && j.size > 0 && j.id < stats.max_jump_id))
        {
          stats.max_jump    = j.size;
          stats.max_jump_id = j.id;
        }
      stats.promoted += n_new;
      stats.n_rves += n_new;
      stats.mean_jump = jump_sum / stats.promoted;
      rebalance_if_grown();
    }


    void
    RveWhereNeeded::rebalance_if_grown()
    {
      if (10 * stats.n_rves < 11 * rves_at_balance)
        return;
      pool->rebalance();
      rves_at_balance = stats.n_rves;
    }


    void
    RveWhereNeeded::start_run(dealii::TimerOutput *timer)
    {
      pool->start_run(timer);
      stats.promoted  = 0;
      stats.mean_jump = 0;
      stats.max_jump  = 0;
      jump_sum        = 0;
    }


    std::string
    RveWhereNeeded::progress_note() const
    {
      return "RVEs " + std::to_string(stats.n_rves) + " of " + std::to_string(stats.n_points);
    }


    std::string
    RveWhereNeeded::record_header() const
    {
      std::string h = pool->record_header();
      h.pop_back();
      return h + ",points\n";
    }


    std::string
    RveWhereNeeded::record_row() const
    {
      std::string r = pool->record_row();
      r.pop_back();
      return r + "," + std::to_string(stats.n_points) + "\n";
    }


    std::string
    RveWhereNeeded::summary(const double wall_seconds) const
    {
      char line[400];
      std::snprintf(line,
                    sizeof(line),
                    "Promotions: %llu of %llu points have their RVE (%llu from the start, %llu "
                    "promoted in this run); stress jump at promotion: mean %.4g Pa, largest %.4g "
                    "Pa (point %llu)\n",
                    (unsigned long long)stats.n_rves,
                    (unsigned long long)stats.n_points,
                    (unsigned long long)stats.at_start,
                    (unsigned long long)stats.promoted,
                    stats.mean_jump,
                    stats.max_jump,
                    stats.max_jump_id);
      return pool->summary(wall_seconds) + line;
    }


    std::string
    RveWhereNeeded::serialize() const
    {
      std::string out;
      put(out, where_needed_magic);
      put(out, stats);
      put(out, jump_sum);
      put(out, rves_at_balance);
      out += pool->serialize();
      return out;
    }


    void
    RveWhereNeeded::deserialize(const std::string &bytes)
    {
      std::size_t       pos  = 0;
      const std::size_t head = 8 + sizeof(PromotionStatistics) + 8 + 8;
      if (bytes.size() < head || get<std::uint64_t>(bytes, pos) != where_needed_magic)
        throw std::runtime_error("the state of 'DEM RVE where needed' is malformed or missing");
      stats           = get<PromotionStatistics>(bytes, pos);
      jump_sum        = get<double>(bytes, pos);
      rves_at_balance = get<std::uint64_t>(bytes, pos);
      pool->deserialize(bytes.substr(pos));
    }


    void
    RveWhereNeeded::save(ColumnWriter &out, const std::string &prefix) const
    {
      std::string head;
      put(head, where_needed_magic);
      put(head, stats);
      put(head, jump_sum);
      put(head, rves_at_balance);
      out.write(prefix + "statistics", head, head.size());
      pool->save(out, prefix + "pool/");
    }


    void
    RveWhereNeeded::load(ColumnReader &in, const std::string &prefix)
    {
      const std::size_t head = 8 + sizeof(PromotionStatistics) + 8 + 8;
      if (in.rows(prefix + "statistics") != 1)
        throw std::runtime_error("the state of 'DEM RVE where needed' is malformed or missing");
      std::vector<char> bytes(head);
      in.read(prefix + "statistics", bytes.data(), 1, head);
      const std::string b(bytes.begin(), bytes.end());
      std::size_t       pos = 0;
      if (get<std::uint64_t>(b, pos) != where_needed_magic)
        throw std::runtime_error("the state of 'DEM RVE where needed' is malformed or missing");
      stats           = get<PromotionStatistics>(b, pos);
      jump_sum        = get<double>(b, pos);
      rves_at_balance = get<std::uint64_t>(b, pos);
      pool->load(in, prefix + "pool/");
    }
  } // namespace coupling
} // namespace frost
