#ifndef TORSHEAR_COMMON_DEFAULT_TEXT_H
#define TORSHEAR_COMMON_DEFAULT_TEXT_H

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace torshear
{
  /**
   * @brief The .prm text of a parameter struct's default, so that a default
   * is written once, in the struct's initialiser, and declared from it:
   * `prm.declare_entry("cap mass", default_text(d.cap_mass), ...)` with `d`
   * a default-constructed struct. Whole numbers below 1e7 as integers
   * ("2500"), others in the shortest form that reads back to the same
   * double ("0.0235", "6.3e+10").
   */
  std::string default_text(double value);
  std::string default_text(unsigned int value);
  std::string default_text(int value);
  std::string default_text(std::uint64_t value);
  std::string default_text(bool value);
  std::string default_text(const std::string &value);
  /** @brief "a, b, c" */
  std::string default_text(const std::vector<double> &values);
  std::string default_text(const std::array<double, 3> &values);
  /** @brief "a, b, c" */
  std::string default_text(const std::vector<std::string> &values);
  /** @brief "1, 2, 3" */
  std::string default_text(const std::vector<unsigned int> &values);
} // namespace torshear

#endif
