#include <frost/dem/fabric.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace frost
{
  namespace dem
  {
    std::vector<ContactRecord>
    contact_records(const RveState &state, const ContactLaw &law)
    {
      std::vector<ContactRecord> records;
      const Grains              &g = state.grains;
      for (const Pair &p : state.pairs)
      {
        const Vec2   xi      = state.cell * Vec2{g.sx[p.i], g.sy[p.i]};
        const Vec2   xj      = state.cell * Vec2{g.sx[p.j] + p.image_x, g.sy[p.j] + p.image_y};
        const Vec2   d       = xj - xi;
        const double R       = g.r[p.i] + g.r[p.j];
        const bool   bonded  = p.flags & pair_bonded;
        const double overlap = R - norm(d) + (bonded ? p.gap0 : 0.0);
        if (!bonded && overlap <= 0)
          continue;
        const double kn = law.youngs_modulus * 2 * g.r[p.i] * g.r[p.j] / R;
        records.push_back({p.i, p.j, xi, xj, kn * overlap, p.ft, bonded});
      }
      return records;
    }


    Fabric
    contact_fabric(const RveState &state, const unsigned int n_bins)
    {
      Fabric f;
      f.histogram.assign(n_bins, 0.0);
      const Grains &g = state.grains;
      for (const Pair &p : state.pairs)
      {
        const Vec2 d =
            state.cell * Vec2{g.sx[p.j] - g.sx[p.i] + p.image_x, g.sy[p.j] - g.sy[p.i] + p.image_y};
        const double dist   = norm(d);
        const bool   bonded = p.flags & pair_bonded;
        if (!bonded && dist >= g.r[p.i] + g.r[p.j])
          continue;
        const Vec2 n = (1.0 / dist) * d;
        f.tensor.xx += n.x * n.x;
        f.tensor.xy += n.x * n.y;
        f.tensor.yy += n.y * n.y;
        double theta = std::atan2(n.y, n.x);
        if (theta < 0)
          theta += M_PI;
        const unsigned int bin = std::min<unsigned int>(n_bins - 1, theta / M_PI * n_bins);
        f.histogram[bin] += 1;
        ++f.n_contacts;
      }
      if (f.n_contacts == 0)
        return f;
      f.tensor    = (1.0 / f.n_contacts) * f.tensor;
      f.tensor.yx = f.tensor.xy;
      for (double &h : f.histogram)
        h /= f.n_contacts;
      const double c = 2 * (f.tensor.xx - f.tensor.yy), s = 4 * f.tensor.xy;
      f.anisotropy          = std::hypot(c, s);
      f.principal_direction = 0.5 * std::atan2(s, c);
      return f;
    }


    void
    write_snapshot(const RveState &state, const ContactLaw &law, const std::string &prefix)
    {
      auto open = [](const std::string &name)
      {
        std::ofstream out(name);
        if (!out)
          throw std::runtime_error("cannot write '" + name + "'");
        out << std::setprecision(10);
        return out;
      };
      const Grains &g = state.grains;
      {
        std::ofstream out = open(prefix + "_grains.csv");
        out << "id,x,y,r0,r\n";
        for (std::size_t k = 0; k < g.size(); ++k)
        {
          const Vec2 x =
              state.cell * Vec2{g.sx[k] - std::floor(g.sx[k]), g.sy[k] - std::floor(g.sy[k])};
          out << k << ',' << x.x << ',' << x.y << ',' << g.r0[k] << ',' << g.r[k] << '\n';
        }
      }
      {
        std::ofstream out = open(prefix + "_contacts.csv");
        out << "i,j,xi,yi,xj,yj,fn,ft,bonded\n";
        for (const ContactRecord &c : contact_records(state, law))
        {
          // Shift the pair so that grain i lies in the cell, as in the grains file.
          const Vec2 fi{g.sx[c.i], g.sy[c.i]};
          const Vec2 shift = state.cell * Vec2{std::floor(fi.x), std::floor(fi.y)};
          const Vec2 xi = c.xi - shift, xj = c.xj - shift;
          out << c.i << ',' << c.j << ',' << xi.x << ',' << xi.y << ',' << xj.x << ',' << xj.y
              << ',' << c.normal_force << ',' << c.tangential_force << ',' << int(c.bonded) << '\n';
        }
      }
      {
        std::ofstream out = open(prefix + "_cell.csv");
        out << "ax,ay,bx,by\n"
            << state.cell.xx << ',' << state.cell.yx << ',' << state.cell.xy << ',' << state.cell.yy
            << '\n';
      }
    }
  } // namespace dem
} // namespace frost
