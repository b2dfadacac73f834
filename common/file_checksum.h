#ifndef TORSHEAR_COMMON_FILE_CHECKSUM_H
#define TORSHEAR_COMMON_FILE_CHECKSUM_H

#include <cstddef>
#include <string>

namespace torshear
{
  /**
   * @brief A file's own checksum, kept as a trailer of its last 24 bytes,
   * "torshear crc32 XXXXXXXX\n": the CRC-32 (Boost.CRC, the IEEE 802.3
   * polynomial) of every byte before it. HDF5 ignores bytes past the end
   * of its address space, so a checkpoint with the trailer is still an
   * HDF5 file for every tool (h5py, ParaView); the trailer is checked before
   * HDF5 parses the file, which HDF5 1.10.8 cannot do safely on a damaged
   * object header (docs/theory/checkpoint.md).
   */
  namespace file_checksum
  {
    constexpr std::size_t trailer_size = 24;

    /** @brief Appends the trailer to `file` (closed, fully written). */
    void append(const std::string &file);

    /** @brief The outcome of verify(). */
    enum class Status
    {
      valid,  ///< the trailer matches the bytes before it
      absent, ///< no trailer (a file written before checksums)
      damaged ///< a trailer that does not match: the file was changed
    };

    /**
     * @brief Checks the trailer of `file`; `message` says, for a damaged
     * file, the stored and the computed checksums. A file that cannot be
     * read is `damaged`.
     */
    Status verify(const std::string &file, std::string &message);
  } // namespace file_checksum
} // namespace torshear

#endif
