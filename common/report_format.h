#ifndef TORSHEAR_COMMON_REPORT_FORMAT_H
#define TORSHEAR_COMMON_REPORT_FORMAT_H

#include <cmath>
#include <sstream>
#include <string>

namespace torshear
{
  /** @brief A number for a Markdown table: `precision` digits, "-" if not finite. */
  inline std::string format_number(const double v, const int precision = 4)
  {
    if (!std::isfinite(v))
      return "-";
    std::ostringstream o;
    o.precision(precision);
    o << v;
    return o.str();
  }
} // namespace torshear

#endif
