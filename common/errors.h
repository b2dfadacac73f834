#ifndef TORSHEAR_COMMON_ERRORS_H
#define TORSHEAR_COMMON_ERRORS_H

#include <stdexcept>
#include <string>

namespace torshear
{
  /**
   * @brief A user input that cannot be used: the message names the parameter
   * path, its value, the allowed range and the unit. Applications catch it,
   * print it once and exit with status 2.
   */
  class InputError : public std::runtime_error
  {
  public:
    explicit InputError(const std::string &message)
      : std::runtime_error("InputError: " + message)
    {}
  };

  /**
   * @brief A state that would silently corrupt the physics (non-finite
   * force, overlap larger than a radius); names the step and particle ids.
   */
  class PhysicsError : public std::runtime_error
  {
  public:
    explicit PhysicsError(const std::string &message)
      : std::runtime_error("PhysicsError: " + message)
    {}
  };

  /**
   * @brief Builds the standard out-of-range message,
   * "'path' = value [unit] is outside the allowed range range."
   */
  std::string out_of_range_message(const std::string &path,
                                   const std::string &value,
                                   const std::string &unit,
                                   const std::string &range,
                                   const std::string &hint = "");
} // namespace torshear

#endif
