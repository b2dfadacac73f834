#ifndef TORSHEAR_COMMON_KEYWORDS_H
#define TORSHEAR_COMMON_KEYWORDS_H

#include "common/errors.h"

#include <array>
#include <cstddef>
#include <string>

namespace torshear
{
  /** @brief One .prm keyword of an option and the enum value it selects. */
  template <class Enum>
  struct Keyword
  {
    Enum value;
    const char *text;
  };

  /**
   * @brief A typed option's keywords, written once: the pattern of its
   * Selection, the enum a keyword selects at parse time and the keyword of
   * a value (for the default and for reports). E.g.
   * `constexpr KeywordTable<PlantedFrom, 2> planted_from_keywords{{
   *    {PlantedFrom::baseline, "baseline"},
   *    {PlantedFrom::range_low, "range low"}}};`
   */
  template <class Enum, std::size_t N>
  using KeywordTable = std::array<Keyword<Enum>, N>;

  /** @brief "a|b|c": the pattern of a dealii::Patterns::Selection. */
  template <class Enum, std::size_t N>
  std::string selection_pattern(const KeywordTable<Enum, N> &table)
  {
    std::string s;
    for (const auto &k : table)
      s += (s.empty() ? "" : "|") + std::string(k.text);
    return s;
  }

  /** @brief The keyword of a value. */
  template <class Enum, std::size_t N>
  const char *keyword_of(const KeywordTable<Enum, N> &table, const Enum value)
  {
    for (const auto &k : table)
      if (k.value == value)
        return k.text;
    return "?";
  }

  /**
   * @brief The value a keyword selects; InputError naming the entry, the
   * keyword and the allowed ones.
   */
  template <class Enum, std::size_t N>
  Enum from_keyword(const KeywordTable<Enum, N> &table, const std::string &text,
                    const std::string &entry)
  {
    for (const auto &k : table)
      if (text == k.text)
        return k.value;
    throw InputError("'" + entry + "' = '" + text + "' is not one of " +
                     selection_pattern(table) + ".");
  }
} // namespace torshear

#endif
