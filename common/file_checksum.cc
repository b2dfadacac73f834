#include "common/file_checksum.h"

#include <boost/crc.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace torshear::file_checksum
{
  namespace
  {
    constexpr char magic[] = "torshear crc32 "; // 15 characters

    /** The CRC-32 of the first `n` bytes of `in`; false on a short read. */
    bool crc_of(std::ifstream &in, std::size_t n, std::uint32_t &crc)
    {
      boost::crc_32_type c;
      std::vector<char> buffer(1 << 20);
      in.seekg(0);
      while (n > 0)
        {
          const std::size_t chunk = std::min(n, buffer.size());
          if (!in.read(buffer.data(), static_cast<std::streamsize>(chunk)))
            return false;
          c.process_bytes(buffer.data(), chunk);
          n -= chunk;
        }
      crc = c.checksum();
      return true;
    }

    std::string hex(const std::uint32_t v)
    {
      char s[9];
      std::snprintf(s, sizeof s, "%08x", static_cast<unsigned int>(v));
      return s;
    }
  } // namespace

  void append(const std::string &file)
  {
    std::uint32_t crc = 0;
    {
      std::ifstream in(file, std::ios::binary | std::ios::ate);
      const auto size = static_cast<std::size_t>(in.tellg());
      if (!in || !crc_of(in, size, crc))
        throw std::runtime_error("cannot read back '" + file +
                                 "' to checksum it");
    }
    std::ofstream out(file, std::ios::binary | std::ios::app);
    out << magic << hex(crc) << '\n';
    if (!out.flush())
      throw std::runtime_error("cannot append the checksum to '" + file + "'");
  }

  Status verify(const std::string &file, std::string &message)
  {
    std::ifstream in(file, std::ios::binary | std::ios::ate);
    if (!in)
      {
        message = "it cannot be read";
        return Status::damaged;
      }
    const auto size = static_cast<std::size_t>(in.tellg());
    if (size < trailer_size)
      return Status::absent;
    char trailer[trailer_size];
    in.seekg(static_cast<std::streamoff>(size - trailer_size));
    if (!in.read(trailer, trailer_size))
      {
        message = "its last bytes cannot be read";
        return Status::damaged;
      }
    const std::size_t m = std::strlen(magic);
    if (std::memcmp(trailer, magic, m) != 0)
      return Status::absent;
    const std::string stored(trailer + m, 8);
    std::uint32_t crc = 0;
    if (!crc_of(in, size - trailer_size, crc))
      {
        message = "it cannot be read to its end";
        return Status::damaged;
      }
    if (stored + '\n' == std::string(trailer + m, 9) && stored == hex(crc))
      return Status::valid;
    message = "its stored CRC-32 is '" + stored + "', its bytes give " +
              hex(crc) + ": it was changed after it was written";
    return Status::damaged;
  }
} // namespace torshear::file_checksum
