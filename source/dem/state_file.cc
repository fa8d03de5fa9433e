#include <frost/dem/state_file.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <utility>

namespace frost
{
  namespace dem
  {
    namespace
    {
      constexpr char          magic[8]   = {'F', 'R', 'O', 'S', 'T', 'R', 'V', 'E'};
      constexpr std::uint32_t endian_tag = 0x01020304u;


      /**
       * A pair as a state file holds it (40 bytes, as before the in-memory Pair shrank to 32): the
       * file format does not follow the layout of memory.
       */
      struct PairRecord
      {
        std::uint32_t i, j;
        std::int32_t  image_x, image_y;
        double        ft, gap0;
        std::uint32_t flags, pad;
      };
      static_assert(sizeof(PairRecord) == 40);


      /// Appends values to a byte string.
      class Writer
      {
      public:
        template <typename T>
        void
        operator()(T &v)
        {
          static_assert(std::is_trivially_copyable_v<T>);
          bytes.append(reinterpret_cast<const char *>(&v), sizeof(T));
        }
        template <typename T>
        void
        operator()(std::vector<T> &v)
        {
          std::uint64_t n = v.size();
          (*this)(n);
          if (n > 0)
            bytes.append(reinterpret_cast<const char *>(v.data()), n * sizeof(T));
        }
        void
        operator()(std::vector<Pair> &v)
        {
          std::uint64_t n = v.size();
          (*this)(n);
          for (const Pair &p : v)
          {
            PairRecord r{p.i, p.j, p.image_x, p.image_y, p.ft, p.gap0, p.flags, 0u};
            (*this)(r);
          }
        }
        std::string bytes;
      };

      /// Reads values back, refusing to read past the end.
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
        void
        operator()(T &v)
        {
          static_assert(std::is_trivially_copyable_v<T>);
          need(sizeof(T));
          std::memcpy(&v, bytes.data() + pos, sizeof(T));
          pos += sizeof(T);
        }
        template <typename T>
        void
        operator()(std::vector<T> &v)
        {
          std::uint64_t n;
          (*this)(n);
          if (n > (end - pos) / sizeof(T))
            fail("truncated");
          v.resize(n);
          if (n > 0)
            std::memcpy(v.data(), bytes.data() + pos, n * sizeof(T));
          pos += n * sizeof(T);
        }
        void
        operator()(std::vector<Pair> &v)
        {
          std::uint64_t n;
          (*this)(n);
          if (n > (end - pos) / sizeof(PairRecord))
            fail("truncated");
          v.resize(n);
          for (Pair &p : v)
          {
            PairRecord r;
            (*this)(r);
            if (!valid_pair_image(r.image_x) || !valid_pair_image(r.image_y))
              fail("a contact's periodic image is outside [-32768, 32767]");
            p = Pair{r.i,
                     r.j,
                     static_cast<std::int16_t>(r.image_x),
                     static_cast<std::int16_t>(r.image_y),
                     r.flags,
                     r.ft,
                     r.gap0};
          }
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

      /// The one list of what a state file holds, in order, for writing and reading alike.
      template <class Archive>
      void
      visit_state(Archive &ar, RveState &state)
      {
        for (double *v : parameter_fields(state.parameters))
          ar(*v);
        for (const auto &field : grain_fields)
          ar(state.grains.*field.member);
        ar(state.cell);
        ar(state.reference_cell);
        ar(state.initial_porosity);
        ar(state.ice_saturation);
        ar(state.time_step);
        ar(state.time_step_radius);
        ar(state.previous_velocity_gradient);
        ar(state.n_steps);
        ar(state.bonds);
        ar(state.pairs);
        ar(state.list_sx);
        ar(state.list_sy);
        ar(state.list_r);
        ar(state.list_cell);
        ar(state.list_skin);
        ar(state.stress);
        ar(state.sum_contact_force);
        ar(state.sum_net_force);
        ar(state.max_overlap);
        ar(state.n_contacts);
        ar(state.n_bonds);
        ar(state.forces_current);
      }
    } // namespace


    std::uint64_t
    fnv1a(const char *data, const std::size_t n, const std::uint64_t hash)
    {
      std::uint64_t h = hash;
      for (std::size_t k = 0; k < n; ++k)
      {
        h ^= static_cast<unsigned char>(data[k]);
        h *= 1099511628211ull;
      }
      return h;
    }


    std::array<double *, 18>
    parameter_fields(ContactParameters &p)
    {
      return {&p.bond_law.m,
              &p.bond_law.E_c0,
              &p.bond_law.dE_c_max,
              &p.bond_law.C_n0,
              &p.bond_law.dC_n_max,
              &p.bond_law.C_t0,
              &p.bond_law.dC_t_max,
              &p.stiffness_ratio,
              &p.friction,
              &p.local_damping,
              &p.thickness,
              &p.grain_density,
              &p.bond_gap_tolerance,
              &p.formation_saturation,
              &p.melting_saturation,
              &p.time_step_safety,
              &p.verlet_skin,
              &p.ice_volume_factor};
    }


    const std::array<const char *, 18> parameter_names = {"bond_law_m",
                                                          "bond_law_E_c0",
                                                          "bond_law_dE_c_max",
                                                          "bond_law_C_n0",
                                                          "bond_law_dC_n_max",
                                                          "bond_law_C_t0",
                                                          "bond_law_dC_t_max",
                                                          "stiffness_ratio",
                                                          "friction",
                                                          "local_damping",
                                                          "thickness",
                                                          "grain_density",
                                                          "bond_gap_tolerance",
                                                          "formation_saturation",
                                                          "melting_saturation",
                                                          "time_step_safety",
                                                          "verlet_skin",
                                                          "ice_volume_factor"};


    const std::array<GrainField, 13> grain_fields = {
        {{"sx", "1", &Grains::sx},
         {"sy", "1", &Grains::sy},
         {"vx", "m/s", &Grains::vx},
         {"vy", "m/s", &Grains::vy},
         {"rotation", "rad", &Grains::rotation},
         {"omega", "rad/s", &Grains::omega},
         {"r0", "m", &Grains::r0},
         {"r", "m", &Grains::r},
         {"inv_mass", "1/kg", &Grains::inv_mass},
         {"inv_inertia", "1/(kg m^2)", &Grains::inv_inertia},
         {"fx", "N", &Grains::fx},
         {"fy", "N", &Grains::fy},
         {"torque", "N m", &Grains::torque}}};


    std::string
    state_defect(const RveState &state)
    {
      // Consistency of a file whose checksum holds but which another program could have written.
      const std::size_t n = state.grains.size();
      for (const auto *v : {&state.grains.sy,
                            &state.grains.vx,
                            &state.grains.vy,
                            &state.grains.rotation,
                            &state.grains.omega,
                            &state.grains.r0,
                            &state.grains.r,
                            &state.grains.inv_mass,
                            &state.grains.inv_inertia,
                            &state.grains.fx,
                            &state.grains.fy,
                            &state.grains.torque})
        if (v->size() != n)
          return std::string("inconsistent array length");
      // A state may come without a Verlet list (a generated packing): then it has no pairs either.
      const bool has_list = !state.list_sx.empty();
      for (const auto *v : {&state.list_sx, &state.list_sy, &state.list_r})
        if (v->size() != (has_list ? n : 0))
          return std::string("inconsistent array length");
      if (!has_list && !state.pairs.empty())
        return std::string("contacts without a neighbour list");
      for (const Pair &p : state.pairs)
        if (p.i >= n || p.j >= n)
          return std::string("a contact refers to a grain that does not exist");

      // Values no run of Frost writes: a number that is not finite, a radius, mass or inertia
      // that is not positive, a cell that is folded, a saturation outside [0, 1]. A state that
      // passed would give NaN stresses or a DEM step that divides by zero, far from the file.
      const auto finite        = [](const double v) { return std::isfinite(v); };
      const auto finite_matrix = [&](const Mat2 &m)
      { return finite(m.xx) && finite(m.xy) && finite(m.yx) && finite(m.yy); };
      if (n == 0)
        return std::string("it holds no grains");
      const ContactParameters &c = state.parameters;
      for (const double v : {c.bond_law.m,
                             c.bond_law.E_c0,
                             c.bond_law.dE_c_max,
                             c.bond_law.C_n0,
                             c.bond_law.dC_n_max,
                             c.bond_law.C_t0,
                             c.bond_law.dC_t_max,
                             c.stiffness_ratio,
                             c.friction,
                             c.local_damping,
                             c.thickness,
                             c.grain_density,
                             c.bond_gap_tolerance,
                             c.formation_saturation,
                             c.melting_saturation,
                             c.time_step_safety,
                             c.verlet_skin,
                             c.ice_volume_factor})
        if (!finite(v) || v < 0)
          return std::string("a contact parameter is negative or not a finite number");
      if (!(c.bond_law.E_c0 > 0 && c.thickness > 0 && c.grain_density > 0 &&
            c.time_step_safety > 0))
        return std::string(
            "Young's modulus, thickness, grain density or time step safety factor is not "
            "positive");
      for (const auto *v : {&state.grains.sx,
                            &state.grains.sy,
                            &state.grains.vx,
                            &state.grains.vy,
                            &state.grains.rotation,
                            &state.grains.omega,
                            &state.grains.fx,
                            &state.grains.fy,
                            &state.grains.torque,
                            &state.list_sx,
                            &state.list_sy,
                            &state.list_r})
        for (const double x : *v)
          if (!finite(x))
            return std::string(
                "a grain's position, velocity, rotation or force is not a finite number");
      for (const auto *v :
           {&state.grains.r0, &state.grains.r, &state.grains.inv_mass, &state.grains.inv_inertia})
        for (const double x : *v)
          if (!(finite(x) && x > 0))
            return std::string(
                "a grain's radius, inverse mass or inverse inertia is not a positive number");
      for (const Mat2 *m : {&state.cell, &state.reference_cell})
        if (!finite_matrix(*m) || !(m->determinant() > 0))
          return std::string(
              "the periodic cell is not finite or is folded (determinant not positive)");
      if (!finite_matrix(state.previous_velocity_gradient) || !finite_matrix(state.stress) ||
          (has_list && !finite_matrix(state.list_cell)))
        return std::string("a velocity gradient, stress or cell is not a finite number");
      if (!(state.initial_porosity > 0 && state.initial_porosity < 1) ||
          !(state.ice_saturation >= 0 && state.ice_saturation <= 1))
        return std::string(
            "the initial porosity is not in (0, 1) or the ice saturation not in [0, 1]");
      for (const double v : {state.time_step,
                             state.time_step_radius,
                             state.list_skin,
                             state.sum_contact_force,
                             state.sum_net_force})
        if (!finite(v) || v < 0)
          return std::string("a time step, skin or force sum is negative or not a finite number");
      if (!finite(state.max_overlap))
        return std::string("the largest overlap is not a finite number");
      for (std::size_t k = 0; k < state.pairs.size(); ++k)
      {
        const Pair &p = state.pairs[k];
        if (!finite(p.ft) || !finite(p.gap0) || (p.flags & ~(pair_bonded | pair_broken)) != 0)
          return std::string(
              "a contact's force or gap is not a finite number, or its flags are unknown");
        if (k > 0 && !(std::make_pair(state.pairs[k - 1].i, state.pairs[k - 1].j) <
                       std::make_pair(p.i, p.j)))
          return std::string("the contacts are not sorted by their grains, or one is listed twice");
      }
      return std::string();
    }


    std::string
    serialize_state(const RveState &state)
    {
      Writer w;
      w.bytes.append(magic, sizeof(magic));
      std::uint32_t version = state_file_version, tag = endian_tag;
      w(version);
      w(tag);
      // visit_state serves reading and writing, so it takes a mutable state; the Writer only reads.
      visit_state(w, const_cast<RveState &>(state));
      std::uint64_t checksum = fnv1a(w.bytes.data(), w.bytes.size());
      w(checksum);
      return w.bytes;
    }


    RveState
    deserialize_state(const std::string &bytes, const std::string &source)
    {
      const std::size_t header_size = sizeof(magic) + 2 * sizeof(std::uint32_t);
      Reader            r(bytes, bytes.size(), source);
      if (bytes.size() < header_size + sizeof(std::uint64_t) ||
          std::memcmp(bytes.data(), magic, sizeof(magic)) != 0)
        r.fail("it is not a Frost RVE state file (wrong signature)");
      r.pos = sizeof(magic);
      std::uint32_t version, tag;
      r(version);
      r(tag);
      if (tag != endian_tag)
        r.fail("it was written on a machine of other byte order");
      if (version != state_file_version)
        r.fail("it has format version " + std::to_string(version) + "; this Frost reads version " +
               std::to_string(state_file_version));

      r.end = bytes.size() - sizeof(std::uint64_t);
      std::uint64_t stored;
      std::memcpy(&stored, bytes.data() + r.end, sizeof(stored));
      if (stored != fnv1a(bytes.data(), r.end))
        r.fail("it is truncated or corrupted (checksum mismatch)");

      RveState state;
      visit_state(r, state);
      if (r.pos != r.end)
        r.fail("it has trailing data");

      const std::string defect = state_defect(state);
      if (!defect.empty())
        r.fail(defect);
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
