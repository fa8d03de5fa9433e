#pragma once

namespace frost
{
  namespace dem
  {
    /**
     * The shear stiffness 2G_0 of a 2D tangent in Voigt form (xx, yy, xy with the engineering
     * shear strain): the mean of its pure-shear stiffness (eps_yy = -eps_xx) and its simple-shear
     * stiffness, as shear_secant() measures the secant. @p Matrix: any 3 x 3 array indexed C[i][j].
     */
    template <class Matrix>
    inline double
    tangent_shear_stiffness(const Matrix &C)
    {
      return 0.5 * (0.5 * (C[0][0] + C[1][1] - C[0][1] - C[1][0]) + C[2][2]);
    }

    /**
     * The reference strain gamma_r of the hyperbolic law G / G_0 = 1 / (1 + gamma / gamma_r)
     * (Hardin and Drnevich, 1972) through the secant ratio @p f = G_s / G_0 measured at the shear
     * strain @p gamma (0 < f < 1).
     */
    inline double
    hyperbolic_reference_strain(const double gamma, const double f)
    {
      return gamma * f / (1 - f);
    }
  } // namespace dem
} // namespace frost
