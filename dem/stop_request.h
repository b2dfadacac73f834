#ifndef TORSHEAR_DEM_STOP_REQUEST_H
#define TORSHEAR_DEM_STOP_REQUEST_H

#include <stdexcept>
#include <string>

namespace torshear::dem
{
  /**
   * @brief Makes SIGTERM and SIGINT (a batch system's time limit, Ctrl-C)
   * a request to stop: the stepping loop writes its checkpoint at the end
   * of the step it is in and throws Interrupted, so that the run continues
   * with --resume / --restart where it stopped. Installed by the commands
   * that step a solver in this process (dem, run, specimen); a second
   * signal while the checkpoint is written is ignored.
   */
  void install_stop_handlers();

  /** @brief The signal number received, 0 if none. */
  int stop_signal() noexcept;

  /** @brief Forgets a received signal (tests). */
  void clear_stop_request() noexcept;

  /** @brief For tests: acts as if `signal` had been received. */
  void request_stop(int signal) noexcept;

  /**
   * @brief Thrown by the stepping loop after it wrote its checkpoint on a
   * stop request; the application exits with 128 + signal.
   */
  class Interrupted : public std::runtime_error
  {
  public:
    Interrupted(const std::string &message, int signal)
      : std::runtime_error(message)
      , signal_(signal)
    {}
    int signal() const noexcept { return signal_; }

  private:
    int signal_;
  };
} // namespace torshear::dem

#endif
