#include <frost/dem/state_columns.h>
#include <frost/dem/state_file.h>

#include <array>
#include <cstdint>
#include <utility>

namespace frost
{
  namespace dem
  {
    namespace
    {
      /// The 2x2 matrices of a state, with their names.
      const std::array<std::pair<const char *, Mat2 RveState::*>, 5> matrix_fields = {
          {{"cell", &RveState::cell},
           {"reference_cell", &RveState::reference_cell},
           {"previous_velocity_gradient", &RveState::previous_velocity_gradient},
           {"list_cell", &RveState::list_cell},
           {"stress", &RveState::stress}}};

      /// The scalars of a state, with their names.
      const std::array<std::pair<const char *, double RveState::*>, 8> scalar_fields = {
          {{"initial_porosity", &RveState::initial_porosity},
           {"ice_saturation", &RveState::ice_saturation},
           {"time_step", &RveState::time_step},
           {"time_step_radius", &RveState::time_step_radius},
           {"list_skin", &RveState::list_skin},
           {"sum_contact_force", &RveState::sum_contact_force},
           {"sum_net_force", &RveState::sum_net_force},
           {"max_overlap", &RveState::max_overlap}}};

      const std::array<std::pair<const char *, std::uint32_t RveState::*>, 3> count_fields = {
          {{"n_contacts", &RveState::n_contacts},
           {"n_bonds", &RveState::n_bonds},
           {"forces_current", &RveState::forces_current}}};

      const std::array<std::pair<const char *, std::vector<double> RveState::*>, 3> list_fields = {
          {{"list_sx", &RveState::list_sx},
           {"list_sy", &RveState::list_sy},
           {"list_r", &RveState::list_r}}};
    } // namespace


    void
    write_state_columns(ColumnWriter                        &out,
                        const std::string                   &prefix,
                        const std::vector<const RveState *> &states)
    {
      const std::size_t n = states.size();
      {
        std::vector<std::uint64_t> counts(3 * n);
        for (std::size_t k = 0; k < n; ++k)
        {
          counts[3 * k]     = states[k]->grains.size();
          counts[3 * k + 1] = states[k]->pairs.size();
          counts[3 * k + 2] = states[k]->list_sx.size();
        }
        // Per RVE: grains, contact pairs, grains of the Verlet list (0 without a list).
        out.write(prefix + "sizes", counts, 3);
      }
      {
        std::vector<double> values(18 * n);
        for (std::size_t k = 0; k < n; ++k)
        {
          ContactParameters copy = states[k]->parameters;
          const auto        p    = parameter_fields(copy);
          for (unsigned int i = 0; i < 18; ++i)
            values[18 * k + i] = *p[i];
        }
        out.write(prefix + "contact_parameters", values, 18);
      }
      for (const auto &[name, member] : matrix_fields)
      {
        std::vector<double> values(4 * n);
        for (std::size_t k = 0; k < n; ++k)
        {
          const Mat2 &m     = states[k]->*member;
          values[4 * k]     = m.xx;
          values[4 * k + 1] = m.xy;
          values[4 * k + 2] = m.yx;
          values[4 * k + 3] = m.yy;
        }
        out.write(prefix + name, values, 4);
      }
      for (const auto &[name, member] : scalar_fields)
      {
        std::vector<double> values(n);
        for (std::size_t k = 0; k < n; ++k)
          values[k] = states[k]->*member;
        out.write(prefix + name, values);
      }
      {
        // n_steps and the bond counters (formed, broken in tension, in shear, melted).
        std::vector<std::uint64_t> values(5 * n);
        for (std::size_t k = 0; k < n; ++k)
        {
          const auto &s     = *states[k];
          values[5 * k]     = s.n_steps;
          values[5 * k + 1] = s.bonds.formed;
          values[5 * k + 2] = s.bonds.broken_tension;
          values[5 * k + 3] = s.bonds.broken_shear;
          values[5 * k + 4] = s.bonds.melted;
        }
        out.write(prefix + "steps_and_bond_events", values, 5);
      }
      for (const auto &[name, member] : count_fields)
      {
        std::vector<std::uint32_t> values(n);
        for (std::size_t k = 0; k < n; ++k)
          values[k] = states[k]->*member;
        out.write(prefix + name, values);
      }

      std::size_t n_grains = 0, n_pairs = 0, n_listed = 0;
      for (const auto *s : states)
      {
        n_grains += s->grains.size();
        n_pairs += s->pairs.size();
        n_listed += s->list_sx.size();
      }
      auto concatenate = [&](auto get, const std::size_t total, const std::string &name)
      {
        std::vector<double> values;
        values.reserve(total);
        for (const auto *s : states)
        {
          const std::vector<double> &v = get(*s);
          values.insert(values.end(), v.begin(), v.end());
        }
        out.write(name, values);
      };
      for (const auto &field : grain_fields)
      {
        concatenate([&](const RveState &s) -> const std::vector<double> &
                    { return s.grains.*field.member; },
                    n_grains,
                    prefix + "grains/" + field.name);
        out.unit(prefix + "grains/" + field.name, field.unit);
      }
      // The member is copied out of the structured binding: C++17 lambdas cannot capture one.
      for (const auto &[name, member] : list_fields)
      {
        const auto list = member;
        concatenate([&](const RveState &s) -> const std::vector<double> & { return s.*list; },
                    n_listed,
                    prefix + "grains/" + name);
      }

      // The contact pairs, field by field.
      {
        std::vector<std::uint32_t> values(3 * n_pairs);
        std::size_t                at = 0;
        for (const auto *s : states)
          for (const Pair &p : s->pairs)
          {
            values[at++] = p.i;
            values[at++] = p.j;
            values[at++] = p.flags;
          }
        out.write(prefix + "pairs/grains_and_flags", values, 3);
      }
      {
        std::vector<std::int32_t> values(2 * n_pairs);
        std::size_t               at = 0;
        for (const auto *s : states)
          for (const Pair &p : s->pairs)
          {
            values[at++] = p.image_x;
            values[at++] = p.image_y;
          }
        out.write(prefix + "pairs/image", values, 2);
      }
      for (const auto &[name, member] : std::array<std::pair<const char *, double Pair::*>, 2>{
               {{"ft", &Pair::ft}, {"gap0", &Pair::gap0}}})
      {
        std::vector<double> values;
        values.reserve(n_pairs);
        for (const auto *s : states)
          for (const Pair &p : s->pairs)
            values.push_back(p.*member);
        out.write(prefix + "pairs/" + name, values);
      }
      out.unit(prefix + "pairs/ft", "N");
      out.unit(prefix + "pairs/gap0", "m");
    }


    std::vector<RveState>
    read_state_columns(ColumnReader &in, const std::string &prefix, const std::string &source)
    {
      auto fail = [&](const std::string &why)
      { throw StateFileError("the RVE states in '" + source + "' cannot be read: " + why + "."); };
      const auto            sizes = in.read<std::uint64_t>(prefix + "sizes", 3);
      const std::size_t     n     = sizes.size() / 3;
      std::vector<RveState> states(n);
      std::size_t           n_grains = 0, n_pairs = 0, n_listed = 0;
      for (std::size_t k = 0; k < n; ++k)
      {
        if (sizes[3 * k + 2] != 0 && sizes[3 * k + 2] != sizes[3 * k])
          fail("an RVE's Verlet list has another number of grains than the RVE");
        n_grains += sizes[3 * k];
        n_pairs += sizes[3 * k + 1];
        n_listed += sizes[3 * k + 2];
      }
      auto check_rows = [&](const std::string &name, const std::size_t expected)
      {
        if (in.rows(name) != expected)
          fail("column '" + name + "' has " + std::to_string(in.rows(name)) + " rows, " +
               std::to_string(expected) + " were expected");
      };
      {
        check_rows(prefix + "contact_parameters", n);
        const auto values = in.read<double>(prefix + "contact_parameters", 18);
        for (std::size_t k = 0; k < n; ++k)
        {
          const auto p = parameter_fields(states[k].parameters);
          for (unsigned int i = 0; i < 18; ++i)
            *p[i] = values[18 * k + i];
        }
      }
      for (const auto &[name, member] : matrix_fields)
      {
        check_rows(prefix + name, n);
        const auto values = in.read<double>(prefix + name, 4);
        for (std::size_t k = 0; k < n; ++k)
          states[k].*
              member = {values[4 * k], values[4 * k + 1], values[4 * k + 2], values[4 * k + 3]};
      }
      for (const auto &[name, member] : scalar_fields)
      {
        check_rows(prefix + name, n);
        const auto values = in.read<double>(prefix + name);
        for (std::size_t k = 0; k < n; ++k)
          states[k].*member = values[k];
      }
      {
        check_rows(prefix + "steps_and_bond_events", n);
        const auto values = in.read<std::uint64_t>(prefix + "steps_and_bond_events", 5);
        for (std::size_t k = 0; k < n; ++k)
        {
          auto &s                = states[k];
          s.n_steps              = values[5 * k];
          s.bonds.formed         = values[5 * k + 1];
          s.bonds.broken_tension = values[5 * k + 2];
          s.bonds.broken_shear   = values[5 * k + 3];
          s.bonds.melted         = values[5 * k + 4];
        }
      }
      for (const auto &[name, member] : count_fields)
      {
        check_rows(prefix + name, n);
        const auto values = in.read<std::uint32_t>(prefix + name);
        for (std::size_t k = 0; k < n; ++k)
          states[k].*member = values[k];
      }
      auto split =
          [&](const std::string &name, const std::size_t total, const unsigned int which, auto get)
      {
        check_rows(name, total);
        const auto  values = in.read<double>(name);
        std::size_t at     = 0;
        for (std::size_t k = 0; k < n; ++k)
        {
          std::vector<double> &v = get(states[k]);
          v.assign(values.begin() + at, values.begin() + at + sizes[3 * k + which]);
          at += sizes[3 * k + which];
        }
      };
      for (const auto &field : grain_fields)
        split(prefix + "grains/" + field.name,
              n_grains,
              0,
              [&](RveState &s) -> std::vector<double> & { return s.grains.*field.member; });
      for (const auto &[name, member] : list_fields)
      {
        const auto list = member; // a structured binding cannot be captured in C++17
        split(prefix + "grains/" + name,
              n_listed,
              2,
              [&](RveState &s) -> std::vector<double> & { return s.*list; });
      }

      for (std::size_t k = 0; k < n; ++k)
        states[k].pairs.resize(sizes[3 * k + 1]);
      auto each_pair = [&](auto f)
      {
        std::size_t at = 0;
        for (auto &s : states)
          for (Pair &p : s.pairs)
            f(p, at++);
      };
      {
        check_rows(prefix + "pairs/grains_and_flags", n_pairs);
        const auto values = in.read<std::uint32_t>(prefix + "pairs/grains_and_flags", 3);
        each_pair(
            [&](Pair &p, const std::size_t at)
            {
              p.i     = values[3 * at];
              p.j     = values[3 * at + 1];
              p.flags = values[3 * at + 2];
            });
      }
      {
        check_rows(prefix + "pairs/image", n_pairs);
        const auto values = in.read<std::int32_t>(prefix + "pairs/image", 2);
        each_pair(
            [&](Pair &p, const std::size_t at)
            {
              if (!valid_pair_image(values[2 * at]) || !valid_pair_image(values[2 * at + 1]))
                fail("a contact's periodic image is outside [-32768, 32767]");
              p.image_x = static_cast<std::int16_t>(values[2 * at]);
              p.image_y = static_cast<std::int16_t>(values[2 * at + 1]);
            });
      }
      for (const auto &[name, member] : std::array<std::pair<const char *, double Pair::*>, 2>{
               {{"ft", &Pair::ft}, {"gap0", &Pair::gap0}}})
      {
        check_rows(prefix + "pairs/" + name, n_pairs);
        const auto values = in.read<double>(prefix + "pairs/" + name);
        const auto field  = member; // a structured binding cannot be captured in C++17
        each_pair([&](Pair &p, const std::size_t at) { p.*field = values[at]; });
      }
      for (const auto &s : states)
      {
        const std::string defect = state_defect(s);
        if (!defect.empty())
          fail(defect);
      }
      return states;
    }
  } // namespace dem
} // namespace frost
