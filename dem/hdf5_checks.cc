#include "dem/hdf5_checks.h"

#include "common/errors.h"

#include <hdf5.h>

#include <filesystem>
#include <vector>

namespace torshear::dem
{
  namespace
  {
    /** Closes the HDF5 handles it holds at scope exit. */
    struct Handles
    {
      hid_t file = -1, attribute = -1, type = -1, memory = -1;
      ~Handles()
      {
        if (memory >= 0)
          H5Tclose(memory);
        if (type >= 0)
          H5Tclose(type);
        if (attribute >= 0)
          H5Aclose(attribute);
        if (file >= 0)
          H5Fclose(file);
      }
    };

    std::string read_open(const Handles &h, const std::string &where)
    {
      if (H5Tget_class(h.type) != H5T_STRING)
        throw InputError(where + " is not a string.");
      if (H5Tis_variable_str(h.type) > 0)
        {
          char *text = nullptr;
          if (H5Aread(h.attribute, h.memory, &text) < 0 || text == nullptr)
            throw InputError(where + " cannot be read (damaged file).");
          const std::string s(text);
          H5free_memory(text);
          return s;
        }
      const std::size_t size = H5Tget_size(h.type);
      if (size == 0 || size > (std::size_t(1) << 30))
        throw InputError(where + " has an impossible size.");
      std::vector<char> text(size + 1, '\0');
      if (H5Aread(h.attribute, h.type, text.data()) < 0)
        throw InputError(where + " cannot be read (damaged file).");
      return std::string(text.data());
    }

    struct Shapes
    {
      std::uintmax_t file_bytes = 0;
      std::string bad; ///< the first dataset that fails
    };

    herr_t check_one(hid_t root, const char *name, const H5O_info_t *info,
                     void *data)
    {
      auto &s = *static_cast<Shapes *>(data);
      if (info->type != H5O_TYPE_DATASET || !s.bad.empty())
        return 0;
      const hid_t set = H5Dopen2(root, name, H5P_DEFAULT);
      const hid_t space = set < 0 ? -1 : H5Dget_space(set);
      const hid_t type = set < 0 ? -1 : H5Dget_type(set);
      const int rank = space < 0 ? -1 : H5Sget_simple_extent_ndims(space);
      const hssize_t points =
        space < 0 ? -1 : H5Sget_simple_extent_npoints(space);
      const H5T_class_t c = type < 0 ? H5T_NO_CLASS : H5Tget_class(type);
      const std::size_t size = type < 0 ? 0 : H5Tget_size(type);
      if (rank < 1 || rank > 2 || points < 0 ||
          (c != H5T_INTEGER && c != H5T_FLOAT) || size == 0 ||
          static_cast<double>(points) * size >
            static_cast<double>(s.file_bytes))
        s.bad = name;
      if (type >= 0)
        H5Tclose(type);
      if (space >= 0)
        H5Sclose(space);
      if (set >= 0)
        H5Dclose(set);
      return 0;
    }
  } // namespace

  void check_dataset_shapes(const std::string &file_name)
  {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    Shapes s;
    s.file_bytes = std::filesystem::file_size(file_name);
    Handles h;
    h.file = H5Fopen(file_name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (h.file < 0)
      throw InputError("'" + file_name +
                       "' cannot be opened as an HDF5 file (damaged or not "
                       "HDF5).");
    if (H5Ovisit2(h.file, H5_INDEX_NAME, H5_ITER_NATIVE, check_one, &s,
                  H5O_INFO_BASIC) < 0)
      throw InputError("'" + file_name +
                       "' is damaged: its objects cannot be listed.");
    if (!s.bad.empty())
      throw InputError("'" + file_name + "' is damaged: the dataset '" + s.bad +
                       "' is not a numeric array of rank 1 or 2 that fits in "
                       "the file.");
  }

  std::string read_string_attribute(const std::string &file_name,
                                    const std::string &name, bool &found)
  {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const std::string where =
      "the attribute '" + name + "' of '" + file_name + "'";
    Handles h;
    h.file = H5Fopen(file_name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (h.file < 0)
      throw InputError("'" + file_name +
                       "' cannot be opened as an HDF5 file (damaged or not "
                       "HDF5).");
    found = H5Aexists(h.file, name.c_str()) > 0;
    if (!found)
      return std::string();
    h.attribute = H5Aopen(h.file, name.c_str(), H5P_DEFAULT);
    if (h.attribute < 0 || (h.type = H5Aget_type(h.attribute)) < 0)
      throw InputError(where + " cannot be opened (damaged file).");
    h.memory = H5Tcopy(H5T_C_S1);
    H5Tset_size(h.memory, H5T_VARIABLE);
    if (H5Tget_class(h.type) == H5T_STRING)
      H5Tset_cset(h.memory, H5Tget_cset(h.type)); // ASCII or UTF-8
    return read_open(h, where);
  }

  namespace
  {
    bool dataset_present(const hid_t file, const std::string &path)
    {
      for (std::size_t at = path.find('/');; at = path.find('/', at + 1))
        {
          if (H5Lexists(file, path.substr(0, at).c_str(), H5P_DEFAULT) <= 0)
            return false;
          if (at == std::string::npos)
            break;
        }
      H5O_info_t info;
      return H5Oget_info_by_name2(file, path.c_str(), &info, H5O_INFO_BASIC,
                                  H5P_DEFAULT) >= 0 &&
             info.type == H5O_TYPE_DATASET;
    }

    hid_t open_or_throw(const std::string &file_name)
    {
      H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
      const hid_t file =
        H5Fopen(file_name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
      if (file < 0)
        throw InputError("'" + file_name +
                         "' cannot be opened as an HDF5 file (damaged or not "
                         "HDF5).");
      return file;
    }
  } // namespace

  namespace
  {
    /** The first of `paths` that is not a dataset of the file, or "". */
    std::string first_missing(const std::string &file_name,
                              const std::vector<std::string> &paths)
    {
      Handles h;
      h.file = open_or_throw(file_name);
      for (const auto &path : paths)
        if (!dataset_present(h.file, path))
          return path.empty() ? std::string("/") : path;
      return std::string();
    }
  } // namespace

  bool has_datasets(const std::string &file_name,
                    const std::vector<std::string> &paths)
  {
    return first_missing(file_name, paths).empty();
  }

  void require_datasets(const std::string &file_name,
                        const std::vector<std::string> &paths)
  {
    const std::string missing = first_missing(file_name, paths);
    if (!missing.empty())
      throw InputError("checkpoint '" + file_name +
                       "' is damaged or incomplete: it has no dataset '" +
                       missing + "'.");
  }

  void require_attributes(const std::string &file_name,
                          const std::vector<std::string> &names)
  {
    Handles h;
    h.file = open_or_throw(file_name);
    for (const auto &name : names)
      {
        bool ok = H5Aexists(h.file, name.c_str()) > 0;
        if (ok)
          {
            const hid_t a = H5Aopen(h.file, name.c_str(), H5P_DEFAULT);
            const hid_t space = a < 0 ? -1 : H5Aget_space(a);
            const hid_t type = a < 0 ? -1 : H5Aget_type(a);
            const H5T_class_t c = type < 0 ? H5T_NO_CLASS : H5Tget_class(type);
            ok = space >= 0 && H5Sget_simple_extent_npoints(space) == 1 &&
                 (c == H5T_INTEGER || c == H5T_FLOAT);
            if (type >= 0)
              H5Tclose(type);
            if (space >= 0)
              H5Sclose(space);
            if (a >= 0)
              H5Aclose(a);
          }
        if (!ok)
          throw InputError("checkpoint '" + file_name +
                           "' is damaged or incomplete: its attribute '" +
                           name + "' is missing or not a number.");
      }
  }
} // namespace torshear::dem
