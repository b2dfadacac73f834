#include "hdf5_mutator.h"

#include <hdf5.h>

#include <algorithm>
#include <vector>

namespace torshear::fuzz
{
  namespace
  {
    herr_t collect(hid_t, const char *name, const H5O_info_t *info, void *data)
    {
      if (info->type == H5O_TYPE_DATASET)
        static_cast<std::vector<std::string> *>(data)->push_back(name);
      return 0;
    }

    /** Rewrites `name` as `rows` x (columns) zeros of `type`. */
    void rewrite(const hid_t file, const std::string &name, const hid_t type,
                 hsize_t rows, const hsize_t columns, const int rank)
    {
      H5Ldelete(file, name.c_str(), H5P_DEFAULT);
      const hsize_t dims[2] = {rows, columns};
      const hid_t space = H5Screate_simple(rank, dims, nullptr);
      const hid_t set = H5Dcreate2(file, name.c_str(), type, space, H5P_DEFAULT,
                                   H5P_DEFAULT, H5P_DEFAULT);
      std::vector<char> zeros(H5Tget_size(type) * rows * columns + 1, 0);
      if (rows * columns > 0)
        H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, zeros.data());
      H5Dclose(set);
      H5Sclose(space);
    }
  } // namespace

  std::string damage_structure(const std::string &file_name,
                               std::mt19937_64 &rng)
  {
    const hid_t file = H5Fopen(file_name.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    if (file < 0)
      return "not an HDF5 file";
    std::vector<std::string> sets;
    H5Ovisit2(file, H5_INDEX_NAME, H5_ITER_NATIVE, collect, &sets,
              H5O_INFO_BASIC);
    std::string what = "nothing";
    if (!sets.empty())
      {
        const std::string name = sets[rng() % sets.size()];
        const hid_t set = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
        const hid_t space = H5Dget_space(set);
        hsize_t dims[2] = {1, 1};
        const int rank =
          std::max(1, H5Sget_simple_extent_dims(space, dims, nullptr));
        H5Sclose(space);
        H5Dclose(set);
        const hsize_t columns = rank > 1 ? dims[1] : 1;
        switch (rng() % 5)
          {
            case 0:
              H5Ldelete(file, name.c_str(), H5P_DEFAULT);
              what = "removed " + name;
              break;
            case 1:
              rewrite(file, name, H5T_NATIVE_DOUBLE, dims[0] / 2, columns,
                      rank);
              what = "half the rows of " + name;
              break;
            case 2:
              rewrite(file, name, H5T_NATIVE_INT, dims[0], columns, rank);
              what = name + " as integers";
              break;
            case 3:
              {
                const hid_t str = H5Tcopy(H5T_C_S1);
                H5Tset_size(str, 7);
                rewrite(file, name, str, dims[0], columns, rank);
                H5Tclose(str);
                what = name + " as strings";
                break;
              }
            default:
              rewrite(file, name, H5T_NATIVE_DOUBLE, dims[0] + 3, columns + 1,
                      rank);
              what = "more rows and columns in " + name;
          }
      }
    H5Fclose(file);
    return what;
  }
} // namespace torshear::fuzz
