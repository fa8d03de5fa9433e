// Shared by the consolidation tests: the analytical solution of the 1D non-isothermal
// consolidation (paper Eqs. 58-60, doc/paper_notes.md), a parameter file of the column, and readers
// of Frost's CSV files.
#pragma once

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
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

  /// Rows of a CSV file with a header line, by column name.
  inline std::map<std::string, std::vector<double>>
  read_csv(const std::string &file)
  {
    std::map<std::string, std::vector<double>> columns;
    std::ifstream                              in(file);
    std::string                                line, cell;
    std::vector<std::string>                   names;
    std::getline(in, line);
    for (std::istringstream s(line); std::getline(s, cell, ',');)
      names.push_back(cell);
    while (std::getline(in, line))
    {
      std::istringstream s(line);
      for (const auto &name : names)
      {
        std::getline(s, cell, ',');
        columns[name].push_back(std::stod(cell));
      }
    }
    return columns;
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
} // namespace consolidation
