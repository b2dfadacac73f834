#ifndef TORSHEAR_DEM_INDEX_PARTITION_H
#define TORSHEAR_DEM_INDEX_PARTITION_H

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
} // namespace torshear::dem

#endif
