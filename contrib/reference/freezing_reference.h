// An independent reference solver for heat conduction with water-ice phase change (the paper's
// Eq. 7 with the SFCC of Eq. 3), written for verifying Frost and sharing no code with it.
//
// Form: the enthalpy method. The unknown of every grid node is the volumetric energy
//   e(T) = int_0^T C(tau) dtau - rho_c L phi (1 - S_l(T)),
//   C(T) = (1 - phi) rho_s c_s + phi [S_l rho_l c_l + (1 - S_l) rho_c c_c],
// and de/dt = div(kappa(T) grad T) is advanced by explicit Euler on a vertex-centred
// finite-volume grid (nodes on the boundary, half control volumes there, face conductivity the
// mean of its two nodes). The temperature of a node is recovered from its energy by a safeguarded
// Newton iteration on the strictly increasing e(T). The time step is 0.8 of the explicit limit
// with the smallest capacity and the largest conductivity, so latent heat never makes it unstable.
//
// int_0^T S_l is tabulated once on a graded grid and interpolated by cubic Hermite polynomials
// with the exact derivative S_l, which keeps e(T) accurate to about 1e-9 of rho_c L phi.
//
// Header only, standard C++17: used by tests/mpm (verification of the heat step) and by
// contrib/reference/freezing_reference.cc (profiles for the benchmarks and figures).
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <vector>

namespace frost_reference
{
  /// The mixture and its freezing curve; defaults are the paper's Table 2 with physical heat
  /// capacities (grains 800, water 4200, ice 2060 J/kg/C).
  struct Material
  {
    double porosity = 0.3;
    double rho_s = 2650, rho_l = 1000, rho_c = 917;
    double c_s = 800, c_l = 4200, c_c = 2060;
    double kappa_s = 2.4, kappa_l = 0.6, kappa_c = 2.2;
    double P0 = 1e5, lambda = 0.4, latent_heat = 334e3;
    bool   phase_change = true;
  };

  /// Eq. 3 and the enthalpy of Material, with its inverse.
  class Enthalpy
  {
  public:
    explicit Enthalpy(const Material &m)
        : m(m)
        , a(m.rho_c * m.latent_heat / m.P0)
        , n(1.0 / (1.0 - m.lambda))
    {
      if (!(m.lambda > 0 && m.lambda < 1) || !(m.P0 > 0))
        throw std::invalid_argument("reference: need 0 < lambda < 1 and P0 > 0");
      // Nodes T_k = -T_span (k / K)^4: dense where S_l is steep, just below 0 C.
      const unsigned int K = 4000;
      grid.resize(K + 1);
      integral.resize(K + 1);
      node_saturation.resize(K + 1);
      for (unsigned int k = 0; k <= K; ++k)
      {
        grid[k]            = -T_span * std::pow(double(k) / K, 4);
        node_saturation[k] = saturation(grid[k]);
      }
      integral[0] = 0;
      // Five-point Gauss-Legendre on every panel.
      const double xg[5] = {-0.9061798459386640,
                            -0.5384693101056831,
                            0.0,
                            0.5384693101056831,
                            0.9061798459386640};
      const double wg[5] = {0.2369268850561891,
                            0.4786286704993665,
                            0.5688888888888889,
                            0.4786286704993665,
                            0.2369268850561891};
      for (unsigned int k = 0; k < K; ++k)
      {
        const double lo = grid[k + 1], hi = grid[k], mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
        double       s = 0;
        for (unsigned int q = 0; q < 5; ++q)
          s += wg[q] * saturation(mid + half * xg[q]);
        integral[k + 1] = integral[k] - half * s; // int_0^T with T < 0 is negative
      }
    }

    /// S_l(T) of Eq. 3; 1 at and above 0 C.
    double
    saturation(const double T) const
    {
      if (!m.phase_change || T >= 0)
        return 1.0;
      const double x = -a * std::log1p(T / kelvin);
      return std::pow(1.0 + std::pow(x, n), -m.lambda);
    }

    /// dS_l/dT, written without dividing by x (finite at every T > -273.15 C).
    double
    saturation_derivative(const double T) const
    {
      if (!m.phase_change || T >= 0)
        return 0.0;
      const double x = -a * std::log1p(T / kelvin);
      const double dS_dx =
          -m.lambda * n * std::pow(x, n - 1.0) * std::pow(1.0 + std::pow(x, n), -m.lambda - 1.0);
      return dS_dx * (-a / (T + kelvin));
    }

    /// C(T), J/m^3/C.
    double
    capacity(const double T) const
    {
      const double S = saturation(T), phi = m.porosity;
      return (1 - phi) * m.rho_s * m.c_s + phi * (S * m.rho_l * m.c_l + (1 - S) * m.rho_c * m.c_c);
    }

    /// kappa(T), W/m/C.
    double
    conductivity(const double T) const
    {
      const double S = saturation(T), phi = m.porosity;
      return (1 - phi) * m.kappa_s + phi * (S * m.kappa_l + (1 - S) * m.kappa_c);
    }

    /// de/dT = C + rho_c L phi dS_l/dT > 0.
    double
    apparent_capacity(const double T) const
    {
      double C = capacity(T);
      if (m.phase_change)
        C += m.rho_c * m.latent_heat * m.porosity * saturation_derivative(T);
      return C;
    }

    /// e(T), J/m^3, 0 for unfrozen soil at 0 C.
    double
    energy(const double T) const
    {
      const double phi = m.porosity, grains = (1 - phi) * m.rho_s * m.c_s;
      if (!m.phase_change || T >= 0)
        return grains * T + phi * m.rho_l * m.c_l * T;
      const double G = saturation_integral(T);
      return grains * T + phi * (m.rho_c * m.c_c * T + (m.rho_l * m.c_l - m.rho_c * m.c_c) * G) -
             m.rho_c * m.latent_heat * phi * (1 - saturation(T));
    }

    /// T with e(T) = @p e; @p guess starts the iteration.
    double
    temperature(const double e, const double guess) const
    {
      double lo = -T_span, hi = 1e4;
      if (!(e > energy(lo) && e < energy(hi)))
        throw std::range_error("reference: energy outside the tabulated range");
      double T = std::clamp(guess, lo, hi);
      for (unsigned int it = 0; it < 200; ++it)
      {
        const double r = energy(T) - e;
        if (r > 0)
          hi = T;
        else
          lo = T;
        const double scale = std::max(1.0, std::abs(T));
        if (std::abs(r) <= 1e-13 * m.rho_c * m.latent_heat * std::max(m.porosity, 1e-3) ||
            hi - lo <= 1e-14 * scale)
          return T;
        double next = T - r / apparent_capacity(T);
        if (!(next > lo && next < hi))
          next = 0.5 * (lo + hi);
        T = next;
      }
      return T;
    }

    const Material &
    material() const
    {
      return m;
    }

  private:
    /// int_0^T S_l dtau for -T_span <= T < 0.
    double
    saturation_integral(const double T) const
    {
      if (T < -T_span)
        throw std::range_error("reference: temperature below the tabulated range");
      // grid is decreasing: find k with grid[k + 1] <= T <= grid[k].
      const unsigned int K = grid.size() - 1;
      unsigned int       k =
          std::min<unsigned int>(K - 1, static_cast<unsigned int>(std::pow(-T / T_span, 0.25) * K));
      while (k > 0 && grid[k] < T)
        --k;
      while (k + 1 < K && grid[k + 1] > T)
        ++k;
      const double x0 = grid[k], x1 = grid[k + 1], h = x1 - x0, s = (T - x0) / h;
      const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s,
                   h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
      return h00 * integral[k] + h10 * h * node_saturation[k] + h01 * integral[k + 1] +
             h11 * h * node_saturation[k + 1];
    }

    static constexpr double kelvin = 273.15;
    static constexpr double T_span = 200.0;
    Material                m;
    double                  a, n;
    std::vector<double>     grid, integral, node_saturation;
  };


  /// A Dirichlet condition: the nodes it holds and the temperature T(t).
  struct FixedTemperature
  {
    std::vector<unsigned int>     nodes;
    std::function<double(double)> value;
  };


  /**
   * Explicit enthalpy finite volumes on a uniform nx x ny grid of cells over [0, Lx] x [0, Ly]
   * (nodes at the cell corners; ny = 0 cells gives a 1D problem along x). Boundaries without a
   * fixed temperature are insulated.
   */
  class Solver
  {
  public:
    Solver(const Material                              &material,
           const double                                 Lx,
           const double                                 Ly,
           unsigned int                                 nx,
           unsigned int                                 ny,
           const std::function<double(double, double)> &initial_temperature)
        : h(material)
        , nx(nx)
        , ny(ny)
        , dx(Lx / nx)
        , dy(ny > 0 ? Ly / ny : 1.0)
        , Lx(Lx)
        , Ly(Ly)
    {
      const unsigned int n = n_nodes();
      T.resize(n);
      e.resize(n);
      volume.resize(n);
      fixed_mask.assign(n, 0);
      for (unsigned int j = 0; j <= ny; ++j)
        for (unsigned int i = 0; i <= nx; ++i)
        {
          const unsigned int k = index(i, j);
          T[k]                 = initial_temperature(i * dx, j * dy);
          e[k]                 = h.energy(T[k]);
          volume[k]            = (i == 0 || i == nx ? 0.5 : 1.0) * dx *
                      (ny == 0 ? 1.0 : (j == 0 || j == ny ? 0.5 : 1.0) * dy);
        }
      // Smallest capacity and largest conductivity: C and kappa are linear in S_l, so their
      // extremes are at S_l = 1 (above 0 C) or at the smallest S_l reached (-150 C stands for
      // it; the solver is meant for T >= -150 C).
      double       C_min = std::min(h.capacity(1.0), h.capacity(-150.0));
      double       k_max = std::max(h.conductivity(1.0), h.conductivity(-150.0));
      const double inv   = 1 / (dx * dx) + (ny > 0 ? 1 / (dy * dy) : 0.0);
      dt_max             = 0.8 * C_min / (2 * k_max * inv);
    }

    unsigned int
    index(const unsigned int i, const unsigned int j) const
    {
      return j * (nx + 1) + i;
    }

    unsigned int
    n_nodes() const
    {
      return (nx + 1) * (ny + 1);
    }

    /// Nodes with x = x0 and y0 <= y <= y1 (a line source on a vertical grid line), or all
    /// nodes of the grid line y = y0 when @p horizontal.
    std::vector<unsigned int>
    nodes_on_line(const double c, const double from, const double to, const bool horizontal) const
    {
      std::vector<unsigned int> result;
      const double              tol = 1e-9 * std::max(Lx, Ly);
      for (unsigned int j = 0; j <= ny; ++j)
        for (unsigned int i = 0; i <= nx; ++i)
        {
          const double x = i * dx, y = j * dy;
          const double a = horizontal ? y : x, b = horizontal ? x : y;
          if (std::abs(a - c) < tol && b >= from - tol && b <= to + tol)
            result.push_back(index(i, j));
        }
      return result;
    }

    void
    add_fixed_temperature(const FixedTemperature &f)
    {
      fixed.push_back(f);
      for (const unsigned int k : f.nodes)
      {
        fixed_mask[k] = 1;
        T[k]          = f.value(time);
        e[k]          = h.energy(T[k]);
      }
    }

    /// Advances to @p t_end with steps of at most dt_max.
    void
    advance_to(const double t_end)
    {
      const unsigned int  n = n_nodes();
      std::vector<double> kappa(n), flow(n);
      while (time < t_end * (1 - 1e-14))
      {
        const double dt = std::min(dt_max, t_end - time);
        for (unsigned int k = 0; k < n; ++k)
          kappa[k] = h.conductivity(T[k]);
        std::fill(flow.begin(), flow.end(), 0.0);
        const double ay = ny > 0 ? dx / dy : 0.0, ax = ny > 0 ? dy / dx : 1.0 / dx;
        for (unsigned int j = 0; j <= ny; ++j)
          for (unsigned int i = 0; i <= nx; ++i)
          {
            const unsigned int k = index(i, j);
            // Faces to the right and above, each counted for both nodes; a face on the boundary
            // of a half control volume is half as long.
            const double wx = ny == 0 ? 1.0 : (j == 0 || j == ny ? 0.5 : 1.0);
            const double wy = (i == 0 || i == nx ? 0.5 : 1.0);
            if (i < nx)
            {
              const unsigned int r = index(i + 1, j);
              const double       q = 0.5 * (kappa[k] + kappa[r]) * (T[r] - T[k]) * ax * wx;
              flow[k] += q;
              flow[r] -= q;
            }
            if (ny > 0 && j < ny)
            {
              const unsigned int u = index(i, j + 1);
              const double       q = 0.5 * (kappa[k] + kappa[u]) * (T[u] - T[k]) * ay * wy;
              flow[k] += q;
              flow[u] -= q;
            }
          }
        for (unsigned int k = 0; k < n; ++k)
          if (!fixed_mask[k])
          {
            e[k] += dt * flow[k] / volume[k];
            T[k] = h.temperature(e[k], T[k]);
          }
        time += dt;
        for (const auto &f : fixed)
          for (const unsigned int k : f.nodes)
          {
            T[k] = f.value(time);
            e[k] = h.energy(T[k]);
          }
      }
    }

    /// Bilinear interpolation of the nodal temperatures at (x, y).
    double
    temperature_at(const double x, const double y = 0) const
    {
      return interpolate(T, x, y);
    }

    /// Bilinear interpolation of the nodal liquid saturations at (x, y).
    double
    saturation_at(const double x, const double y = 0) const
    {
      std::vector<double> S(T.size());
      for (unsigned int k = 0; k < T.size(); ++k)
        S[k] = h.saturation(T[k]);
      return interpolate(S, x, y);
    }

    /**
     * The freezing front along the grid line through (., y) (1D: the only line), searched from
     * x = Lx towards x = 0: the first place where S_l, interpolated linearly between nodes,
     * crosses @p level; NaN if S_l does not cross it.
     */
    double
    front(const double level, const double y = 0) const
    {
      const unsigned int j       = ny == 0 ? 0 : static_cast<unsigned int>(std::lround(y / dy));
      double             x_found = std::numeric_limits<double>::quiet_NaN();
      // Scan from the cold end (x = Lx) towards x = 0 along the line.
      for (unsigned int i = nx; i > 0; --i)
      {
        const double S1 = h.saturation(T[index(i, j)]), S0 = h.saturation(T[index(i - 1, j)]);
        if ((S1 - level) * (S0 - level) <= 0 && S1 != S0)
        {
          x_found = i * dx + (level - S1) / (S0 - S1) * (-dx);
          break;
        }
      }
      return x_found;
    }

    double
    current_time() const
    {
      return time;
    }

    double
    step_size() const
    {
      return dt_max;
    }

    /// sum_k V_k e_k (J per unit area in 1D, per unit depth in 2D).
    double
    total_energy() const
    {
      double E = 0;
      for (unsigned int k = 0; k < e.size(); ++k)
        E += volume[k] * e[k];
      return E;
    }

    const Enthalpy &
    enthalpy() const
    {
      return h;
    }

  private:
    double
    interpolate(const std::vector<double> &v, const double x, const double y) const
    {
      const double       sx = std::clamp(x / dx, 0.0, double(nx));
      const unsigned int i  = std::min<unsigned int>(nx - 1, static_cast<unsigned int>(sx));
      const double       fx = sx - i;
      if (ny == 0)
        return (1 - fx) * v[index(i, 0)] + fx * v[index(i + 1, 0)];
      const double       sy = std::clamp(y / dy, 0.0, double(ny));
      const unsigned int j  = std::min<unsigned int>(ny - 1, static_cast<unsigned int>(sy));
      const double       fy = sy - j;
      return (1 - fx) * (1 - fy) * v[index(i, j)] + fx * (1 - fy) * v[index(i + 1, j)] +
             (1 - fx) * fy * v[index(i, j + 1)] + fx * fy * v[index(i + 1, j + 1)];
    }

    Enthalpy                      h;
    unsigned int                  nx, ny;
    double                        dx, dy, Lx, Ly;
    double                        time = 0, dt_max = 0;
    std::vector<double>           T, e, volume;
    std::vector<char>             fixed_mask;
    std::vector<FixedTemperature> fixed;
  };


  /**
   * The Neumann solution of the two-phase Stefan problem: a half-space z > 0 of liquid at T_i >
   * 0, its surface held at T_s < 0 from t = 0; the front z = X(t) = 2 Lambda sqrt(alpha_f t) at
   * 0 C, frozen properties (kappa_f, C_f) above, unfrozen (kappa_u, C_u) below, latent heat
   * L_v = rho_c L phi per volume.
   */
  struct NeumannStefan
  {
    double kappa_f, C_f, kappa_u, C_u, L_v, T_s, T_i;
    double Lambda = 0;

    NeumannStefan(const Material &m, const double T_s, const double T_i)
        : T_s(T_s)
        , T_i(T_i)
    {
      const double phi = m.porosity;
      kappa_f          = (1 - phi) * m.kappa_s + phi * m.kappa_c;
      kappa_u          = (1 - phi) * m.kappa_s + phi * m.kappa_l;
      C_f              = (1 - phi) * m.rho_s * m.c_s + phi * m.rho_c * m.c_c;
      C_u              = (1 - phi) * m.rho_s * m.c_s + phi * m.rho_l * m.c_l;
      L_v              = m.rho_c * m.latent_heat * phi;
      // Bisection on the Stefan condition, which decreases in Lambda.
      double lo = 1e-12, hi = 10;
      for (unsigned int it = 0; it < 200; ++it)
      {
        const double mid              = 0.5 * (lo + hi);
        (residual(mid) > 0 ? lo : hi) = mid;
      }
      Lambda = 0.5 * (lo + hi);
    }

    double
    alpha_f() const
    {
      return kappa_f / C_f;
    }

    double
    alpha_u() const
    {
      return kappa_u / C_u;
    }

    /// Stefan condition times sqrt(t): conduction into the front minus the latent heat it frees.
    double
    residual(const double L) const
    {
      const double af = alpha_f(), au = alpha_u(), r = std::sqrt(af / au);
      const double in_frozen =
          kappa_f * (0 - T_s) * std::exp(-L * L) / (std::erf(L) * std::sqrt(M_PI * af));
      const double in_liquid = kappa_u * (T_i - 0) * std::exp(-L * L * af / au) /
                               (std::erfc(L * r) * std::sqrt(M_PI * au));
      return in_frozen - in_liquid - L_v * L * std::sqrt(af);
    }

    double
    front(const double t) const
    {
      return 2 * Lambda * std::sqrt(alpha_f() * t);
    }

    /// T at depth z and time t > 0.
    double
    temperature(const double z, const double t) const
    {
      const double X = front(t);
      if (z <= X)
        return T_s + (0 - T_s) * std::erf(z / (2 * std::sqrt(alpha_f() * t))) / std::erf(Lambda);
      const double r = std::sqrt(alpha_f() / alpha_u());
      return T_i -
             (T_i - 0) * std::erfc(z / (2 * std::sqrt(alpha_u() * t))) / std::erfc(Lambda * r);
    }
  };
} // namespace frost_reference
