#pragma once

#include <frost/mpm/exact_sum.h>
#include <frost/mpm/particle_to_grid.h>
#include <frost/mpm/point_data.h>
#include <frost/mpm/shape_functions.h>

#include <deal.II/base/array_view.h>
#include <deal.II/base/exceptions.h>
#include <deal.II/base/point.h>

#include <cstdint>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <type_traits>
#include <vector>

namespace frost
{
  namespace mpm
  {
    /**
     * Random access to the points of a numbering: point p's properties and location through its
     * particle (ParticleGridWeights::point_iterators), so that a loop over the points can run on
     * threads. Valid while the points are those of the weights (no point added, removed or
     * sorted since they were computed). @p Points is `MaterialPoints<dim>` (read and write) or
     * `const MaterialPoints<dim>` (read).
     */
    template <int dim, class Points>
    class PointAccess
    {
    public:
      using value_type = std::conditional_t<std::is_const_v<Points>, const double, double>;

      PointAccess(Points &points, const ParticleGridWeights<dim> &weights)
          : particles(weights.point_iterators)
      {
        (void)points;
        Assert(points.particle_handler.n_locally_owned_particles() == weights.n_points(),
               dealii::ExcMessage("The points changed since they were numbered (weights "
                                  "computed): recompute the weights first."));
      }

      dealii::ArrayView<value_type>
      properties(const unsigned int p) const
      {
        auto particle = particles[p];
        return particle->get_properties();
      }

      dealii::Point<dim>
      location(const unsigned int p) const
      {
        return particles[p]->get_location();
      }

      void
      set_location(const unsigned int p, const dealii::Point<dim> &x) const
      {
        static_assert(!std::is_const_v<Points>, "The points are read-only here.");
        auto particle = particles[p];
        particle->set_location(x);
      }

    private:
      const std::vector<typename dealii::Particles::ParticleHandler<dim>::particle_iterator>
          &particles;
    };


    /// The points of @p weights for reading and writing (PointAccess).
    template <int dim>
    PointAccess<dim, MaterialPoints<dim>>
    access(MaterialPoints<dim> &points, const ParticleGridWeights<dim> &weights)
    {
      return {points, weights};
    }

    /// The points of @p weights for reading (PointAccess).
    template <int dim>
    PointAccess<dim, const MaterialPoints<dim>>
    access(const MaterialPoints<dim> &points, const ParticleGridWeights<dim> &weights)
    {
      return {points, weights};
    }


    /**
     * Calls @p f(p) for every point p of @p numbering, on all threads (TBB). @p f must write
     * only the data of point p (its properties, entry p of a PointData); then the result does
     * not depend on the number of threads.
     */
    template <class Function>
    void
    for_each_point_on_threads(const PointNumbering &numbering, Function &&f)
    {
      tbb::parallel_for(tbb::blocked_range<unsigned int>(0, numbering.n_points(), points_per_task),
                        [&](const tbb::blocked_range<unsigned int> &range)
                        {
                          for (unsigned int p = range.begin(); p < range.end(); ++p)
                            f(p);
                        });
    }


    /// The addresses of the vectors of @p fields (one per direction), for NodalScatter::run.
    template <class Fields>
    std::vector<NodalVector *>
    pointers_to(Fields &fields)
    {
      std::vector<NodalVector *> out;
      for (auto &v : fields)
        out.push_back(&v);
      return out;
    }


    /**
     * Particle-to-grid sums on all threads. Each thread adds the terms of its points into its
     * own arrays over the locally relevant nodes, each term rounded by the thread's copy of the
     * pass's ExactSums; the arrays are then added to the nodal vectors. The sums being exact, the
     * result is bitwise the one of a single thread taking the points in order, on any number of
     * threads. Without exact sums (`Grid/Rank-independent results = false`) the order of the terms
     * matters, and the points are summed on one thread in their order, as a plain loop does: the
     * results do not depend on the number of threads either way.
     */
    class NodalScatter
    {
    public:
      /// One thread's arrays.
      class Sink
      {
      public:
        /// Adds the term @p x of field @p k at the node of weight entry @p e.
        void
        add(const unsigned int k, const unsigned int e, const double x)
        {
          values[k * n_nodes + local_node[e]] += sums(k, x);
        }

      private:
        friend class NodalScatter;
        ExactSums           sums;
        std::vector<double> values;
        const unsigned int *local_node = nullptr;
        std::size_t         n_nodes    = 0;
        std::uint64_t       pass       = 0;
      };

      /**
       * One pass: zeroes nothing (the caller zeroes @p fields), calls @p body(p, sink) for every
       * point of @p weights and adds the arrays to @p fields (field k of the sink goes to
       * fields[k]); the largest terms go to @p sums for its confirm().
       */
      template <int dim, class Body>
      void
      run(const ParticleGridWeights<dim>   &weights,
          ExactSums                        &sums,
          const std::vector<NodalVector *> &fields,
          Body                            &&body)
      {
        ++pass;
        const std::size_t n_nodes = weights.relevant_nodes.size();
        const auto        prepare = [&](Sink &s)
        {
          s.sums.start_from(sums);
          s.values.assign(fields.size() * n_nodes, 0.0);
          s.local_node = weights.local_node.data();
          s.n_nodes    = n_nodes;
          s.pass       = pass;
        };
        const unsigned int n = weights.n_points();
        if (sums.is_enabled())
          tbb::parallel_for(tbb::blocked_range<unsigned int>(0, n, points_per_task),
                            [&](const tbb::blocked_range<unsigned int> &range)
                            {
                              Sink &s = sinks.local();
                              if (s.pass != pass)
                                prepare(s);
                              for (unsigned int p = range.begin(); p < range.end(); ++p)
                                body(p, s);
                            });
        else
        {
          prepare(serial);
          for (unsigned int p = 0; p < n; ++p)
            body(p, serial);
        }
        const auto reduce = [&](Sink &s)
        {
          if (s.pass != pass)
            return;
          for (unsigned int k = 0; k < fields.size(); ++k)
          {
            NodalVector  &v      = *fields[k];
            const double *values = s.values.data() + k * n_nodes;
            for (std::size_t j = 0; j < n_nodes; ++j)
              if (values[j] != 0)
                v(weights.relevant_nodes[j]) += values[j];
          }
          sums.absorb(s.sums);
        };
        if (sums.is_enabled())
          for (Sink &s : sinks)
            reduce(s);
        else
          reduce(serial);
      }

    private:
      tbb::enumerable_thread_specific<Sink> sinks;
      Sink                                  serial;
      std::uint64_t                         pass = 0;
    };
  } // namespace mpm
} // namespace frost
