#ifndef TORSHEAR_FEM_FEM_ERRORS_H
#define TORSHEAR_FEM_FEM_ERRORS_H

#include <stdexcept>
#include <string>

namespace torshear::fem
{
  /**
   * @brief A user input of the continuum model that cannot be used; the
   * message names the parameter path, value, range and unit. (dem and fem
   * never include each other, so fem has its own type; apps catch both and
   * exit with status 2.)
   */
  class FemInputError : public std::runtime_error
  {
  public:
    explicit FemInputError(const std::string &message)
      : std::runtime_error("InputError: " + message)
    {}
  };

  /** @brief Newton failure: load step and residual history in the message. */
  class ConvergenceError : public std::runtime_error
  {
  public:
    explicit ConvergenceError(const std::string &message)
      : std::runtime_error("ConvergenceError: " + message)
    {}
  };
} // namespace torshear::fem

#endif
