#include "common/csv_table.h"

#include "common/errors.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace torshear
{
  namespace
  {
    std::string trimmed(const std::string &cell)
    {
      const auto first = cell.find_first_not_of(" \t");
      if (first == std::string::npos)
        return "";
      const auto last = cell.find_last_not_of(" \t");
      return cell.substr(first, last - first + 1);
    }

    const char *units_prefix = "# units:";
  } // namespace

  std::vector<std::string> split_csv_line(const std::string &line)
  {
    std::vector<std::string> cells;
    std::size_t start = 0;
    while (true)
      {
        const std::size_t comma = line.find(',', start);
        cells.push_back(trimmed(line.substr(start, comma - start)));
        if (comma == std::string::npos)
          break;
        start = comma + 1;
      }
    return cells;
  }

  CsvTable CsvTable::read(const std::string &file, const LineEnds line_ends)
  {
    std::ifstream in(file, std::ios::binary);
    if (!in)
      throw InputError("cannot open the table '" + file + "'.");
    std::ostringstream text;
    text << in.rdbuf();
    return parse(text.str(), file, line_ends);
  }

  CsvTable CsvTable::parse(const std::string &text, const std::string &source,
                           const LineEnds line_ends)
  {
    CsvTable t;
    t.source_ = source;
    std::istringstream in(text);
    unsigned int line_number = 0;
    for (std::string line; std::getline(in, line);)
      {
        ++line_number;
        const std::string where = source + ":" + std::to_string(line_number);
        if (line_ends == LineEnds::crlf_allowed && !line.empty() &&
            line.back() == '\r')
          line.pop_back();
        if (line.find('\r') != std::string::npos)
          throw InputError(where + ": a carriage return ('\\r'); save the "
                                   "file with Unix line ends.");
        if (line.rfind(units_prefix, 0) == 0)
          t.units_ =
            split_csv_line(line.substr(std::string(units_prefix).size()));
        if (line.empty() || line[0] == '#')
          continue;
        std::vector<std::string> cells = split_csv_line(line);
        if (t.columns_.empty())
          {
            for (std::size_t k = 0; k < cells.size(); ++k)
              {
                bool bad = cells[k].empty();
                for (std::size_t m = 0; m < k; ++m)
                  bad = bad || cells[k] == cells[m];
                if (bad)
                  throw InputError(where + ": column " + std::to_string(k + 1) +
                                   " of the header ('" + cells[k] +
                                   "') is empty or named twice.");
              }
            t.columns_ = std::move(cells);
            t.header_line_ = line_number;
            continue;
          }
        if (cells.size() != t.columns_.size())
          throw InputError(where + ": " + std::to_string(cells.size()) +
                           " cells, the header names " +
                           std::to_string(t.columns_.size()) + " columns.");
        t.rows_.push_back(std::move(cells));
        t.lines_.push_back(line_number);
      }
    if (t.columns_.empty())
      throw InputError(source + ": no header line (the column names).");
    if (!t.units_.empty() && t.units_.size() != t.columns_.size())
      throw InputError(source + ": the units line has " +
                       std::to_string(t.units_.size()) + " entries for " +
                       std::to_string(t.columns_.size()) + " columns.");
    return t;
  }

  bool CsvTable::has_column(const std::string &name) const
  {
    for (const auto &c : columns_)
      if (c == name)
        return true;
    return false;
  }

  std::size_t CsvTable::column(const std::string &name) const
  {
    for (std::size_t k = 0; k < columns_.size(); ++k)
      if (columns_[k] == name)
        return k;
    std::string names;
    for (const auto &c : columns_)
      names += (names.empty() ? "" : ",") + c;
    throw InputError(source_ + ": no column '" + name +
                     "' (its columns: " + names + ").");
  }

  const std::string &CsvTable::text(const std::size_t row,
                                    const std::size_t column) const
  {
    return rows_.at(row).at(column);
  }

  const std::string &CsvTable::text(const std::size_t row,
                                    const std::string &name) const
  {
    return text(row, column(name));
  }

  std::string CsvTable::where(const std::size_t row) const
  {
    return source_ + ":" + std::to_string(lines_.at(row));
  }

  double CsvTable::number(const std::size_t row, const std::size_t column) const
  {
    const std::string &cell = text(row, column);
    char *end = nullptr;
    const double v = std::strtod(cell.c_str(), &end);
    if (cell.empty() || *end != '\0')
      throw InputError(where(row) + ": column '" + columns_[column] + "': '" +
                       cell + "' is not a number.");
    return v;
  }

  double CsvTable::number(const std::size_t row, const std::string &name) const
  {
    return number(row, column(name));
  }

  double CsvTable::finite_number(const std::size_t row,
                                 const std::size_t column) const
  {
    const double v = number(row, column);
    if (!std::isfinite(v))
      throw InputError(where(row) + ": column '" + columns_[column] + "': '" +
                       text(row, column) + "' is not a finite number.");
    return v;
  }

  std::vector<double> CsvTable::numbers(const std::string &name) const
  {
    const std::size_t c = column(name);
    std::vector<double> v(rows_.size());
    for (std::size_t r = 0; r < rows_.size(); ++r)
      v[r] = number(r, c);
    return v;
  }
} // namespace torshear
