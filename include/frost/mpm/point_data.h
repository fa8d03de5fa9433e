#pragma once

#include <deal.II/base/exceptions.h>
#include <deal.II/base/types.h>
#include <deal.II/particles/property_pool.h> // types::particle_index

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace frost
{
  namespace mpm
  {
    /// Points per task of the loops over points on threads: enough work per task to outweigh
    /// its scheduling, and still several tasks for two cores at the quickstart's 864 points.
    /// Results do not depend on it.
    inline constexpr unsigned int points_per_task = 256;


    /**
     * The numbering of the local material points for one step: point p is the p-th particle in
     * the order of iteration over the particle handler when the numbering was made, and id(p) its
     * global id. ParticleGridWeights makes one each time it computes the weights; every
     * per-point array of that step (PointData) and every loop over the points (for_each_point)
     * refers to it. The stamp counts the numberings made, so that an array filled under one
     * numbering is recognised as stale under the next.
     */
    class PointNumbering
    {
    public:
      /// Number of local points.
      unsigned int
      n_points() const
      {
        return static_cast<unsigned int>(ids.size());
      }

      /// Global id of point @p p.
      dealii::types::particle_index
      id(const unsigned int p) const
      {
        AssertIndexRange(p, ids.size());
        return ids[p];
      }

      /// Numberings made so far by this object (0: none yet).
      std::uint64_t
      stamp() const
      {
        return current_stamp;
      }

    protected:
      /// Starts a new numbering; the ids follow with push_back on #ids.
      void
      start_numbering()
      {
        ids.clear();
        ++current_stamp;
      }

      std::vector<dealii::types::particle_index> ids;

    private:
      std::uint64_t current_stamp = 0;
    };


    /**
     * One value per local material point for one step, keyed by a PointNumbering: entry p is
     * point p of the numbering the array was last sized with (reinit). In Debug builds every
     * access checks that the numbering is still the current one (its stamp) and p in range, so an
     * array filled in one step and read after the weights were recomputed, or sized with another
     * numbering, stops the run instead of giving points the data of others.
     */
    template <typename T>
    class PointData
    {
    public:
      /// Sizes the array for the points of @p numbering (the values are kept where they exist).
      void
      reinit(const PointNumbering &numbering)
      {
        this->numbering = &numbering;
        stamp           = numbering.stamp();
        values.resize(numbering.n_points());
      }

      /// Empties the array: it then holds no point's value (size 0) until reinit().
      void
      clear()
      {
        numbering = nullptr;
        values.clear();
      }

      bool
      empty() const
      {
        return values.empty();
      }

      std::size_t
      size() const
      {
        return values.size();
      }

      /// Whether the array is sized for the current numbering of the weights it was sized with.
      bool
      is_current() const
      {
        return numbering != nullptr && stamp == numbering->stamp() &&
               values.size() == numbering->n_points();
      }

      T &
      operator[](const unsigned int p)
      {
        Assert(is_current(), ExcStale());
        AssertIndexRange(p, values.size());
        return values[p];
      }

      const T &
      operator[](const unsigned int p) const
      {
        Assert(is_current(), ExcStale());
        AssertIndexRange(p, values.size());
        return values[p];
      }

      /// The values as a plain vector, in the numbering's order (for batched calls).
      const std::vector<T> &
      vector() const
      {
        Assert(is_current(), ExcStale());
        return values;
      }

      std::vector<T> &
      vector()
      {
        Assert(is_current(), ExcStale());
        return values;
      }

      DeclExceptionMsg(ExcStale,
                       "A per-point array is used with a numbering of the points other than the "
                       "one it was sized with (the weights were recomputed, or the points "
                       "changed, since it was filled).");

    private:
      const PointNumbering *numbering = nullptr;
      std::uint64_t         stamp     = 0;
      std::vector<T>        values;
    };


    /**
     * The local points of @p points with their index in @p numbering, for a range loop:
     * `for (const auto &[p, particle] : numbered(points, weights))`. In Debug builds it checks
     * that the particle handler still holds the numbered points in that order (their count, and
     * each particle's id against id(p)), so a loop after the points were sorted or moved to
     * other cells without new weights is caught. In Release it is the handler's own loop with a
     * counter: the loop body stays in the caller, where the compiler optimises it as before.
     */
    template <class Points>
    class NumberedPoints
    {
    public:
      using base_iterator = decltype(std::declval<Points &>().particle_handler.begin());
      using accessor      = decltype(*std::declval<base_iterator &>());

      /// One point: its index in the numbering and its particle.
      struct Item
      {
        unsigned int index;
        accessor     particle;
      };

      class iterator
      {
      public:
        iterator(base_iterator it, const PointNumbering &numbering)
            : it(it)
            , numbering(&numbering)
        {
        }

        Item
        operator*()
        {
          Assert(it->get_id() == numbering->id(p),
                 dealii::ExcMessage("The points were reordered since they were numbered "
                                    "(weights computed): recompute the weights first."));
          return {p, *it};
        }

        iterator &
        operator++()
        {
          ++it;
          ++p;
          return *this;
        }

        bool
        operator!=(const iterator &other) const
        {
          return it != other.it;
        }

      private:
        base_iterator         it;
        unsigned int          p = 0;
        const PointNumbering *numbering;
      };

      NumberedPoints(Points &points, const PointNumbering &numbering)
          : points(points)
          , numbering(numbering)
      {
        Assert(points.particle_handler.n_locally_owned_particles() == numbering.n_points(),
               dealii::ExcMessage(
                   "The points changed since they were numbered (weights computed): " +
                   std::to_string(points.particle_handler.n_locally_owned_particles()) +
                   " local points, " + std::to_string(numbering.n_points()) + " numbered."));
      }

      iterator
      begin() const
      {
        return iterator(points.particle_handler.begin(), numbering);
      }

      iterator
      end() const
      {
        return iterator(points.particle_handler.end(), numbering);
      }

    private:
      Points               &points;
      const PointNumbering &numbering;
    };


    /// The points of @p points numbered by @p numbering (NumberedPoints), for a range loop.
    template <class Points>
    inline NumberedPoints<Points>
    numbered(Points &points, const PointNumbering &numbering)
    {
      return NumberedPoints<Points>(points, numbering);
    }


    /// Calls @p f(p, particle) for every point of numbered(@p points, @p numbering).
    template <class Points, class Function>
    inline void
    for_each_point(Points &points, const PointNumbering &numbering, Function &&f)
    {
      for (const auto &[p, particle] : numbered(points, numbering))
        f(p, particle);
    }
  } // namespace mpm
} // namespace frost
