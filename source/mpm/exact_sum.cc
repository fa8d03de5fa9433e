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
      std::vector<double> global(largest.size());
      const int           ierr = MPI_Allreduce(largest.data(),
                                     global.data(),
                                     static_cast<int>(largest.size()),
                                     MPI_DOUBLE,
                                     MPI_MAX,
                                     comm);
      AssertThrowMPI(ierr);
      bool right = true;
      for (unsigned int k = 0; k < largest.size(); ++k)
      {
        largest[k] = 0;
        // A field of zeros is exact with any quantum; a NaN or infinite term leaves it as it is
        // (the result is not finite anyway and the run's checks report it).
        if (!(global[k] > 0) || !std::isfinite(global[k]))
          continue;
        const double q = std::ldexp(1.0, std::ilogb(global[k]) + headroom_bits - 52);
        if (q != quantum[k])
        {
          right      = false;
          quantum[k] = q;
          inverse[k] = 1.0 / q;
        }
      }
      return right;
    }
  } // namespace mpm
} // namespace frost
