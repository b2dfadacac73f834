#ifndef TORSHEAR_DEM_INDEX_PARTITION_H
#define TORSHEAR_DEM_INDEX_PARTITION_H

#include <omp.h>

#include <algorithm>

namespace torshear::dem
{
  /** @brief Half-open range [begin, end) of particle indices. */
  struct IndexRange
  {
    unsigned int begin = 0;
    unsigned int end = 0;
  };

  /**
   * @brief Block k of [0, n) cut into n_parts contiguous blocks, the first
   * n % n_parts of them one index longer: the split OpenMP's static schedule
   * makes of n iterations over n_parts threads. A force sum done block by
   * block in block order is therefore the same whatever threads run the
   * blocks (docs/theory/time_integration.md, "Force partitions").
   * @pre n_parts > 0 and k < n_parts
   */
  inline IndexRange partition_range(const unsigned int n,
                                    const unsigned int n_parts,
                                    const unsigned int k)
  {
    const unsigned int q = n / n_parts;
    const unsigned int r = n % n_parts;
    IndexRange range;
    range.begin = k * q + (k < r ? k : r);
    range.end = range.begin + q + (k < r ? 1u : 0u);
    return range;
  }

  /**
   * @brief Calls body(part, range) for every block of [0, n) cut into
   * n_parts (partition_range), the blocks shared among at most n_threads
   * threads (thread t takes blocks t, t + team, ...). Whatever a block sums
   * into storage of its own is the same for any number of threads.
   */
  template <class Body>
  void for_each_partition(const unsigned int n, const unsigned int n_parts,
                          const unsigned int n_threads, Body &&body)
  {
#pragma omp parallel num_threads(std::max(1u, std::min(n_threads, n_parts)))
    {
      const unsigned int team =
        static_cast<unsigned int>(omp_get_num_threads());
      for (unsigned int part = static_cast<unsigned int>(omp_get_thread_num());
           part < n_parts; part += team)
        body(part, partition_range(n, n_parts, part));
    }
  }
} // namespace torshear::dem

#endif
