#ifndef TORSHEAR_COMMON_CSV_WRITER_H
#define TORSHEAR_COMMON_CSV_WRITER_H

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace torshear
{
  /**
   * @brief One CSV table, written as CsvTable reads it: comment lines
   * (each prefixed "# "), an optional `# units:` line, the column names,
   * then rows of exactly one cell per column (a ragged row is a
   * std::logic_error naming the file, the row and both counts: a bug, not
   * bad input). Numbers are streamed with the given precision (significant
   * digits, as std::ostream). The table is written to FILE.part and renamed
   * to FILE by close(), so a reader never sees half a table and a table
   * written before survives a failure; a writer destroyed without close()
   * while an exception unwinds removes its part file instead.
   */
  class CsvWriter
  {
  public:
    /**
     * @param[in] comment text of the comment lines ("" for none; each
     *   '\n'-separated line gets its own "# ")
     * @param[in] units one per column, or empty for no `# units:` line
     * @param[in] precision significant digits; 0 keeps the stream default (6)
     */
    CsvWriter(std::string file, const std::string &comment,
              std::vector<std::string> columns, int precision = 0,
              const std::vector<std::string> &units = {});
    CsvWriter(const CsvWriter &) = delete;
    CsvWriter &operator=(const CsvWriter &) = delete;
    ~CsvWriter();

    /** @brief One row; every cell streamed as it is (strings unquoted). */
    template <class... Cells>
    void row(const Cells &...cells)
    {
      std::ostringstream line;
      line.precision(out_.precision());
      std::size_t n = 0;
      ((line << (n++ == 0 ? "" : ",") << cells), ...);
      add_row(line.str(), n);
    }

    /** @brief One row of numbers. */
    void row_of(const std::vector<double> &cells);

    /** @brief Writes the table under its name; InputError if it cannot. */
    void close();

    const std::string &file() const { return file_; }
    std::size_t n_rows() const { return n_rows_; }

  private:
    void add_row(const std::string &line, std::size_t n_cells);

    std::string file_, part_;
    std::vector<std::string> columns_;
    std::ofstream out_;
    std::size_t n_rows_ = 0;
    int uncaught_at_start_ = 0;
    bool closed_ = false;
  };
} // namespace torshear

#endif
