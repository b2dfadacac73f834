#include "apps/script_directory.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace torshear::apps
{
  std::string script_directory()
  {
    namespace fs = std::filesystem;
    if (const char *env = std::getenv("TORSHEAR_SCRIPTS"); env && *env)
      return env;
    std::error_code error;
    const fs::path exe = fs::read_symlink("/proc/self/exe", error);
    if (!error)
      {
        const fs::path installed =
          exe.parent_path().parent_path() / "share" / "torshear" / "scripts";
        if (fs::exists(installed / "plot_gap.py", error))
          return installed.string();
      }
    return TORSHEAR_SCRIPT_DIR;
  }
} // namespace torshear::apps
