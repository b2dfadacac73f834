#include "common/csv_writer.h"

#include "common/errors.h"

#include <cstdio>
#include <exception>
#include <stdexcept>

namespace torshear
{
  namespace
  {
    std::string joined(const std::vector<std::string> &cells)
    {
      std::string s;
      for (std::size_t k = 0; k < cells.size(); ++k)
        s += (k == 0 ? "" : ",") + cells[k];
      return s;
    }
  } // namespace

  CsvWriter::CsvWriter(std::string file, const std::string &comment,
                       std::vector<std::string> columns, const int precision,
                       const std::vector<std::string> &units)
    : file_(std::move(file))
    , part_(file_ + ".part")
    , columns_(std::move(columns))
    , out_(part_)
    , uncaught_at_start_(std::uncaught_exceptions())
  {
    if (!out_)
      throw InputError("cannot write '" + part_ +
                       "' (the directory is missing or not writable).");
    if (precision > 0)
      out_.precision(precision);
    if (!units.empty() && units.size() != columns_.size())
      throw std::logic_error(
        "CsvWriter '" + file_ + "': " + std::to_string(units.size()) +
        " units for " + std::to_string(columns_.size()) + " columns.");
    std::istringstream lines(comment);
    for (std::string line; std::getline(lines, line);)
      out_ << "# " << line << '\n';
    if (!units.empty())
      out_ << "# units: " << joined(units) << '\n';
    out_ << joined(columns_) << '\n';
  }

  CsvWriter::~CsvWriter()
  {
    if (closed_)
      return;
    if (std::uncaught_exceptions() > uncaught_at_start_)
      {
        out_.close();
        std::remove(part_.c_str());
        return;
      }
    try
      {
        close();
      }
    catch (...)
      {
        // a destructor must not throw; the part file stays for inspection
      }
  }

  void CsvWriter::row_of(const std::vector<double> &cells)
  {
    std::ostringstream line;
    line.precision(out_.precision());
    for (std::size_t k = 0; k < cells.size(); ++k)
      line << (k == 0 ? "" : ",") << cells[k];
    add_row(line.str(), cells.size());
  }

  void CsvWriter::add_row(const std::string &line, const std::size_t n_cells)
  {
    if (n_cells != columns_.size())
      throw std::logic_error("CsvWriter '" + file_ + "': row " +
                             std::to_string(n_rows_ + 1) + " has " +
                             std::to_string(n_cells) + " cells for " +
                             std::to_string(columns_.size()) + " columns.");
    out_ << line << '\n';
    ++n_rows_;
  }

  void CsvWriter::close()
  {
    if (closed_)
      return;
    closed_ = true;
    out_.close();
    if (!out_)
      throw InputError("writing '" + part_ + "' failed (disk full?).");
    if (std::rename(part_.c_str(), file_.c_str()) != 0)
      throw InputError("cannot rename '" + part_ + "' to '" + file_ + "'.");
  }
} // namespace torshear
