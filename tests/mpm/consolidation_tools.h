// Shared by the consolidation tests: the analytical solution of the 1D non-isothermal
// consolidation (paper Eqs. 58-60, doc/paper_notes.md), a parameter file of the column, and readers
// of Frost's CSV files.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <frost_tests.h>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace consolidation
{
  // Table 2 as printed, lambda = 4.41 MPa, G = 9.56 MPa, h = 1 m (doc/paper_notes.md).
  constexpr double h = 1, phi = 0.1647, rho_s = 2650, rho_l = 1000, c_s = 4200, c_l = 800;
  constexpr double kappa_s = 2.4e6, kappa_l = 0.6e6, beta_s = 1.5e-5, beta_l = 2.1e-4;
  constexpr double lambda = 4.41e6, G = 9.56e6, k_a = 1e-3, g = 9.81, K_l = 2.2e9;
  constexpr double M = lambda + 2 * G;

  struct Solution
  {
    double T = 0, p = 0, u = 0; ///< temperature, excess pore pressure, displacement (up +)
  };

  /// T and p at @p depth below the top and the displacement there, for load q_s and heating T_s.
  inline Solution
  solution(const double q_s, const double T_s, const double t, const double depth)
  {
    const double n_s = 1 - phi, n_l = phi;
    const double C_m   = n_s * rho_s * c_s + n_l * rho_l * c_l;
    const double kappa = (n_s * kappa_s + n_l * kappa_l) / C_m, c = k_a * M / (rho_l * g);
    const double beta = beta_s * (3 * lambda + 2 * G);
    const double b    = beta - (n_s * beta_s + n_l * beta_l) * M;
    const double A    = b * T_s / (1 - c / kappa);
    Solution     s;
    double       sum_T = 0, int_T = 0, int_p = 0, u_s = 0;
    for (int n = 0; n < 4000; ++n)
    {
      const double xi = (2 * n + 1) * M_PI / (2 * h);
      const double ek = std::exp(-xi * xi * kappa * t), ec = std::exp(-xi * xi * c * t);
      const double w = 2 / (xi * h);
      sum_T += w * std::sin(xi * depth) * ek;
      s.p += w * std::sin(xi * depth) * (A * ek + (q_s - A) * ec);
      int_T += w * (1 - std::cos(xi * depth)) / xi * ek;
      int_p += w * (1 - std::cos(xi * depth)) / xi * (A * ek + (q_s - A) * ec);
      u_s += 2 / (xi * xi * h * h) * ((A - beta * T_s) * ek + (q_s - A) * ec);
    }
    s.T = T_s * (1 - sum_T);
    u_s = h / M * (beta * T_s - q_s + u_s);
    s.u = u_s - (int_p + beta * T_s * (depth - int_T) - q_s * depth) / M;
    return s;
  }

  /// A CSV file with a header line, by column: every cell as a number (NaN if it is not one, as
  /// the stage names of the RVE laboratory's rve_test.csv) and as text.
  struct Table
  {
    std::map<std::string, std::vector<double>>      number;
    std::map<std::string, std::vector<std::string>> text;

    std::vector<double> &
    operator[](const std::string &name)
    {
      return number[name];
    }
  };

  inline Table
  read_table(const std::string &file)
  {
    Table                    columns;
    std::ifstream            in(file);
    std::string              line, cell;
    std::vector<std::string> names;
    std::getline(in, line);
    for (std::istringstream s(line); std::getline(s, cell, ',');)
      names.push_back(cell);
    while (std::getline(in, line))
    {
      std::istringstream s(line);
      for (const auto &name : names)
      {
        std::getline(s, cell, ',');
        char        *end   = nullptr;
        const double value = std::strtod(cell.c_str(), &end);
        columns.number[name].push_back(end != cell.c_str() ? value : std::nan(""));
        columns.text[name].push_back(cell);
      }
    }
    return columns;
  }

  /// The numeric columns of a CSV file with a header line, by column name.
  inline std::map<std::string, std::vector<double>>
  read_csv(const std::string &file)
  {
    return read_table(file).number;
  }

  /// The grain mass at the start and at the end that frost's final report prints (0 and -1 if
  /// the report is missing).
  inline std::pair<double, double>
  grain_masses(const std::string &log)
  {
    double     start = 0, end = -1;
    const auto at = log.find("Grain mass: ");
    if (at != std::string::npos)
      std::sscanf(log.c_str() + at, "Grain mass: %lf kg at the start, %lf", &start, &end);
    return {start, end};
  }

  /// The value of @p field in the row of @p csv whose time is nearest to @p t.
  inline double
  value_at(const std::map<std::string, std::vector<double>> &csv,
           const std::string                                &field,
           const double                                      t)
  {
    const auto &time = csv.at("time");
    std::size_t best = 0;
    for (std::size_t k = 0; k < time.size(); ++k)
      if (std::abs(time[k] - t) < std::abs(time[best] - t))
        best = k;
    return csv.at(field)[best];
  }

  /**
   * The column of Sec. 6.1 as a parameter file, starting at t = 0 from the steady state of the
   * 100 kPa surcharge (initial effective stress), then loaded by q_s and heated to T_s.
   */
  inline std::string
  column(const std::string &directory,
         const double       q_s,
         const double       T_s,
         const double       end_time,
         const double       dt,
         const std::string &snapshots,
         const std::string &extra        = "",
         const double       conductivity = k_a)
  {
    std::ostringstream s;
    s.precision(17);
    s << "set Scene = mpm\n"
      << "subsection Simulation control\n  set End time = " << end_time
      << "\n  set Time step = " << dt << "\nend\n"
      << "subsection Grid\n  set Upper corner = 0.02, 1\n  set Cells = 1, 50\nend\n"
      << "subsection Material points\n  set Initial effective stress = " << -100e3 * lambda / M
      << ", -100e3, 0\nend\n"
      << "subsection Material\n  set Phase change = false\n  set Hydraulic conductivity = "
      << conductivity << "\n  set Grain conductivity = 2.4e6\n  set Water conductivity = 0.6e6\n"
      << "  set Ice conductivity = 2.2e6\nend\n"
      << "subsection Mechanics\n  set Enabled = true\n"
      << "  set Solid velocity = bottom: x = 0, y = 0; left: x = 0; right: x = 0\n"
      << "  set Traction = top: 0, " << -100e3 - q_s << "\nend\n"
      << "subsection Hydraulics\n  set Enabled = true\n  set Pore pressure = top: 0\n"
      << "  set Liquid velocity = bottom: x = 0, y = 0; left: x = 0; right: x = 0\nend\n"
      << "subsection Heat transfer\n  set Enabled = " << (T_s != 0 ? "true" : "false")
      << "\n  set Fixed temperature = top: " << T_s << "\nend\n"
      << "subsection Output\n  set Directory = " << directory
      << "\n  set Overwrite = true\n  set Progress = false\n  set Timer summary = false\n"
      << "  set Probes = z04 = 0.01, 0.6; z10 = 0.01, 0; top = 0.01, 1\n"
      << "  set Snapshot times = " << snapshots << "\nend\n"
      << extra;
    return s.str();
  }
  /// Largest |p| of the analytical solution of case 2 over depth and 0 < t <= 1 s.
  inline double
  peak_pressure(const double q_s, const double T_s)
  {
    double peak = 0;
    for (double t = 0.0025; t <= 1; t += 0.0025)
      for (double d = 0; d <= h; d += 0.01)
        peak = std::max(peak, std::abs(solution(q_s, T_s, t, d).p));
    return peak;
  }

  /**
   * The checks of a run of case @p number (load q_s, heating T_s) against Eqs. 58-60, from its
   * final report @p log and the snapshots DIRECTORY/particles_t=0.032.csv and =0.1.csv: grains
   * conserved to 1e-12, pore pressure within 2% of the load scale (q_s; for case 2 the peak
   * pressure), temperature within 0.5% of T_s, the top row's displacement within 2% (case 3,
   * whose displacement passes through zero: within 2% of q_s h / M).
   */
  inline void
  check_case(const std::string &label,
             const std::string &directory,
             const int          number,
             const double       q_s,
             const double       T_s,
             const std::string &log)
  {
    const auto [grain_0, grain_1] = grain_masses(log);
    frost_tests::check(std::abs(grain_1 - grain_0) <= 1e-12 * grain_0,
                       label + ": grain mass conserved to 1e-12");

    const double scale = q_s > 0 ? q_s : peak_pressure(q_s, T_s);
    for (const double t : {0.032, 0.1})
    {
      char name[64];
      std::snprintf(name, sizeof(name), "%s/particles_t=%g.csv", directory.c_str(), t);
      auto         d   = read_csv(name);
      double       e_p = 0, e_T = 0, y_top = -1, u_top = 0;
      unsigned int n_top = 0;
      for (std::size_t k = 0; k < d["y"].size(); ++k)
        y_top = std::max(y_top, d["y"][k] - d["uy"][k]);
      for (std::size_t k = 0; k < d["y"].size(); ++k)
      {
        const double y0    = d["y"][k] - d["uy"][k];
        const auto   exact = solution(q_s, T_s, t, h - y0);
        e_p                = std::max(e_p, std::abs(d["p"][k] - exact.p));
        e_T                = std::max(e_T, std::abs(d["T"][k] - exact.T));
        if (y0 > y_top - 1e-9)
        {
          u_top += d["uy"][k];
          ++n_top;
        }
      }
      if (n_top == 0)
      {
        frost_tests::check(false, label + ": snapshot " + name);
        continue;
      }
      u_top /= n_top;
      const double      u_exact = solution(q_s, T_s, t, h - y_top).u;
      const std::string at_t    = label + ", t = " + frost_tests::sig(t, 2);
      frost_tests::check(e_p <= 0.02 * scale,
                         at_t + ": pore pressure error below 2% of the load scale");
      if (T_s > 0)
        frost_tests::check(e_T <= 0.005 * T_s, at_t + ": temperature error below 0.5% of T_s");
      if (number != 3)
        frost_tests::check_close(at_t + ": displacement of the top points", u_top, u_exact, 0.02);
      else
        frost_tests::check(std::abs(u_top - u_exact) <= 0.02 * q_s * h / M,
                           at_t + ": displacement of the top points within 2% of q_s h / M");
    }
  }
} // namespace consolidation
