#include "common/default_text.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace torshear
{
  std::string default_text(const double value)
  {
    char buffer[32];
    if (value == std::floor(value) && std::abs(value) < 1e7)
      {
        std::snprintf(buffer, sizeof buffer, "%.0f",
                      value); // 2500, not 2.5e+03
        return buffer;
      }
    for (int digits = 1; digits <= 17; ++digits)
      {
        std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
        if (std::strtod(buffer, nullptr) == value)
          break;
      }
    return buffer;
  }

  std::string default_text(const unsigned int value)
  {
    return std::to_string(value);
  }

  std::string default_text(const int value)
  {
    return std::to_string(value);
  }

  std::string default_text(const std::uint64_t value)
  {
    return std::to_string(value);
  }

  std::string default_text(const bool value)
  {
    return value ? "true" : "false";
  }

  std::string default_text(const std::string &value)
  {
    return value;
  }

  std::string default_text(const std::vector<double> &values)
  {
    std::string s;
    for (const double v : values)
      s += (s.empty() ? "" : ", ") + default_text(v);
    return s;
  }

  std::string default_text(const std::vector<std::string> &values)
  {
    std::string s;
    for (const auto &v : values)
      s += (s.empty() ? "" : ", ") + v;
    return s;
  }

  std::string default_text(const std::vector<unsigned int> &values)
  {
    std::string s;
    for (const unsigned int v : values)
      s += (s.empty() ? "" : ", ") + std::to_string(v);
    return s;
  }

  std::string default_text(const std::array<double, 3> &values)
  {
    return default_text(std::vector<double>(values.begin(), values.end()));
  }
} // namespace torshear
