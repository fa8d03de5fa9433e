#pragma once

#include <deal.II/base/exceptions.h>

#include <algorithm>
#include <cmath>
#include <mpi.h>
#include <vector>

namespace frost
{
  namespace mpm
  {
    /**
     * Particle-to-grid sums whose value does not depend on the order of their terms, so that a
     * nodal field is bitwise the same on any number of ranks and in any particle order
     * (doc/design_decisions.md, "Rank-independent results").
     *
     * Each term x of field k is rounded to a multiple of a power-of-two quantum q_k =
     * 2^(E_k + headroom_bits - 52), where 2^E_k <= max |x| < 2^(E_k + 1) over all terms of the
     * field on all ranks. The rounding moves a term by at most 2^(headroom_bits - 53) of the
     * field's largest term; the sums of such multiples are exact in double precision while at
     * most 2^headroom_bits terms meet at a node, so their order does not matter, on one rank,
     * across ranks (compress) or in a Trilinos matrix.
     *
     * The quantum must be known before the terms are summed, and it is the one of this step's
     * largest term: a pass rounds with the quantum of the previous pass, tracks the largest term,
     * and confirm() says whether the quantum was right; if not, the caller zeroes its fields and
     * repeats the pass (once per field and run, and again when a field's largest term crosses a
     * power of two). The result is a function of this step's terms alone, so restarts need no
     * extra state.
     *
     * Disabled, operator() returns its argument and confirm() is true without communication.
     */
    class ExactSums
    {
    public:
      /// Up to 2^10 = 1024 terms per node (ParticleGridWeights::compute() allows 512 points per
      /// node, which leaves room for boundary-face terms): GIMP brings 36 to 64 points to a node of
      /// a grid with 2 x 2 points per cell. Terms are rounded by at most 2^-43 = 1.1e-13 of the
      /// field's largest term.
      static constexpr int headroom_bits = 10;

      ExactSums(const unsigned int n_fields, const bool enabled)
          : enabled(enabled)
          , fields(n_fields)
      {
      }

      /// No fields, disabled: a per-thread copy before start_from().
      ExactSums()
          : ExactSums(0, false)
      {
      }

      /**
       * Makes this a thread's copy of @p master for one pass: the same quanta, nothing tracked
       * yet. Terms rounded by the copy are rounded exactly as by @p master, so that sums made on
       * several threads and added up are those of one thread (the sums are exact).
       */
      void
      start_from(const ExactSums &master)
      {
        enabled = master.enabled;
        fields  = master.fields;
        for (Field &f : fields)
          f.largest = 0;
      }

      /// Takes the largest terms a thread's copy (start_from) met in this pass into the tracking.
      void
      absorb(const ExactSums &copy)
      {
        AssertDimension(copy.fields.size(), fields.size());
        for (unsigned int k = 0; k < fields.size(); ++k)
          fields[k].largest = std::max(fields[k].largest, copy.fields[k].largest);
      }

      bool
      is_enabled() const
      {
        return enabled;
      }

      /// The term @p x of field @p k, rounded to the field's quantum.
      double
      operator()(const unsigned int k, const double x)
      {
        if (!enabled)
          return x;
        Field &f  = fields[k];
        f.largest = std::max(f.largest, std::abs(x));
        // Round to nearest integer multiple: exact for |x / q| < 2^51, and the sum with the
        // constant 1.5 * 2^52 is not reassociated without -ffast-math.
        constexpr double shift = 6755399441055744.0;
        const double     s     = x * f.inverse;
        return ((s + shift) - shift) * f.quantum;
      }

      /**
       * Ends a pass: the global largest terms (MPI_MAX, exact) give this pass's quanta. Returns
       * true if the pass used them, false if it has to be repeated; resets the tracking.
       */
      bool
      confirm(MPI_Comm comm);

      /// Runs @p pass (which zeroes its fields first) until it used the right quanta.
      template <class Pass>
      void
      sum(MPI_Comm comm, Pass &&pass)
      {
        do
          pass();
        while (!confirm(comm));
      }

    private:
      struct Field
      {
        double largest = 0, quantum = 0, inverse = 0;
      };
      bool               enabled;
      std::vector<Field> fields;
    };


    /**
     * Adds the cell vector @p local of the nodes @p dofs to @p v through the hanging-node
     * @p constraints, each term rounded by field @p k of @p sums: the exact counterpart of
     * AffineConstraints::distribute_local_to_global for homogeneous constraints.
     */
    template <class Constraints, class Indices, class LocalVector, class VectorType>
    void
    add_exactly(const Constraints &constraints,
                const Indices     &dofs,
                const LocalVector &local,
                VectorType        &v,
                ExactSums         &sums,
                const unsigned int k)
    {
      for (unsigned int i = 0; i < dofs.size(); ++i)
      {
        const auto *entries = constraints.get_constraint_entries(dofs[i]);
        if (entries == nullptr)
          v(dofs[i]) += sums(k, local(i));
        else
          for (const auto &[j, w] : *entries)
            v(j) += sums(k, w * local(i));
      }
    }
  } // namespace mpm
} // namespace frost
