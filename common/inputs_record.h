#ifndef TORSHEAR_COMMON_INPUTS_RECORD_H
#define TORSHEAR_COMMON_INPUTS_RECORD_H

#include <map>
#include <string>
#include <vector>

namespace torshear
{
  /**
   * @brief The inputs a cached result (a specimen checkpoint, a finished
   * twist) was made from: every parameter that shapes it, by its .prm path
   * ("specimen/confining pressure"), with its value written exactly (17
   * significant digits), plus the code version. Stored in the result and
   * compared before the result is reused (docs/theory/checkpoint.md,
   * "Reusing a cached state").
   */
  class InputsRecord
  {
  public:
    void add(const std::string &entry, double value);
    void add(const std::string &entry, unsigned long value);
    void add(const std::string &entry, unsigned int value)
    {
      add(entry, static_cast<unsigned long>(value));
    }
    void add(const std::string &entry, bool value);
    void add(const std::string &entry, const std::string &value);
    void add(const std::string &entry, const char *value)
    {
      add(entry, std::string(value));
    }
    void add(const std::string &entry, const std::vector<double> &values);

    /** @brief Adds every entry of `other` (its value wins on a clash). */
    void merge(const InputsRecord &other);

    /** @brief "entry = value" lines in path order. */
    std::string text() const;

    /**
     * @brief Reads text(); InputError naming `where` and the line for a
     * line without " = " or an entry given twice.
     */
    static InputsRecord parse(const std::string &text,
                              const std::string &where);

    bool empty() const { return entries_.empty(); }
    const std::map<std::string, std::string> &entries() const
    {
      return entries_;
    }

  private:
    void set(const std::string &entry, const std::string &value);
    std::map<std::string, std::string> entries_;
  };

  /** @brief One entry whose cached and requested values differ. */
  struct RecordDifference
  {
    std::string entry;
    std::string cached;    ///< "(absent)" when the cached record lacks it
    std::string requested; ///< "(absent)" when the request lacks it
  };

  /** @brief FNV-1a 64-bit hash of a text, 16 hexadecimal digits. */
  std::string text_hash(const std::string &text);

  /** @brief The entries that differ, in path order. */
  std::vector<RecordDifference> differences(const InputsRecord &cached,
                                            const InputsRecord &requested);

  /**
   * @brief "  entry: cached -> requested" lines, at most `max_lines` (and
   * how many more).
   */
  std::string describe(const std::vector<RecordDifference> &d,
                       std::size_t max_lines = 20);
} // namespace torshear

#endif
