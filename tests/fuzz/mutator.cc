#include "mutator.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <vector>

namespace torshear::fuzz
{
  namespace
  {
    const std::array<const char *, 16> odd_values{
      {"nan", "inf", "-inf", "-1", "0", "1e308", "-1e308", "1e-320", "", "abc",
       "99999999999999999999999", "0x10", "1,2", "\"", "-0", "1e"}};

    const std::array<const char *, 8> garbage{
      {",", ",,,", "\"", "\n", "" /* NUL */, "=", ";", "subsection x\n"}};

    std::vector<std::string> split_lines(const std::string &s)
    {
      std::vector<std::string> lines;
      std::size_t start = 0;
      while (start <= s.size())
        {
          const std::size_t end = s.find('\n', start);
          if (end == std::string::npos)
            {
              lines.push_back(s.substr(start));
              break;
            }
          lines.push_back(s.substr(start, end - start));
          start = end + 1;
        }
      return lines;
    }

    std::string join_lines(const std::vector<std::string> &lines)
    {
      std::string s;
      for (std::size_t k = 0; k < lines.size(); ++k)
        s += lines[k] + (k + 1 < lines.size() ? "\n" : "");
      return s;
    }
  } // namespace

  std::size_t TextMutator::below(const std::size_t n)
  {
    return n == 0 ? 0 : static_cast<std::size_t>(rng_() % n);
  }

  void TextMutator::flip_byte(std::string &s)
  {
    if (!s.empty())
      s[below(s.size())] = static_cast<char>(rng_() & 0xff);
  }

  void TextMutator::erase_range(std::string &s)
  {
    if (s.empty())
      return;
    const std::size_t at = below(s.size());
    s.erase(at, 1 + below(std::min<std::size_t>(64, s.size() - at)));
  }

  void TextMutator::truncate(std::string &s)
  {
    s.resize(below(s.size() + 1));
  }

  void TextMutator::edit_line(std::string &s)
  {
    auto lines = split_lines(s);
    const std::size_t a = below(lines.size()), b = below(lines.size());
    switch (below(3))
      {
        case 0:
          lines.insert(lines.begin() + a, lines[a]);
          break;
        case 1:
          lines.erase(lines.begin() + a);
          break;
        default:
          std::swap(lines[a], lines[b]);
      }
    s = join_lines(lines);
  }

  void TextMutator::replace_number(std::string &s)
  {
    // the start of a number token at a random place
    std::vector<std::size_t> starts;
    for (std::size_t k = 0; k < s.size(); ++k)
      if (std::isdigit(static_cast<unsigned char>(s[k])) &&
          (k == 0 || !std::isalnum(static_cast<unsigned char>(s[k - 1]))))
        starts.push_back(k);
    if (starts.empty())
      return flip_byte(s);
    const std::size_t at = starts[below(starts.size())];
    std::size_t end = at;
    while (end < s.size() &&
           (std::isalnum(static_cast<unsigned char>(s[end])) || s[end] == '.' ||
            s[end] == '-' || s[end] == '+'))
      ++end;
    s.replace(at, end - at, odd_values[below(odd_values.size())]);
  }

  void TextMutator::insert_garbage(std::string &s)
  {
    const std::size_t at = below(s.size() + 1);
    if (below(4) == 0)
      s.insert(at, std::string(1000 + below(100000), 'x'));
    else
      {
        const std::size_t g = below(garbage.size());
        s.insert(at, g == 4 ? std::string("\0", 1) : std::string(garbage[g]));
      }
  }

  std::string TextMutator::mutate(const std::string &text)
  {
    std::string s = text;
    const std::size_t n = 1 + below(3);
    for (std::size_t k = 0; k < n; ++k)
      switch (below(8))
        {
          case 0:
            flip_byte(s);
            break;
          case 1:
            erase_range(s);
            break;
          case 2:
            if (below(4) == 0)
              truncate(s);
            else
              edit_line(s);
            break;
          case 3:
          case 4:
          case 5:
            replace_number(s);
            break;
          case 6:
            edit_line(s);
            break;
          default:
            insert_garbage(s);
        }
    return s;
  }

  std::string truncate_bytes(const std::string &bytes, std::mt19937_64 &rng)
  {
    return bytes.substr(0, bytes.empty() ? 0 : rng() % bytes.size());
  }

  std::string flip_bytes(const std::string &bytes, std::mt19937_64 &rng)
  {
    std::string s = bytes;
    const unsigned int n = 1 + rng() % 8;
    for (unsigned int k = 0; k < n && !s.empty(); ++k)
      s[rng() % s.size()] ^= static_cast<char>(1 + rng() % 255);
    return s;
  }
} // namespace torshear::fuzz
