#include "coupling/process_pool.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

namespace torshear::coupling
{
  namespace
  {
    // the parent's environment with `extra` set (replacing the same names)
    std::vector<std::string>
    child_environment(const std::map<std::string, std::string> &extra)
    {
      std::vector<std::string> env;
      for (char **e = environ; e != nullptr && *e != nullptr; ++e)
        {
          const std::string s(*e);
          const std::string name = s.substr(0, s.find('='));
          if (extra.count(name) == 0)
            env.push_back(s);
        }
      for (const auto &[name, value] : extra)
        env.push_back(name + "=" + value);
      return env;
    }

    std::vector<char *> pointers(std::vector<std::string> &v)
    {
      std::vector<char *> p;
      for (auto &s : v)
        p.push_back(s.data());
      p.push_back(nullptr);
      return p;
    }

    pid_t spawn(const ChildJob &job, std::vector<std::string> env)
    {
      std::vector<std::string> args = job.argv;
      if (args.empty())
        return -1;
      posix_spawn_file_actions_t actions;
      posix_spawn_file_actions_init(&actions);
      posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO,
                                       job.log_file.c_str(),
                                       O_WRONLY | O_CREAT | O_APPEND, 0644);
      posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
      posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null",
                                       O_RDONLY, 0);
      pid_t pid = -1;
      auto argp = pointers(args);
      auto envp = pointers(env);
      const int rc = posix_spawn(&pid, args.front().c_str(), &actions, nullptr,
                                 argp.data(), envp.data());
      posix_spawn_file_actions_destroy(&actions);
      return rc == 0 ? pid : -1;
    }
  } // namespace

  std::vector<int> run_process_pool(const std::vector<ChildJob> &jobs,
                                    const unsigned int parallel,
                                    const std::map<std::string, std::string> &environment,
                                    std::ostream &log)
  {
    using clock = std::chrono::steady_clock;
    const auto env = child_environment(environment);
    std::vector<int> status(jobs.size(), -1);
    std::map<pid_t, std::pair<std::size_t, clock::time_point>> running;
    const auto t0 = clock::now();
    std::size_t next = 0, done = 0;
    const unsigned int width = parallel == 0 ? 1 : parallel;
    while (done < jobs.size())
      {
        while (next < jobs.size() && running.size() < width)
          {
            const pid_t pid = spawn(jobs[next], env);
            if (pid < 0)
              {
                log << "[pool] " << jobs[next].label
                    << ": could not be started (" << std::strerror(errno)
                    << ")" << std::endl;
                ++done;
              }
            else
              running[pid] = {next, clock::now()};
            ++next;
          }
        if (running.empty())
          continue;
        int ws = 0;
        const pid_t pid = waitpid(-1, &ws, 0);
        const auto it = running.find(pid);
        if (pid < 0 || it == running.end())
          {
            if (pid < 0 && errno == ECHILD)
              break;
            continue;
          }
        const std::size_t k = it->second.first;
        const double s =
          std::chrono::duration<double>(clock::now() - it->second.second).count();
        running.erase(it);
        status[k] = WIFEXITED(ws) ? WEXITSTATUS(ws) : -1;
        ++done;
        const double elapsed =
          std::chrono::duration<double>(clock::now() - t0).count();
        log << "[pool] " << jobs[k].label << ": "
            << (status[k] == 0 ? "done" : "FAILED (exit " +
                                            std::to_string(status[k]) + ", its "
                                            "log: " + jobs[k].log_file + ")")
            << " in " << static_cast<long>(s) << " s; " << done << " of "
            << jobs.size() << " finished, ETA "
            << static_cast<long>(elapsed / done * (jobs.size() - done)) << " s"
            << std::endl;
      }
    return status;
  }
} // namespace torshear::coupling
