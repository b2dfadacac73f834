#ifndef TORSHEAR_COMMON_CSV_TABLE_H
#define TORSHEAR_COMMON_CSV_TABLE_H

#include <cstddef>
#include <string>
#include <vector>

namespace torshear
{
  /**
   * @brief One CSV table, read strictly: lines starting with '#' are
   * comments (a comment `# units: s,rad,N m` gives the columns' units), the
   * first other line names the columns, every further line is a row with
   * one cell per column. Cells are trimmed of spaces and tabs. Every reader
   * of the project reads through it, so every one rejects the same faults
   * with the same message: a missing file, a carriage return, a row with
   * another number of cells than the header, a duplicate column name, a
   * missing column, a cell that is not a number, each as an InputError
   * naming the file, the line and the column. A carriage return is an
   * error anywhere, or, with LineEnds::crlf_allowed, anywhere but at the
   * end of a line.
   */
  class CsvTable
  {
  public:
    /** @brief Which line ends a table may have. */
    enum class LineEnds
    {
      unix_only,   ///< '\n' only: files the project writes itself
      crlf_allowed ///< also "\r\n" (hand-made inputs: lab data, records)
    };

    /** @brief Reads a file (InputError if it cannot be opened). */
    static CsvTable read(const std::string &file,
                         LineEnds line_ends = LineEnds::unix_only);

    /** @brief Parses text; `source` names it in messages. */
    static CsvTable parse(const std::string &text, const std::string &source,
                          LineEnds line_ends = LineEnds::unix_only);

    const std::string &source() const { return source_; }
    const std::vector<std::string> &columns() const { return columns_; }
    /** @brief The units of the `# units:` comment, or empty. */
    const std::vector<std::string> &units() const { return units_; }
    std::size_t n_rows() const { return rows_.size(); }

    bool has_column(const std::string &name) const;
    /** @brief The index of a column; InputError naming file and column. */
    std::size_t column(const std::string &name) const;

    /** @brief The text of one cell. */
    const std::string &text(std::size_t row, std::size_t column) const;
    const std::string &text(std::size_t row, const std::string &name) const;

    /**
     * @brief The number of one cell (the whole cell read by strtod, which
     * accepts inf and nan); InputError "file:line: column 'name': 'x' is
     * not a number".
     */
    double number(std::size_t row, std::size_t column) const;
    double number(std::size_t row, const std::string &name) const;
    /** @brief The same, and InputError for a non-finite number. */
    double finite_number(std::size_t row, std::size_t column) const;

    /** @brief Every row's number in one column. */
    std::vector<double> numbers(const std::string &name) const;

    /** @brief The line number (1-based) of the header in its file. */
    unsigned int header_line() const { return header_line_; }

    /** @brief The line number (1-based) of a row in its file. */
    unsigned int line_of(std::size_t row) const { return lines_[row]; }

    /** @brief "file:line" of a row, for messages. */
    std::string where(std::size_t row) const;

  private:
    std::string source_;
    std::vector<std::string> columns_;
    std::vector<std::string> units_;
    std::vector<std::vector<std::string>> rows_;
    std::vector<unsigned int> lines_;
    unsigned int header_line_ = 0;
  };

  /** @brief The cells of one CSV line, split at commas and trimmed. */
  std::vector<std::string> split_csv_line(const std::string &line);
} // namespace torshear

#endif
