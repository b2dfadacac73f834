#include "apps/script_directory.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace torshear::apps
{
  namespace
  {
    // env, else <bindir>/../share/torshear/<name> if it holds `marker`,
    // else the source tree's directory
    std::string installed_or(const char *env_name, const std::string &name,
                             const std::string &marker,
                             const std::string &source)
    {
      namespace fs = std::filesystem;
      if (const char *env = std::getenv(env_name); env && *env)
        return env;
      std::error_code error;
      const fs::path exe = fs::read_symlink("/proc/self/exe", error);
      if (!error)
        {
          const fs::path installed =
            exe.parent_path().parent_path() / "share" / "torshear" / name;
          if (fs::exists(installed / marker, error))
            return installed.string();
        }
      return source;
    }
  } // namespace

  std::string script_directory()
  {
    return installed_or("TORSHEAR_SCRIPTS", "scripts", "plot_gap.py",
                        TORSHEAR_SCRIPT_DIR);
  }

  std::string example_directory()
  {
    return installed_or("TORSHEAR_EXAMPLES", "examples", "g1_ts_test.prm",
                        TORSHEAR_EXAMPLE_DIR);
  }
} // namespace torshear::apps
