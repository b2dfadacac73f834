#ifndef TORSHEAR_COMMON_VERSION_H
#define TORSHEAR_COMMON_VERSION_H

namespace torshear
{
  /** @brief The project version of CMakeLists.txt ("0.1.0"). */
  const char *version();
} // namespace torshear

#endif
