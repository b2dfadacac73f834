#ifndef TORSHEAR_FEM_FEM_ERRORS_H
#define TORSHEAR_FEM_FEM_ERRORS_H

#include <stdexcept>
#include <string>

namespace torshear::fem
{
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
