#include <frost/mpm/exact_sum.h>

#include <deal.II/base/mpi.h>

namespace frost
{
  namespace mpm
  {
    bool
    ExactSums::confirm(MPI_Comm comm)
    {
      if (!enabled)
        return true;
      std::vector<double> local(fields.size()), global(fields.size());
      for (unsigned int k = 0; k < fields.size(); ++k)
        local[k] = fields[k].largest;
      const int ierr = MPI_Allreduce(local.data(),
                                     global.data(),
                                     static_cast<int>(local.size()),
                                     MPI_DOUBLE,
                                     MPI_MAX,
                                     comm);
      AssertThrowMPI(ierr);
      bool right = true;
      for (unsigned int k = 0; k < fields.size(); ++k)
      {
        Field &f  = fields[k];
        f.largest = 0;
        // A field of zeros is exact with any quantum; a NaN or infinite term leaves it as it is
        // (the result is not finite anyway and the run's checks report it).
        if (!(global[k] > 0) || !std::isfinite(global[k]))
          continue;
        const double q = std::ldexp(1.0, std::ilogb(global[k]) + headroom_bits - 52);
        if (q != f.quantum)
        {
          right     = false;
          f.quantum = q;
          f.inverse = 1.0 / q;
        }
      }
      return right;
    }
  } // namespace mpm
} // namespace frost
