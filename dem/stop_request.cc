#include "dem/stop_request.h"

#include <csignal>

namespace torshear::dem
{
  namespace
  {
    volatile std::sig_atomic_t received = 0;

    extern "C" void on_stop_signal(int signal)
    {
      if (received == 0)
        received = signal;
    }
  } // namespace

  void install_stop_handlers()
  {
    std::signal(SIGTERM, on_stop_signal);
    std::signal(SIGINT, on_stop_signal);
  }

  int stop_signal() noexcept
  {
    return received;
  }

  void clear_stop_request() noexcept
  {
    received = 0;
  }

  void request_stop(const int signal) noexcept
  {
    received = signal;
  }
} // namespace torshear::dem
