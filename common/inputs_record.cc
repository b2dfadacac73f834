#include "common/inputs_record.h"

#include "common/errors.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <sstream>

namespace torshear
{
  namespace
  {
    std::string exact(const double v)
    {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "%.17g", v);
      return buffer;
    }
  } // namespace

  void InputsRecord::set(const std::string &entry, const std::string &value)
  {
    entries_[entry] = value;
  }

  void InputsRecord::add(const std::string &entry, const double value)
  {
    set(entry, exact(value));
  }

  void InputsRecord::add(const std::string &entry, const unsigned long value)
  {
    set(entry, std::to_string(value));
  }

  void InputsRecord::add(const std::string &entry, const bool value)
  {
    set(entry, value ? "true" : "false");
  }

  void InputsRecord::add(const std::string &entry, const std::string &value)
  {
    // one line per entry: a line break in a value is stored escaped
    std::string v;
    for (const char c : value)
      v += c == '\n' ? std::string("\\n") : std::string(1, c);
    set(entry, v);
  }

  void InputsRecord::add(const std::string &entry,
                         const std::vector<double> &values)
  {
    std::string v;
    for (const double x : values)
      v += (v.empty() ? "" : ", ") + exact(x);
    set(entry, v);
  }

  void InputsRecord::merge(const InputsRecord &other)
  {
    for (const auto &[entry, value] : other.entries_)
      set(entry, value);
  }

  std::string InputsRecord::text() const
  {
    std::string t;
    for (const auto &[entry, value] : entries_)
      t += entry + " = " + value + "\n";
    return t;
  }

  InputsRecord InputsRecord::parse(const std::string &text,
                                   const std::string &where)
  {
    InputsRecord r;
    std::istringstream in(text);
    std::string line;
    unsigned int number = 0;
    while (std::getline(in, line))
      {
        ++number;
        if (line.empty())
          continue;
        const auto eq = line.find(" = ");
        const std::string at = where + ", inputs record line " +
                               std::to_string(number) + ": '" + line + "'";
        if (eq == std::string::npos || eq == 0)
          throw InputError(at + " is not 'entry = value'.");
        const std::string entry = line.substr(0, eq);
        if (r.entries_.count(entry) != 0)
          throw InputError(at + ": the entry is given twice.");
        r.entries_[entry] = line.substr(eq + 3);
      }
    return r;
  }

  std::string text_hash(const std::string &text)
  {
    std::uint64_t h = 14695981039346656037ull;
    for (const char c : text)
      {
        h ^= static_cast<unsigned char>(c);
        h *= 1099511628211ull;
      }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx",
                  static_cast<unsigned long long>(h));
    return hex;
  }

  std::vector<RecordDifference> differences(const InputsRecord &cached,
                                            const InputsRecord &requested)
  {
    std::vector<RecordDifference> d;
    const auto &a = cached.entries();
    const auto &b = requested.entries();
    for (const auto &[entry, value] : a)
      {
        const auto it = b.find(entry);
        if (it == b.end())
          d.push_back({entry, value, "(absent)"});
        else if (it->second != value)
          d.push_back({entry, value, it->second});
      }
    for (const auto &[entry, value] : b)
      if (a.count(entry) == 0)
        d.push_back({entry, "(absent)", value});
    std::sort(d.begin(), d.end(),
              [](const RecordDifference &x, const RecordDifference &y) {
                return x.entry < y.entry;
              });
    return d;
  }

  std::string describe(const std::vector<RecordDifference> &d,
                       const std::size_t max_lines)
  {
    std::string s;
    for (std::size_t k = 0; k < d.size() && k < max_lines; ++k)
      s +=
        "  " + d[k].entry + ": " + d[k].cached + " -> " + d[k].requested + "\n";
    if (d.size() > max_lines)
      s += "  ... and " + std::to_string(d.size() - max_lines) + " more\n";
    return s;
  }
} // namespace torshear
