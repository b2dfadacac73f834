#ifndef TORSHEAR_TESTS_FUZZ_MUTATOR_H
#define TORSHEAR_TESTS_FUZZ_MUTATOR_H

#include <cstdint>
#include <random>
#include <string>

namespace torshear::fuzz
{
  /**
   * @brief Mutations of a text input from a fixed seed: byte flips,
   * deletions, truncation, duplicated, dropped and swapped lines, numbers
   * replaced by extreme or malformed values, inserted garbage (separators,
   * quotes, NUL, very long tokens). One to three per input.
   */
  class TextMutator
  {
  public:
    explicit TextMutator(const std::uint64_t seed)
      : rng_(seed)
    {}

    std::string mutate(const std::string &text);

  private:
    std::size_t below(std::size_t n);
    void flip_byte(std::string &s);
    void erase_range(std::string &s);
    void truncate(std::string &s);
    void edit_line(std::string &s);
    void replace_number(std::string &s);
    void insert_garbage(std::string &s);

    std::mt19937_64 rng_;
  };

  /** @brief The file cut at a random length. */
  std::string truncate_bytes(const std::string &bytes, std::mt19937_64 &rng);

  /** @brief 1-8 bytes at random places each xor'ed with a nonzero byte. */
  std::string flip_bytes(const std::string &bytes, std::mt19937_64 &rng);
} // namespace torshear::fuzz

#endif
