#include <frost/dem/state_file.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace frost
{
  namespace dem
  {
    namespace
    {
      constexpr char          magic[8]   = {'F', 'R', 'O', 'S', 'T', 'R', 'V', 'E'};
      constexpr std::uint32_t endian_tag = 0x01020304u;

      std::uint64_t
      fnv1a(const char *data, const std::size_t n)
      {
        std::uint64_t h = 1469598103934665603ull;
        for (std::size_t k = 0; k < n; ++k)
        {
          h ^= static_cast<unsigned char>(data[k]);
          h *= 1099511628211ull;
        }
        return h;
      }

      class Writer
      {
      public:
        template <typename T>
        void
        put(const T &v)
        {
          static_assert(std::is_trivially_copyable_v<T>);
          bytes.append(reinterpret_cast<const char *>(&v), sizeof(T));
        }
        void
        put(const std::vector<double> &v)
        {
          put<std::uint64_t>(v.size());
          bytes.append(reinterpret_cast<const char *>(v.data()), v.size() * sizeof(double));
        }
        std::string bytes;
      };

      class Reader
      {
      public:
        Reader(const std::string &bytes, std::size_t end, const std::string &source)
            : bytes(bytes)
            , end(end)
            , source(source)
        {
        }
        template <typename T>
        T
        get()
        {
          T v;
          need(sizeof(T));
          std::memcpy(&v, bytes.data() + pos, sizeof(T));
          pos += sizeof(T);
          return v;
        }
        void
        get(std::vector<double> &v, const std::uint64_t expected)
        {
          const auto n = get<std::uint64_t>();
          if (n != expected)
            fail("inconsistent array length");
          need(n * sizeof(double));
          v.resize(n);
          std::memcpy(v.data(), bytes.data() + pos, n * sizeof(double));
          pos += n * sizeof(double);
        }
        void
        need(std::size_t n)
        {
          if (pos + n > end)
            fail("truncated");
        }
        [[noreturn]] void
        fail(const std::string &why)
        {
          throw StateFileError("RVE state file '" + source + "' cannot be read: " + why + ".");
        }
        const std::string &bytes;
        std::size_t        pos = 0, end;
        std::string        source;
      };

      template <class Visitor>
      void
      visit_parameters(ContactParameters &p, Visitor &&f)
      {
        f(p.bond_law.m);
        f(p.bond_law.E_c0);
        f(p.bond_law.dE_c_max);
        f(p.bond_law.C_n0);
        f(p.bond_law.dC_n_max);
        f(p.bond_law.C_t0);
        f(p.bond_law.dC_t_max);
        f(p.stiffness_ratio);
        f(p.friction);
        f(p.local_damping);
        f(p.thickness);
        f(p.grain_density);
        f(p.bond_gap_tolerance);
        f(p.formation_saturation);
        f(p.melting_saturation);
        f(p.time_step_safety);
        f(p.verlet_skin);
      }
    } // namespace


    std::string
    serialize_state(const RveState &state_in)
    {
      RveState &state = const_cast<RveState &>(state_in); // visitors only read here
      Writer    w;
      w.bytes.append(magic, sizeof(magic));
      w.put(state_file_version);
      w.put(endian_tag);
      visit_parameters(state.parameters, [&](double &v) { w.put(v); });
      const Grains &g = state.grains;
      w.put<std::uint64_t>(g.size());
      for (const auto *v : {&g.sx,
                            &g.sy,
                            &g.vx,
                            &g.vy,
                            &g.rotation,
                            &g.omega,
                            &g.r0,
                            &g.r,
                            &g.inv_mass,
                            &g.inv_inertia,
                            &g.fx,
                            &g.fy,
                            &g.torque})
        w.put(*v);
      w.put(state.cell);
      w.put(state.reference_cell);
      w.put(state.initial_porosity);
      w.put(state.ice_saturation);
      w.put(state.time_step);
      w.put(state.n_steps);
      w.put(state.bonds);
      w.put<std::uint64_t>(state.pairs.size());
      for (const Pair &p : state.pairs)
        w.put(p);
      w.put(state.list_sx);
      w.put(state.list_sy);
      w.put(state.list_r);
      w.put(state.list_cell);
      w.put(state.list_skin);
      w.put(state.stress);
      w.put(state.sum_contact_force);
      w.put(fnv1a(w.bytes.data(), w.bytes.size()));
      return w.bytes;
    }


    RveState
    deserialize_state(const std::string &bytes, const std::string &source)
    {
      const std::size_t min_size =
          sizeof(magic) + 2 * sizeof(std::uint32_t) + sizeof(std::uint64_t);
      Reader header(bytes, bytes.size(), source);
      if (bytes.size() < min_size || std::memcmp(bytes.data(), magic, sizeof(magic)) != 0)
        header.fail("it is not a Frost RVE state file (wrong signature)");
      header.pos         = sizeof(magic);
      const auto version = header.get<std::uint32_t>();
      if (version != state_file_version)
        header.fail("it has format version " + std::to_string(version) +
                    "; this Frost reads version " + std::to_string(state_file_version));
      if (header.get<std::uint32_t>() != endian_tag)
        header.fail("it was written on a machine of other byte order");
      const std::size_t body = bytes.size() - sizeof(std::uint64_t);
      std::uint64_t     stored;
      std::memcpy(&stored, bytes.data() + body, sizeof(stored));
      if (stored != fnv1a(bytes.data(), body))
        header.fail("it is truncated or corrupted (checksum mismatch)");

      Reader r(bytes, body, source);
      r.pos = header.pos;
      RveState state;
      visit_parameters(state.parameters, [&](double &v) { v = r.get<double>(); });
      const auto n = r.get<std::uint64_t>();
      if (n > (1u << 26))
        r.fail("implausible number of grains");
      Grains &g = state.grains;
      for (auto *v : {&g.sx,
                      &g.sy,
                      &g.vx,
                      &g.vy,
                      &g.rotation,
                      &g.omega,
                      &g.r0,
                      &g.r,
                      &g.inv_mass,
                      &g.inv_inertia,
                      &g.fx,
                      &g.fy,
                      &g.torque})
        r.get(*v, n);
      state.cell             = r.get<Mat2>();
      state.reference_cell   = r.get<Mat2>();
      state.initial_porosity = r.get<double>();
      state.ice_saturation   = r.get<double>();
      state.time_step        = r.get<double>();
      state.n_steps          = r.get<std::uint64_t>();
      state.bonds            = r.get<BondCounters>();
      const auto n_pairs     = r.get<std::uint64_t>();
      r.need(n_pairs * sizeof(Pair));
      state.pairs.resize(n_pairs);
      for (Pair &p : state.pairs)
      {
        p = r.get<Pair>();
        if (p.i >= n || p.j >= n)
          r.fail("a contact refers to a grain that does not exist");
      }
      r.get(state.list_sx, n);
      r.get(state.list_sy, n);
      r.get(state.list_r, n);
      state.list_cell         = r.get<Mat2>();
      state.list_skin         = r.get<double>();
      state.stress            = r.get<Mat2>();
      state.sum_contact_force = r.get<double>();
      if (r.pos != body)
        r.fail("it has trailing data");
      return state;
    }


    void
    save_state(const RveState &state, const std::string &filename)
    {
      const std::string bytes = serialize_state(state);
      const std::string tmp   = filename + ".tmp";
      {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), bytes.size());
        out.flush();
        if (!out)
          throw StateFileError("cannot write RVE state file '" + tmp + "'");
      }
      if (std::rename(tmp.c_str(), filename.c_str()) != 0)
        throw StateFileError("cannot move '" + tmp + "' to '" + filename + "'");
    }


    RveState
    load_state(const std::string &filename)
    {
      std::ifstream in(filename, std::ios::binary);
      if (!in)
        throw StateFileError("RVE state file '" + filename +
                             "' cannot be read: it does not exist or is not readable.");
      std::ostringstream buffer;
      buffer << in.rdbuf();
      return deserialize_state(buffer.str(), filename);
    }
  } // namespace dem
} // namespace frost
