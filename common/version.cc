#include "common/version.h"

namespace torshear
{
  const char *version()
  {
    return TORSHEAR_VERSION;
  }
} // namespace torshear
