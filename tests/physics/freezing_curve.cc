// SFCC (Eq. 3) and relative permeability (Eq. 6) pointwise, with P_0 = 100 kPa, lambda = 0.4,
// rho_c = 917 kg/m^3, L_f = 334 kJ/kg. Reference values computed independently (Python, double
// precision) from the printed formulas; the derivative against central differences.
#include <frost/physics/freezing_curve.h>

#include <cmath>
#include <frost_tests.h>

int
main()
{
  const frost::physics::FreezingCurve c;
  frost_tests::check_close("S_l(+5 C) = 1", c.liquid_saturation(5.0), 1.0, 0);
  frost_tests::check_close("S_l(0 C) = 1", c.liquid_saturation(0.0), 1.0, 0);
  frost_tests::check_close("dS_l/dT(+5 C) = 0", c.liquid_saturation_derivative(5.0), 0.0, 0, 1);
  frost_tests::check_close("S_l(-0.1 C)", c.liquid_saturation(-0.1), 0.7281120722208542, 1e-12);
  frost_tests::check_close("S_l(-1 C)", c.liquid_saturation(-1.0), 0.19797182069500688, 1e-12);
  frost_tests::check_close("S_l(-5 C)", c.liquid_saturation(-5.0), 0.06781593243121234, 1e-12);
  for (const double T : {-0.05, -0.5, -2.0, -5.0})
  {
    const double h  = 1e-6;
    const double fd = (c.liquid_saturation(T + h) - c.liquid_saturation(T - h)) / (2 * h);
    frost_tests::check_close("dS_l/dT at " + frost_tests::sig(T, 2) + " C against differences",
                             c.liquid_saturation_derivative(T),
                             fd,
                             1e-6);
  }
  // The derivative is finite and continuous at the edges of the SFCC's domain: tiny negative T
  // (the logarithm of (T + 273.15) / 273.15 rounds to 0; x^n / x was 0/0 there), a zero latent
  // heat, and lambda near 1 (x^(n - 1) overflows).
  for (const double T : {-1e-17, -1e-300})
    frost_tests::check(std::abs(c.liquid_saturation_derivative(T)) < 1e-6 &&
                           c.liquid_saturation(T) == 1.0,
                       "|dS_l/dT| < 1e-6 and S_l = 1 at T = " + frost_tests::sig(T, 1) + " C");
  {
    frost::physics::FreezingCurve no_latent = c;
    no_latent.latent_heat                   = 0;
    frost_tests::check(no_latent.liquid_saturation_derivative(-5) == 0 &&
                           no_latent.liquid_saturation(-5) == 1.0,
                       "latent heat 0: S_l = 1 and dS_l/dT = 0 at -5 C");
    frost::physics::FreezingCurve steep = c;
    steep.lambda                        = 0.999;
    bool finite                         = true;
    for (double T = -200; T < 0; T += 0.37)
      finite = finite && std::isfinite(steep.liquid_saturation_derivative(T));
    frost_tests::check(finite, "lambda = 0.999: dS_l/dT finite on [-200, 0) C");
  }
  bool monotone = true;
  for (double T = -20; T < 0; T += 0.01)
    monotone = monotone && c.liquid_saturation(T) < c.liquid_saturation(T + 0.01) + 1e-15 &&
               c.liquid_saturation(T) > 0;
  frost_tests::check(monotone, "S_l rises monotonically with T in (0, 1] on [-20, 0] C");

  frost_tests::check_close("k_r(1) = 1", c.relative_permeability(1.0), 1.0, 1e-14);
  frost_tests::check_close("k_r(0) = 0", c.relative_permeability(0.0), 0.0, 0, 1);
  frost_tests::check_close("k_r(0.5)", c.relative_permeability(0.5), 0.003962729626197075, 1e-12);
  frost_tests::check_close("k_r(0.9)", c.relative_permeability(0.9), 0.18616185019482176, 1e-12);
  return frost_tests::finish();
}
