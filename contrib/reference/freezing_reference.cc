// Command-line driver of the independent enthalpy reference (freezing_reference.h): a soil column
// or the thermal part of the paper's Sec. 7 scene, printing the freezing front and temperatures.
//
//   freezing_reference column [key=value ...]
//     H=9 cells=450 T0=0 top=-5 sine=0 (top = top * sin(2 pi t) if sine=1) times=0.05,0.2,0.5
//     porosity=0.3 P0=1e5 lambda=0.4 latent=334e3 scale=31536000 (on the conductivities)
//     profile=FILE (depth, T, S_l at the last time)
//   freezing_reference line_source [key=value ...]
//     h=0.1 (cell size) times=0.25,0.5 T0=0, source T = 5 - 5 sin(2 pi t) on x = 0, 3 <= y <= 9
//     (the scene of examples/quickstart and examples/freeze_thaw), porosity=0.1647
//     profile=FILE (x, y, T at the last time)
//
// Every figure it prints is the reference's own; the tests and benchmarks that compare Frost
// with it include freezing_reference.h directly.
#include "freezing_reference.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

namespace
{
  std::vector<double>
  parse_list(const std::string &s)
  {
    std::vector<double> v;
    std::stringstream   in(s);
    std::string         item;
    while (std::getline(in, item, ','))
      v.push_back(std::stod(item));
    return v;
  }
} // namespace

int
main(int argc, char **argv)
{
  if (argc < 2 || (std::string(argv[1]) != "column" && std::string(argv[1]) != "line_source"))
  {
    std::cerr << "usage: freezing_reference column|line_source [key=value ...] (see the source)\n";
    return 2;
  }
  const std::string                  mode = argv[1];
  std::map<std::string, std::string> args;
  for (int i = 2; i < argc; ++i)
  {
    const std::string a  = argv[i];
    const auto        eq = a.find('=');
    if (eq == std::string::npos)
    {
      std::cerr << "freezing_reference: argument '" << a << "' is not key=value\n";
      return 2;
    }
    args[a.substr(0, eq)] = a.substr(eq + 1);
  }
  auto get = [&](const std::string &k, const std::string &d)
  { return args.count(k) ? args[k] : d; };

  frost_reference::Material m;
  const bool                line = mode == "line_source";
  m.porosity                     = std::stod(get("porosity", line ? "0.1647" : "0.3"));
  m.P0                           = std::stod(get("P0", "1e5"));
  m.lambda                       = std::stod(get("lambda", "0.4"));
  m.latent_heat                  = std::stod(get("latent", "334e3"));
  const double scale             = std::stod(get("scale", "31536000"));
  m.kappa_s *= scale;
  m.kappa_l *= scale;
  m.kappa_c *= scale;
  const double T0    = std::stod(get("T0", "0"));
  const auto   times = parse_list(get("times", line ? "0.25,0.5" : "0.05,0.2,0.5"));

  if (!line)
  {
    const double       H     = std::stod(get("H", "9"));
    const unsigned int cells = std::stoul(get("cells", "450"));
    const double       top   = std::stod(get("top", "-5"));
    const bool         sine  = get("sine", "0") == "1";
    // x of the solver is the height y of the column; the top is x = H.
    frost_reference::Solver s(m, H, 0, cells, 0, [&](double, double) { return T0; });
    s.add_fixed_temperature(
        {{cells}, [&](double t) { return sine ? top * std::sin(2 * M_PI * t) : top; }});
    std::printf("# column H = %g m, %u cells, dt = %.3e s, T0 = %g, top %s%g\n",
                H,
                cells,
                s.step_size(),
                T0,
                sine ? "sin: " : "",
                top);
    std::printf("# t (s)   front S_l=1/2 depth (m)   T at depths 0.1 0.5 1 2 (C)\n");
    for (const double t : times)
    {
      s.advance_to(t);
      const double y = s.front(0.5);
      std::printf("%8.4f %10.4f %10.4f %10.4f %10.4f %10.4f\n",
                  t,
                  H - y,
                  s.temperature_at(H - 0.1),
                  s.temperature_at(H - 0.5),
                  s.temperature_at(H - 1),
                  s.temperature_at(H - 2));
    }
    if (args.count("profile"))
    {
      std::ofstream out(args["profile"]);
      out << "depth,T,S_l\n";
      for (unsigned int i = 0; i <= cells; ++i)
      {
        const double y = H * i / cells;
        out << H - y << ',' << s.temperature_at(y) << ',' << s.saturation_at(y) << '\n';
      }
    }
  }
  else
  {
    const double            h  = std::stod(get("h", "0.1"));
    const unsigned int      nx = std::lround(12 / h), ny = std::lround(9 / h);
    frost_reference::Solver s(m, 12, 9, nx, ny, [&](double, double) { return T0; });
    s.add_fixed_temperature(
        {s.nodes_on_line(0, 3, 9, false), [](double t) { return 5 - 5 * std::sin(2 * M_PI * t); }});
    std::printf("# line source, cells %g m, dt = %.3e s\n", h, s.step_size());
    std::printf("# t (s)   front (S_l = 1/2) at y = 6 m (m)   T at (1, 6) (2, 6) (1, 1) (C)\n");
    for (const double t : times)
    {
      s.advance_to(t);
      // The front along y = 6 m from the source outwards: the solver's front() scans from
      // x = Lx, so search the row directly.
      double x_front = std::nan("");
      for (unsigned int i = 0; i < nx; ++i)
      {
        const double S0 = s.saturation_at(i * h, 6), S1 = s.saturation_at((i + 1) * h, 6);
        if ((S0 - 0.5) * (S1 - 0.5) <= 0 && S0 != S1)
        {
          x_front = i * h + (0.5 - S0) / (S1 - S0) * h;
          break;
        }
      }
      std::printf("%8.4f %10.4f %10.4f %10.4f %10.4f\n",
                  t,
                  x_front,
                  s.temperature_at(1, 6),
                  s.temperature_at(2, 6),
                  s.temperature_at(1, 1));
    }
    if (args.count("profile"))
    {
      std::ofstream out(args["profile"]);
      out << "x,y,T\n";
      for (unsigned int j = 0; j <= ny; ++j)
        for (unsigned int i = 0; i <= nx; ++i)
          out << i * h << ',' << j * h << ',' << s.temperature_at(i * h, j * h) << '\n';
    }
  }
  return 0;
}
