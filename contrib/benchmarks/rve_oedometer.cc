// Oedometer test of prepared RVEs (paper Fig. 6c), for the 2D convention study of
// doc/paper_notes.md: prints the constrained modulus M = d sigma_yy / d eps_yy and lambda = d
// sigma_xx / d eps_yy.
//
//   build/rve_oedometer THICKNESS [n_grains=400] [seeds=3] [compaction_friction=0.08]
//                       [strain=-4e-4] [equilibrated=0]
//
// Each seed: a packing compacted isotropically to 100 kPa (and, if equilibrated = 1, servo-
// equilibrated to the isotropic 100 kPa as the scenes do), then eps_yy = strain applied in 4
// increments of 100 DEM steps plus 400 relaxation steps each, lateral strain zero. Granular
// packings are stiffer at small strains: the strain sets the amplitude the modulus belongs to.
#include <frost/dem/packing.h>
#include <frost/dem/rve.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace frost::dem;

int
main(int argc, char **argv)
{
  if (argc < 2)
  {
    std::fprintf(stderr,
                 "usage: rve_oedometer THICKNESS [n_grains] [seeds] [friction] [strain] "
                 "[equilibrated]\n");
    return 1;
  }
  const double       thickness = std::atof(argv[1]);
  const unsigned int n_grains  = argc > 2 ? std::atoi(argv[2]) : 400;
  const unsigned int n_seeds   = argc > 3 ? std::atoi(argv[3]) : 3;
  PackingParameters  pk;
  pk.n_grains                    = n_grains;
  pk.compaction_friction         = argc > 4 ? std::atof(argv[4]) : 0.08;
  const double      eps          = argc > 5 ? std::atof(argv[5]) : -4e-4;
  const bool        equilibrated = argc > 6 && std::atoi(argv[6]) != 0;
  ContactParameters cp;
  cp.thickness = thickness;

  double sum_M = 0, sum_M2 = 0, sum_l = 0, sum_l2 = 0;
  for (unsigned int seed = 1; seed <= n_seeds; ++seed)
  {
    pk.seed        = seed;
    RveState state = generate_random_packing(pk, cp);
    compact_isotropically(state, pk, nullptr);
    if (equilibrated)
      equilibrate_isotropically(state, pk.target_pressure, 1e-4, 23.53e6);
    Rve       rve(state);
    RveResult r0 = rve.result();
    RveResult r  = r0;
    for (int k = 0; k < 4; ++k)
      r = rve.apply(Mat2{0, 0, 0, eps / 4}, 0.0, {100, 400});
    const double M = (r.stress.yy - r0.stress.yy) / eps, l = (r.stress.xx - r0.stress.xx) / eps;
    std::printf("seed %u: porosity %.4f, coordination %.3f, max overlap/r %.4f, M = %.3f MPa, "
                "lambda = %.3f MPa\n",
                seed,
                r0.porosity,
                r0.coordination,
                r0.max_overlap,
                M / 1e6,
                l / 1e6);
    sum_M += M;
    sum_M2 += M * M;
    sum_l += l;
    sum_l2 += l * l;
  }
  const double n = n_seeds;
  std::printf("t = %.4g m, %u grains: M = %.3f +- %.3f MPa, lambda = %.3f +- %.3f MPa "
              "(mean +- standard deviation over %u seeds)\n",
              thickness,
              n_grains,
              sum_M / n / 1e6,
              std::sqrt(std::max(0.0, sum_M2 / n - sum_M * sum_M / n / n)) / 1e6,
              sum_l / n / 1e6,
              std::sqrt(std::max(0.0, sum_l2 / n - sum_l * sum_l / n / n)) / 1e6,
              n_seeds);
  return 0;
}
