#include "common/version.h"

#include <omp.h>

namespace torshear
{
  const char *version()
  {
    return TORSHEAR_VERSION;
  }

  const char *git_commit()
  {
    return TORSHEAR_GIT_COMMIT;
  }

  const char *build_flags()
  {
    return TORSHEAR_BUILD_FLAGS;
  }

  std::string build_provenance()
  {
    return std::string("torshear ") + version() + ", commit " + git_commit() +
           ", " + build_flags();
  }

  std::string provenance(const unsigned int threads,
                         const unsigned int mpi_ranks)
  {
    const unsigned int n =
      threads > 0 ? threads : static_cast<unsigned int>(omp_get_max_threads());
    return build_provenance() + ", " + std::to_string(n) +
           (n == 1 ? " thread, " : " threads, ") + std::to_string(mpi_ranks) +
           (mpi_ranks == 1 ? " MPI rank" : " MPI ranks");
  }
} // namespace torshear
