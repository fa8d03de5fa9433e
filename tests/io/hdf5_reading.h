// Reading an HDF5 file with the HDF5 library alone, as h5py would: what the tests of the HDF5
// output use to check a file without Frost's own reader.
#pragma once

#include <hdf5.h>
#include <string>
#include <vector>

namespace hdf5_reading
{
  /// Dataset @p name of @p file as doubles (empty if it cannot be read), with its number of
  /// columns.
  inline std::vector<double>
  read_dataset(const std::string &file, const std::string &name, std::size_t &n_columns)
  {
    std::vector<double> values;
    n_columns       = 0;
    const hid_t f   = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t set = f >= 0 ? H5Dopen2(f, name.c_str(), H5P_DEFAULT) : -1;
    if (set >= 0)
    {
      const hid_t space   = H5Dget_space(set);
      hsize_t     dims[2] = {0, 1};
      const int   ndims   = H5Sget_simple_extent_dims(space, dims, nullptr);
      n_columns           = ndims == 2 ? dims[1] : 1;
      values.resize(dims[0] * n_columns);
      if (!values.empty() &&
          H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
        values.clear();
      H5Sclose(space);
      H5Dclose(set);
    }
    if (f >= 0)
      H5Fclose(f);
    return values;
  }

  /// The string attribute @p name of object @p object ("/" for the root) of @p file; "" if none.
  inline std::string
  string_attribute(const std::string &file, const std::string &object, const std::string &name)
  {
    std::string value;
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0)
      return value;
    if (H5Aexists_by_name(f, object.c_str(), name.c_str(), H5P_DEFAULT) > 0)
    {
      const hid_t a    = H5Aopen_by_name(f, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
      const hid_t type = H5Aget_type(a);
      if (H5Tget_class(type) == H5T_STRING && !H5Tis_variable_str(type))
      {
        value.resize(H5Tget_size(type));
        if (H5Aread(a, type, value.data()) < 0)
          value.clear();
        value = value.substr(0, value.find('\0'));
      }
      H5Tclose(type);
      H5Aclose(a);
    }
    H5Fclose(f);
    return value;
  }
} // namespace hdf5_reading
