#ifndef TORSHEAR_DEM_HDF5_CHECKS_H
#define TORSHEAR_DEM_HDF5_CHECKS_H

#include <string>
#include <vector>

namespace torshear::dem
{
  /**
   * @brief The string attribute `name` of the root of the HDF5 file, read
   * with HDF5's C API and checked at every call (deal.II's wrapper frees an
   * unset pointer when the read of a damaged attribute fails). `found` is
   * false if the file has no such attribute. InputError naming the file and
   * the attribute if the file cannot be opened or the attribute is not a
   * readable string. HDF5's own error stack is not printed.
   */
  std::string read_string_attribute(const std::string &file_name,
                                    const std::string &name, bool &found);

  /**
   * @brief Every dataset of the file has rank 1 or 2, a numeric type, and no
   * more bytes than the file holds (none is compressed), so that a damaged
   * shape cannot make a reader allocate gigabytes; InputError naming the
   * file and the dataset otherwise.
   */
  void check_dataset_shapes(const std::string &file_name);

  /**
   * @brief Each path ("particles/x") names a dataset of the file (deal.II's
   * open_dataset of a missing one resizes a vector to rank -1 and aborts);
   * InputError naming the file and the first missing path otherwise.
   */
  void require_datasets(const std::string &file_name,
                        const std::vector<std::string> &paths);

  /** @brief The same test without the exception: true if all are present. */
  bool has_datasets(const std::string &file_name,
                    const std::vector<std::string> &paths);

  /**
   * @brief Each name is a numeric scalar attribute of the file's root
   * (deal.II's get_attribute of a missing one throws inside an open File,
   * which aborts); InputError naming the file and the first one otherwise.
   */
  void require_attributes(const std::string &file_name,
                          const std::vector<std::string> &names);
} // namespace torshear::dem

#endif
