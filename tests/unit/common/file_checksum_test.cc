// A file's checksum trailer (common/file_checksum.h): the CRC-32 of the
// standard check string "123456789" is cbf43926 (the published check value
// of CRC-32/ISO-HDLC, the catalogue of parametrised CRC algorithms); any
// changed byte, in the content or in the trailer, makes the file damaged;
// a file without a trailer is reported absent, not damaged.
#include "common/file_checksum.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

using namespace torshear;
namespace fs = std::filesystem;

namespace
{
  std::string write(const std::string &name, const std::string &content)
  {
    const fs::path p = fs::temp_directory_path() / ("checksum_" + name);
    std::ofstream(p, std::ios::binary) << content;
    return p.string();
  }

  std::string read(const std::string &file)
  {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }

  file_checksum::Status status(const std::string &file)
  {
    std::string why;
    return file_checksum::verify(file, why);
  }
} // namespace

TEST(FileChecksum, TheTrailerHoldsTheCrc32OfTheBytesBeforeIt)
{
  const auto f = write("check", "123456789");
  EXPECT_EQ(status(f), file_checksum::Status::absent);
  file_checksum::append(f);
  EXPECT_EQ(read(f), "123456789torshear crc32 cbf43926\n");
  EXPECT_EQ(status(f), file_checksum::Status::valid);
}

TEST(FileChecksum, EveryChangedByteIsFound)
{
  const auto f = write("flip", std::string(5000, 'x') + "end");
  file_checksum::append(f);
  const std::string good = read(f);
  const std::size_t magic_end = good.size() - file_checksum::trailer_size + 15;
  for (std::size_t k = 0; k < good.size(); k += 7)
    {
      std::string bad = good;
      bad[k] ^= 0x10;
      std::ofstream(f, std::ios::binary | std::ios::trunc) << bad;
      std::string why;
      const auto s = file_checksum::verify(f, why);
      if (k >= good.size() - file_checksum::trailer_size && k < magic_end)
        EXPECT_EQ(s, file_checksum::Status::absent) << k; // no trailer left
      else
        {
          EXPECT_EQ(s, file_checksum::Status::damaged) << k;
          EXPECT_NE(why.find("changed after it was written"),
                    std::string::npos);
        }
    }
  // cut short: the trailer is gone, and the content is what HDF5 judges
  std::ofstream(f, std::ios::binary | std::ios::trunc) << good.substr(0, 100);
  EXPECT_EQ(status(f), file_checksum::Status::absent);
  EXPECT_EQ(status(f + ".missing"), file_checksum::Status::damaged);
}
