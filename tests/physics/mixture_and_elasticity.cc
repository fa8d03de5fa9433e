// Mixture properties (Eqs. 1, 2, 4, 7) with the Table 2 values, and the linear thermo-elastic
// model: oedometric and thermal increments against lambda, G and beta_s (3 lambda + 2 G), a
// rigid spin that keeps the stress invariants, and the batched call.
#include <frost/physics/effective_stress_model.h>
#include <frost/physics/mixture.h>

#include <frost_tests.h>

using namespace frost::physics;

int
main()
{
  const PhaseProperties p;
  const double          phi = 0.1647;
  // Half the pore water frozen.
  const VolumeFractions n = VolumeFractions::of(phi, 0.5);
  frost_tests::check_close("n_s + n_l + n_c = 1", n.n_s + n.n_l + n.n_c, 1.0, 1e-15);
  frost_tests::check_close("rho_m",
                           mixture_density(p, n),
                           0.8353 * 2650 + 0.08235 * 1000 + 0.08235 * 917,
                           1e-12);
  frost_tests::check_close("C_m",
                           heat_capacity(p, n),
                           0.8353 * 2650 * 4200 + 0.08235 * 1000 * 800 + 0.08235 * 917 * 2060,
                           1e-12);
  frost_tests::check_close("kappa_m",
                           thermal_conductivity(p, n),
                           0.8353 * 2.4 + 0.08235 * 0.6 + 0.08235 * 2.2,
                           1e-12);
  frost_tests::check_close("zeta = 1 - 917/1000", p.zeta(), 0.083, 1e-12);
  frost_tests::check_close("beta_m (Eq. 2)",
                           mixture_expansivity(p, n),
                           0.8353 * 1.5e-5 + 0.08235 * 2.1e-4 + 0.917 * 0.08235 * 1.53e-4,
                           1e-12);

  const double                               lambda = 4.41e6, G = 9.56e6, beta_s = 1.5e-5;
  LinearThermoElastic<2>                     model(lambda, G, beta_s);
  std::vector<unsigned long long>            ids{7, 3, 11};
  std::vector<StressIncrement<2>>            inc(3);
  std::vector<dealii::SymmetricTensor<2, 2>> s(3);
  inc[0].velocity_gradient_increment[1][1]   = -1e-4; // oedometric compression
  inc[1].temperature_increment               = 10.0;  // heating at fixed strain
  const double theta                         = 1e-4;  // rigid spin of a stressed point
  inc[2].velocity_gradient_increment[0][1]   = -theta;
  inc[2].velocity_gradient_increment[1][0]   = theta;
  s[2][0][0]                                 = -2e5;
  s[2][1][1]                                 = -1e5;
  s[2][0][1]                                 = 3e4;
  const dealii::SymmetricTensor<2, 2> before = s[2];
  std::vector<PointHistory<2>>        histories(3);
  model.update_stresses(ids, inc, s, histories);

  frost_tests::check_close("oedometer: d sigma_yy = -(lambda + 2 G) 1e-4",
                           s[0][1][1],
                           -(lambda + 2 * G) * 1e-4,
                           1e-12);
  frost_tests::check_close("oedometer: d sigma_xx = -lambda 1e-4",
                           s[0][0][0],
                           -lambda * 1e-4,
                           1e-12);
  frost_tests::check_close("heating: sigma = -beta_s (3 lambda + 2 G) dT",
                           s[1][0][0],
                           -beta_s * (3 * lambda + 2 * G) * 10,
                           1e-12);
  frost_tests::check_close("heating: isotropic", s[1][1][1], s[1][0][0], 1e-14);
  frost_tests::check_close("spin: trace unchanged",
                           dealii::trace(s[2]),
                           dealii::trace(before),
                           1e-14);
  frost_tests::check_close("spin: norm unchanged to O(theta^2)",
                           s[2].norm(),
                           before.norm(),
                           2 * theta * theta);
  frost_tests::check_close("p-wave modulus", model.p_wave_modulus(), lambda + 2 * G, 1e-15);
  return frost_tests::finish();
}
