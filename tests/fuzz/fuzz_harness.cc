#include "fuzz_harness.h"

#include "common/errors.h"

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace torshear::fuzz
{
  namespace fs = std::filesystem;

  namespace
  {
    char running[256] = "";

    void on_alarm(int)
    {
      const char head[] = "fuzz_readers: hang (over 30 s) in ";
      [[maybe_unused]] auto a = write(2, head, sizeof(head) - 1);
      [[maybe_unused]] auto b = write(2, running, std::strlen(running));
      [[maybe_unused]] auto c = write(2, "\n", 1);
      _exit(1);
    }

    bool names_its_input(const std::string &message, const std::string &path)
    {
      return message.find(fs::path(path).filename().string()) !=
               std::string::npos ||
             message.find("line") != std::string::npos ||
             message.find('\'') != std::string::npos;
    }
  } // namespace

  Harness::Harness(const std::string &work_directory)
    : work_(work_directory)
    , case_dir_(work_directory + "/input")
  {
    fs::remove_all(case_dir_);
    fs::remove_all(work_ + "/defects");
    fs::create_directories(case_dir_);
    std::signal(SIGALRM, on_alarm);
  }

  void Harness::feed(const std::string &reader, const std::string &file_name,
                     const std::string &content, const Reader &read)
  {
    feed_prepared(
      reader, file_name, content, [](const std::string &) { return ""; }, read);
  }

  void Harness::feed_prepared(
    const std::string &reader, const std::string &file_name,
    const std::string &content,
    const std::function<std::string(const std::string &)> &prepare,
    const Reader &read)
  {
    const std::string path = case_dir_ + "/" + file_name;
    {
      std::ofstream f(path, std::ios::binary);
      f.write(content.data(), static_cast<std::streamsize>(content.size()));
    }
    const std::string what = prepare(path);
    judge(reader, path, what, read);
    fs::remove(path);
  }

  void Harness::require_read(const std::string &reader,
                             const std::string &file_name,
                             const std::string &content, const Reader &read)
  {
    const std::string path = case_dir_ + "/" + file_name;
    {
      std::ofstream f(path, std::ios::binary);
      f.write(content.data(), static_cast<std::streamsize>(content.size()));
    }
    try
      {
        read(path);
      }
    catch (const std::exception &e)
      {
        defect(reader, path, std::string("the unmutated seed: ") + e.what());
      }
    fs::remove(path);
  }

  void Harness::judge(const std::string &reader, const std::string &path,
                      const std::string &what, const Reader &read)
  {
    auto &c = counts_[reader];
    ++c.inputs;
    ++n_;
    std::snprintf(running, sizeof(running), "%s, input %u", reader.c_str(),
                  c.inputs);
    alarm(30);
    try
      {
        read(path);
        ++c.read;
      }
    catch (const InputError &e)
      {
        if (names_its_input(e.what(), path))
          ++c.rejected;
        else
          defect(reader, path,
                 what +
                   ": a rejection naming no file, line or entry: " + e.what());
      }
    catch (const std::exception &e)
      {
        defect(reader, path, what + ": not an InputError: " + e.what());
      }
    catch (...)
      {
        defect(reader, path, what + ": an exception of unknown type");
      }
    alarm(0);
    for (const auto &entry : fs::directory_iterator(case_dir_))
      if (entry.path().filename() != fs::path(path).filename())
        {
          defect(reader, path,
                 what + ": left behind " + entry.path().filename().string());
          fs::remove_all(entry.path());
        }
  }

  void Harness::defect(const std::string &reader, const std::string &path,
                       const std::string &what)
  {
    auto &c = counts_[reader];
    ++c.defects;
    if (c.defects > 5)
      return; // the first five of each reader are kept and printed
    const fs::path keep =
      fs::path(work_) / "defects" /
      (std::to_string(n_) + "_" + fs::path(path).filename().string());
    fs::create_directories(keep.parent_path());
    fs::copy_file(path, keep, fs::copy_options::overwrite_existing);
    std::fprintf(stderr, "DEFECT %s (input kept as %s): %s\n", reader.c_str(),
                 keep.c_str(), what.substr(0, 600).c_str());
  }

  int Harness::report(std::ostream &out) const
  {
    unsigned int total = 0, defects = 0;
    out << "reader | inputs | read | rejected (InputError naming the input) "
           "| defects\n";
    for (const auto &[reader, c] : counts_)
      {
        out << reader << " | " << c.inputs << " | " << c.read << " | "
            << c.rejected << " | " << c.defects << "\n";
        total += c.inputs;
        defects += c.defects;
      }
    out << "all | " << total << " | | | " << defects << "\n";
    return defects == 0 ? 0 : 1;
  }
} // namespace torshear::fuzz
