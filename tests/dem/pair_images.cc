// A Pair holds its periodic image in 16 bits. RVE states written as named columns (the HDF5
// checkpoint's layout) read back bitwise, with their images as 32-bit columns; a column image
// outside 16 bits is refused with its own message; and a neighbour-list rebuild that would push
// a bonded pair's image past 16 bits throws instead of wrapping it round.
#include <frost/base/columns.h>
#include <frost/dem/neighbor_search.h>
#include <frost/dem/rve.h>
#include <frost/dem/state_columns.h>
#include <frost/dem/state_file.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <frost_tests.h>
#include <map>
#include <stdexcept>

#include "dem_test_tools.h"

using namespace frost::dem;

namespace
{
  /// Columns in memory, for one rank: each name holds its rows as bytes.
  struct Store
  {
    struct Column
    {
      std::vector<char> bytes;
      std::size_t       rows      = 0;
      unsigned int      n_columns = 1, size = 0;
    };
    std::map<std::string, Column> columns;
  };

  class MemoryWriter : public frost::ColumnWriter
  {
  public:
    explicit MemoryWriter(Store &store)
        : store(store)
    {
    }
    using frost::ColumnWriter::write;
    void
    write(const std::string &n, const double *v, std::size_t r, unsigned int c) override
    {
      put(n, v, r, c);
    }
    void
    write(const std::string &n, const std::uint64_t *v, std::size_t r, unsigned int c) override
    {
      put(n, v, r, c);
    }
    void
    write(const std::string &n, const std::uint32_t *v, std::size_t r, unsigned int c) override
    {
      put(n, v, r, c);
    }
    void
    write(const std::string &n, const std::int32_t *v, std::size_t r, unsigned int c) override
    {
      put(n, v, r, c);
    }
    void
    write(const std::string &n, const char *v, std::size_t r, unsigned int c) override
    {
      put(n, v, r, c);
    }
    void
    unit(const std::string &, const std::string &) override
    {
    }

  private:
    template <typename T>
    void
    put(const std::string &name, const T *values, const std::size_t rows, const unsigned int c)
    {
      Store::Column &column = store.columns[name];
      column.bytes.resize(rows * c * sizeof(T));
      if (rows > 0)
        std::memcpy(column.bytes.data(), values, column.bytes.size());
      column.rows      = rows;
      column.n_columns = c;
      column.size      = sizeof(T);
    }
    Store &store;
  };

  class MemoryReader : public frost::ColumnReader
  {
  public:
    explicit MemoryReader(Store &store)
        : store(store)
    {
    }
    using frost::ColumnReader::read;
    std::size_t
    rows(const std::string &name) override
    {
      return column(name).rows;
    }
    void
    read(const std::string &n, double *v, std::size_t r, unsigned int c) override
    {
      get(n, v, r, c);
    }
    void
    read(const std::string &n, std::uint64_t *v, std::size_t r, unsigned int c) override
    {
      get(n, v, r, c);
    }
    void
    read(const std::string &n, std::uint32_t *v, std::size_t r, unsigned int c) override
    {
      get(n, v, r, c);
    }
    void
    read(const std::string &n, std::int32_t *v, std::size_t r, unsigned int c) override
    {
      get(n, v, r, c);
    }
    void
    read(const std::string &n, char *v, std::size_t r, unsigned int c) override
    {
      get(n, v, r, c);
    }

  private:
    const Store::Column &
    column(const std::string &name)
    {
      const auto found = store.columns.find(name);
      if (found == store.columns.end())
        throw std::runtime_error("no column '" + name + "'");
      return found->second;
    }
    template <typename T>
    void
    get(const std::string &name, T *values, const std::size_t rows, const unsigned int c)
    {
      const Store::Column &col = column(name);
      if (col.rows != rows || col.n_columns != c || col.size != sizeof(T))
        throw std::runtime_error("column '" + name + "' has another shape or type");
      if (rows > 0)
        std::memcpy(values, col.bytes.data(), col.bytes.size());
    }
    Store &store;
  };
} // namespace

int
main()
{
  // A frozen, bonded RVE, one of its pairs given images of several periods.
  Rve rve(dem_test::compacted_packing(30, 5));
  for (int k = 1; k <= 5; ++k)
    rve.apply(Mat2{-1e-4, 2e-4, 0, 1e-4}, 0.1 * k, {20, 5});
  RveState state = rve.state();
  frost_tests::check(state.n_bonds > 0 && state.pairs.size() > 2, "the RVE has bonds");
  state.pairs[0].image_x = -2;
  state.pairs[0].image_y = 3;

  Store store;
  {
    MemoryWriter out(store);
    write_state_columns(out, "rves/", {&state});
  }
  {
    MemoryReader in(store);
    const auto   back = read_state_columns(in, "rves/", "memory");
    frost_tests::check(back.size() == 1 && serialize_state(back[0]) == serialize_state(state),
                       "written as columns, the state reads back bitwise (images -2 and 3)");
  }
  const auto &images = store.columns.at("rves/pairs/image");
  frost_tests::check(images.size == sizeof(std::int32_t) && images.n_columns == 2,
                     "the images are a column of two 32-bit integers per pair");

  // An image of 40000 in the column.
  {
    Store        altered = store;
    std::int32_t large   = 40000;
    std::memcpy(altered.columns.at("rves/pairs/image").bytes.data(), &large, sizeof(large));
    MemoryReader in(altered);
    std::string  message;
    try
    {
      read_state_columns(in, "rves/", "memory");
    }
    catch (const StateFileError &e)
    {
      message = e.what();
    }
    std::cout << "refused: " << message << std::endl;
    frost_tests::check(message.find("periodic image is outside [-32768, 32767]") !=
                           std::string::npos,
                       "an image column value outside 16 bits is refused with its own message");
  }

  // A rebuild carries a bonded pair whose grains are no longer neighbours, shifting its image by
  // the wraps of its grains: from 32766 it reaches 32767, from 32767 it would overflow.
  for (const int start : {32766, 32767})
  {
    // A bonded pair of grain 0 and the grain farthest from it, which no search finds again.
    RveState     s   = rve.state();
    unsigned int j   = 1;
    double       far = 0;
    for (unsigned int k = 1; k < s.grains.size(); ++k)
    {
      const double dx = s.grains.sx[k] - s.grains.sx[0], dy = s.grains.sy[k] - s.grains.sy[0];
      const double d2 = std::min(dx * dx, (1 - std::abs(dx)) * (1 - std::abs(dx))) +
                        std::min(dy * dy, (1 - std::abs(dy)) * (1 - std::abs(dy)));
      if (d2 > far)
      {
        far = d2;
        j   = k;
      }
    }
    bool listed = false;
    for (const Pair &q : s.pairs)
      listed = listed || (q.i == 0 && q.j == j);
    if (!listed)
    {
      s.pairs.push_back(Pair{0u, j, static_cast<std::int16_t>(start), 0, pair_bonded, 0.0, 0.0});
      std::sort(s.pairs.begin(),
                s.pairs.end(),
                [](const Pair &a, const Pair &b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
    }
    s.grains.sx[j] += 1; // wraps by one period at the rebuild
    std::string error;
    int         image = 0;
    try
    {
      NeighborSearch().rebuild(s);
      for (const Pair &q : s.pairs)
        if (q.i == 0 && q.j == j)
          image = q.image_x;
    }
    catch (const std::runtime_error &e)
    {
      error = e.what();
    }
    if (start == 32766)
      frost_tests::check(!listed && error.empty() && image == 32767,
                         "a bonded pair's image 32766 shifts to 32767 at a rebuild");
    else
      frost_tests::check(!listed && error.find("more than 32767 cell periods") != std::string::npos,
                         "a bonded pair's image past 32767 throws: " + error);
  }
  return frost_tests::finish();
}
