#ifndef TORSHEAR_TESTS_FUZZ_FUZZ_HARNESS_H
#define TORSHEAR_TESTS_FUZZ_FUZZ_HARNESS_H

#include <functional>
#include <map>
#include <ostream>
#include <string>

namespace torshear::fuzz
{
  /**
   * @brief Runs one reader on one input in an empty directory of its own
   * and judges the outcome: read, or rejected with an InputError naming the
   * file, a line or an entry (a quoted name); every other outcome, and any
   * file left beside the input, is a defect (its input is kept in
   * WORK/defects/ for reproduction). A reader that runs over 30 s ends the
   * process (a hang).
   */
  class Harness
  {
  public:
    explicit Harness(const std::string &work_directory);

    using Reader = std::function<void(const std::string &)>;

    void feed(const std::string &reader, const std::string &file_name,
              const std::string &content, const Reader &read);

    /** The same, the input written, then changed by `prepare` in place
     * (which returns a description of the change). */
    void feed_prepared(
      const std::string &reader, const std::string &file_name,
      const std::string &content,
      const std::function<std::string(const std::string &)> &prepare,
      const Reader &read);

    /** @brief The unmutated seed must be read (else the fuzzing would
     * only exercise the rejections): a defect otherwise. */
    void require_read(const std::string &reader, const std::string &file_name,
                      const std::string &content, const Reader &read);

    /** @brief The counts per reader; 0 if no defect, else 1. */
    int report(std::ostream &out) const;

  private:
    struct Counts
    {
      unsigned int inputs = 0, read = 0, rejected = 0, defects = 0;
    };

    void judge(const std::string &reader, const std::string &path,
               const std::string &what, const Reader &read);
    void defect(const std::string &reader, const std::string &path,
                const std::string &what);

    std::string work_;
    std::string case_dir_;
    std::map<std::string, Counts> counts_;
    unsigned int n_ = 0;
  };
} // namespace torshear::fuzz

#endif
