#ifndef TORSHEAR_DEM_SERIES_FILE_H
#define TORSHEAR_DEM_SERIES_FILE_H

#include <fstream>
#include <string>

namespace torshear::dem
{
  /**
   * @brief Keeps the comment and header lines of a CSV time series and the
   * data rows with time (first column) <= t_end; a row cut short by a kill
   * (fewer fields than the header) is dropped too.
   */
  void truncate_series(const std::string &file, double t_end);

  /**
   * @brief Opens a time series: fresh with its header, or on a restart
   * (the file exists) with the rows up to t kept and appended to, so rows
   * written after the checkpoint are not written twice. Precision 12.
   */
  void open_series(std::ofstream &f, const std::string &file,
                   const std::string &header, bool restart, double t);
} // namespace torshear::dem

#endif
