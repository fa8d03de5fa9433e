// Edges of the stability envelope (doc/extremes.md), each just inside and just outside:
//   - the explicit heat step: at 0.999 of the printed critical step the run goes to its end with
//     every temperature between the initial and the boundary value (the maximum principle); at
//     1.001 it is refused before anything is written;
//   - points leaving the grid: a column lifted by 0.05 m into 0.1 m of room runs; lifted by
//     0.15 m it stops with one message naming the first point that left (exit 4), where the
//     points used to vanish with their mass;
//   - the sealed box frozen over 0.01 s and in one step (no flow, the skeleton held, no thermal
//     expansion): its pore pressure against the closed forms of the mass balance, p = -K_l zeta
//     ln S_l(T) when it freezes over many steps, K_l zeta (1 - S_l) / S_l (the H2O mass of the
//     linearised storage kept) when it freezes in one;
//   - a packing file whose grains overlap heavily (100 grains, radii scaled by 1.3: porosity
//     -0.39): the RVE laboratory refuses it with one message before anything is written (it ran
//     to a mean stress of -4e11 Pa and a negative modulus without a word); scaled by 1.05 it
//     runs.
#include <frost/dem/state_file.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace
{
  namespace fs = std::filesystem;

  const std::string frost_bin = FROST_EXECUTABLE;

  /// A column of 0.1 m cells, soil below y = 2, room above; heat, Darcy flow and mechanics.
  std::string
  column(const std::string &extra)
  {
    return "set Scene = mpm\n"
           "subsection Simulation control\n  set End time = 0.02\n  set Time step = 1e-4\nend\n"
           "subsection Grid\n  set Upper corner = 0.1, 2.1\n  set Cells = 1, 21\nend\n"
           "subsection Material points\n  set Region = y < 2\n  set Initial temperature = 1\n"
           "  set Initial effective stress = -100e3, -100e3, 0\nend\n"
           "subsection Material\n  set Porosity = 0.1633\n"
           "  set Hydraulic conductivity = 3.1536e-3\n  set Grain conductivity = 7.56864e7\n"
           "  set Water conductivity = 1.89216e7\n  set Ice conductivity = 6.93792e7\nend\n"
           "subsection Mechanics\n  set Enabled = true\n"
           "  set Solid velocity = bottom: x = 0, y = 0; left: x = 0; right: x = 0\n"
           "  set Traction = top: 0, -100e3\nend\n"
           "subsection Hydraulics\n  set Enabled = true\n"
           "  set Pore pressure = where(y > 2 - 1e-9): 0\n"
           "  set Liquid velocity = bottom: x = 0, y = 0; left: x = 0; right: x = 0\nend\n"
           "subsection Heat transfer\n  set Enabled = true\n"
           "  set Fixed temperature = where(y > 2 - 1e-9): -5\nend\n"
           "subsection Output\n  set Directory = edges-out\n  set Overwrite = true\n"
           "  set Output interval = 0\n  set Progress = false\n  set Timer summary = false\n"
           "end\n" +
           extra;
  }

  struct Run
  {
    int         status;
    std::string out, err;
  };

  Run
  run(const std::string &text)
  {
    fs::remove_all("edges-out");
    std::ofstream("edges.prm") << text;
    Run r;
    r.status = frost_tests::run_command("{ " + frost_bin + " edges.prm > edges.log 2> edges.err; }")
                   .status;
    r.out = frost_tests::read_file("edges.log");
    r.err = frost_tests::read_file("edges.err");
    return r;
  }

  double
  number_after(const std::string &text, const std::string &pattern)
  {
    std::smatch m;
    if (!std::regex_search(text, m, std::regex(pattern + "([-+0-9.e]+)")))
      return std::nan("");
    return std::stod(m[1]);
  }

  std::size_t
  lines(const std::string &s)
  {
    std::size_t n = 0;
    for (const char c : s)
      n += c == '\n';
    return n;
  }
} // namespace


int
main()
{
  // The heat step's limit, as the scene prints it (heat alone: the p-wave limit is not in play).
  const std::string heat_only = "subsection Mechanics\n  set Enabled = false\nend\n"
                                "subsection Hydraulics\n  set Enabled = false\nend\n";
  const double      limit =
      number_after(run(column(heat_only)).out, "Explicit heat conduction: critical time step ");
  frost_tests::check(limit > 0, "the scene prints its critical heat step");
  for (const double f : {0.999, 1.001})
  {
    char dt[100];
    std::snprintf(dt,
                  sizeof(dt),
                  "subsection Simulation control\n  set Time step = %.17g\n  set End time = "
                  "0.2\nend\n",
                  f * limit);
    const Run   r     = run(column(heat_only + dt));
    const char *label = f < 1 ? "0.999 of the heat limit" : "1.001 of the heat limit";
    if (f < 1)
    {
      const double lo = number_after(r.out, "temperature "),
                   hi = number_after(r.out, "temperature [-+0-9.e]+ to ");
      std::printf("%s: exit %d, temperature %.4g to %.4g C\n", label, r.status, lo, hi);
      frost_tests::check(r.status == 0 && lo >= -5 - 1e-9 && hi <= 1 + 1e-9,
                         std::string(label) + ": runs, temperatures within [-5, 1] C");
    }
    else
    {
      std::printf("%s: exit %d, %s", label, r.status, r.err.c_str());
      frost_tests::check(r.status == 1 && lines(r.err) == 1 && !fs::exists("edges-out"),
                         std::string(label) + ": refused with one message, nothing written");
    }
  }

  // Points leaving the grid: the bottom lifts the column (hydraulics and heat off, no load).
  for (const double lift : {0.05, 0.15})
  {
    char text[400];
    std::snprintf(text,
                  sizeof(text),
                  "subsection Mechanics\n  set Traction =\n  set Solid velocity = bottom: x = 0, "
                  "y = %g * (t < 0.1) / 0.1; left: x = 0; right: x = 0\nend\n"
                  "subsection Hydraulics\n  set Enabled = false\nend\n"
                  "subsection Heat transfer\n  set Enabled = false\nend\n"
                  "subsection Material points\n  set Initial effective stress = 0, 0, 0\nend\n"
                  "subsection Simulation control\n  set End time = 0.15\nend\n",
                  lift);
    const Run r = run(column(text));
    if (lift < 0.1)
    {
      std::printf("lifted by %g m: exit %d\n", lift, r.status);
      frost_tests::check(r.status == 0, "a column lifted by 0.05 m into 0.1 m of room runs");
    }
    else
    {
      std::printf("lifted by %g m: exit %d, %s", lift, r.status, r.err.c_str());
      frost_tests::check(r.status == 4 && lines(r.err) == 1 &&
                             r.err.find("left the grid") != std::string::npos,
                         "lifted by 0.15 m, it stops with one message naming a point");
    }
  }

  // The sealed box: the soil fills the grid, every face held and closed, every node cooled to
  // -5 C over 0.01 s at dt = 1e-5 s, or at once (in the first step of 1e-4 s). Gradually frozen,
  // the pressure meets the closed form of Eq. 17 with constant coefficients, p = -K_l zeta ln S_l,
  // to first order in dt. Frozen in one step, it is the pressure that keeps the H2O mass
  // rho_l (1 + p / K_l) phi S_l + rho_c phi (1 - S_l) of the linearised storage, K_l zeta
  // (1 - S_l) / S_l: at p / K_l of order 1 the two part (5.1 times at -5 C; doc/extremes.md).
  for (const bool one_step : {false, true})
  {
    const std::string name    = one_step ? "in one step" : "over 0.01 s";
    const std::string cooling = one_step ? "-5" : "max(-5, -500 * t)";
    const std::string dt      = one_step ? "1e-4" : "1e-5";
    const std::string sealed =
        "subsection Grid\n  set Upper corner = 0.1, 2\n  set Cells = 1, 20\nend\n"
        "subsection Material points\n  set Region = 1\nend\n"
        "subsection Material\n  set Expansivity factor = 0\nend\n"
        "subsection Mechanics\n  set Traction =\n  set Solid velocity = bottom: x = 0, y = 0; "
        "top: x = 0, y = 0; left: x = 0; right: x = 0\nend\n"
        "subsection Hydraulics\n  set Pore pressure =\n  set Liquid velocity = bottom: x = 0, "
        "y = 0; top: x = 0, y = 0; left: x = 0; right: x = 0\nend\n"
        "subsection Heat transfer\n  set Fixed temperature = where(y < 3): " +
        cooling + "\nend\nsubsection Simulation control\n  set Time step = " + dt + "\nend\n";
    const Run    r = run(column(sealed));
    const double p = number_after(r.out, "\\|p\\| up to ");
    // Eq. 3 at -5 C with the defaults (P0 = 1e5 Pa, lambda = 0.4, rho_c = 917, L = 334e3).
    const double x      = -917.0 * 334e3 / 1e5 * std::log1p(-5 / 273.15);
    const double S      = std::pow(1 + std::pow(x, 1 / (1 - 0.4)), -0.4);
    const double zeta   = 1 - 917.0 / 1000.0;
    const double closed = one_step ? 2.2e9 * zeta * (1 - S) / S : -2.2e9 * zeta * std::log(S);
    std::printf("sealed box frozen %s: S_l(-5 C) = %.6f, |p| = %.5e Pa, closed form %.5e Pa "
                "(ratio %.4f)\n",
                name.c_str(),
                S,
                p,
                closed,
                p / closed);
    frost_tests::check(
        r.status == 0 && std::abs(p / closed - 1) < (one_step ? 1e-3 : 1e-2),
        "the sealed box frozen " + name + ": its pressure within " +
            (one_step ? "0.1% of K_l zeta (1 - S_l) / S_l" : "1% of -K_l zeta ln S_l"));
  }
  // Overlapping packings in the RVE laboratory.
  {
    const std::string lab =
        "set Scene = rve laboratory\nsubsection RVE laboratory\n  set Snapshots = false\n"
        "  set Final strain = 1e-4\nend\nsubsection DEM RVE\n  subsection Packing\n"
        "    set Number of grains = 100\n";
    const std::string output   = "  end\nend\nsubsection Output\n  set Directory = edges-out\n"
                                 "  set Overwrite = true\n  set Progress = false\n"
                                 "  set Timer summary = false\nend\n";
    Run               prepared = run(lab + "    set Save packing to = packing.state\n" + output);
    frost_tests::check(prepared.status == 0, "the laboratory prepares a packing");
    const auto packing = frost::dem::load_state("edges-out/packing.state");
    for (const double factor : {1.05, 1.3})
    {
      auto scaled = packing;
      for (std::size_t k = 0; k < scaled.grains.size(); ++k)
      {
        scaled.grains.r0[k] *= factor;
        scaled.grains.r[k] *= factor;
        scaled.grains.inv_mass[k] /= factor * factor;
        scaled.grains.inv_inertia[k] /= std::pow(factor, 4);
      }
      frost::dem::save_state(scaled, "overlapping.state");
      const Run r = run(lab + "    set Packing file = overlapping.state\n" + output);
      if (factor < 1.1)
      {
        std::printf("radii times %g: exit %d\n", factor, r.status);
        frost_tests::check(r.status == 0, "a packing with radii times 1.05 runs");
      }
      else
      {
        std::printf("radii times %g: exit %d, %s", factor, r.status, r.err.c_str());
        frost_tests::check(r.status == 1 && lines(r.err) == 1 && !fs::exists("edges-out"),
                           "a packing with radii times 1.3 is refused with one message, "
                           "nothing written");
      }
    }
  }
  // Grains of 1 m in the laboratory's freezing stage. The contact stiffness is E r and the
  // thickness fixed, so the packing is 170 times stiffer for its 100 kPa than the calibrated
  // grains of 5 mm: its contacts unload at a strain of 2e-5. It kept no bond when the pressure
  // controller started from the contact law's guess of the modulus (it overshot and opened every
  // contact) and froze in 100 increments (each grew the grains by more than that strain).
  for (const double radius : {0.005, 1.0})
  {
    const Run     r = run("set Scene = rve laboratory\nsubsection RVE laboratory\n"
                          "  set Ice saturation = 0.5\n  set Final strain = 1e-4\n"
                          "  set Snapshots = false\nend\nsubsection DEM RVE\n  subsection Contact\n"
                          "    set Additional frozen modulus = 3e9\n"
                          "    set Normal bond strength = 2e5\n    set Tangential bond strength = 2e5\n"
                          "    set Additional normal bond strength = 50e6\n"
                          "    set Additional tangential bond strength = 50e6\n  end\n"
                          "  subsection Packing\n    set Number of grains = 100\n"
                          "    set Minimum radius = " +
                      frost_tests::sig(0.8 * radius, 3) +
                      "\n    set Maximum radius = " + frost_tests::sig(1.2 * radius, 3) +
                      "\n  end\nend\nsubsection Output\n  set Directory = edges-out\n"
                          "  set Overwrite = true\n  set Progress = false\n"
                          "  set Timer summary = false\nend\n");
    std::ifstream in("edges-out/rve_test.csv");
    std::string   row, frozen;
    while (std::getline(in, row))
      if (row.rfind("frozen,", 0) == 0)
        frozen = row;
    // Columns 16 and 17 of the row: intact bonds and bonds formed.
    std::vector<double> cells;
    std::stringstream   cut(frozen);
    for (std::string cell; std::getline(cut, cell, ',');)
      cells.push_back(std::atof(cell.c_str()));
    const double intact = cells.size() > 16 ? cells[15] : 0,
                 formed = cells.size() > 16 ? cells[16] : 0;
    const bool more     = r.out.find("Freezing in ") != std::string::npos;
    std::printf("radii %g m: exit %d, frozen to S_c = 0.5 with %g of %g bonds intact%s\n",
                radius,
                r.status,
                intact,
                formed,
                more ? ", in more increments than asked for" : "");
    frost_tests::check(r.status == 0 && formed > 100 && intact >= 0.8 * formed,
                       "radii of " + frost_tests::sig(radius, 1) +
                           " m: at least 80% of the bonds formed in freezing are intact");
    frost_tests::check(more == (radius > 0.1),
                       "radii of " + frost_tests::sig(radius, 1) +
                           " m: the freezing increments are raised only for the stiff packing");
  }
  fs::remove_all("edges-out");
  return frost_tests::finish();
}
