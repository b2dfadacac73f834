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
    std::vector<bool> started(jobs.size(), false), finished(jobs.size(), false);
    std::size_t done = 0;
    const unsigned int width = parallel == 0 ? 1 : parallel;
    // a job can start when its `after` finished well; it never can if that
    // failed (it is then counted as not started)
    const auto ready = [&](const std::size_t k) {
      const int a = jobs[k].after;
      return a < 0 || (finished[a] && status[a] == 0);
    };
    const auto blocked = [&](const std::size_t k) {
      const int a = jobs[k].after;
      return a >= 0 && static_cast<std::size_t>(a) < jobs.size() &&
             finished[a] && status[a] != 0;
    };
    while (done < jobs.size())
      {
        for (std::size_t k = 0; k < jobs.size() && running.size() < width; ++k)
          {
            if (started[k])
              continue;
            if (blocked(k) || (jobs[k].after >= 0 &&
                               static_cast<std::size_t>(jobs[k].after) >= jobs.size()))
              {
                started[k] = finished[k] = true;
                ++done;
                log << "[pool] " << jobs[k].label
                    << ": not started (the run it needs failed)" << std::endl;
                continue;
              }
            if (!ready(k))
              continue;
            started[k] = true;
            const pid_t pid = spawn(jobs[k], env);
            if (pid < 0)
              {
                log << "[pool] " << jobs[k].label
                    << ": could not be started (" << std::strerror(errno)
                    << ")" << std::endl;
                finished[k] = true;
                ++done;
              }
            else
              running[pid] = {k, clock::now()};
          }
        if (running.empty())
          {
            // nothing runs and nothing could start: what is left waits for
            // a job that never comes (an `after` of its own or a later one)
            for (std::size_t k = 0; k < jobs.size(); ++k)
              if (!started[k])
                {
                  started[k] = finished[k] = true;
                  ++done;
                  log << "[pool] " << jobs[k].label
                      << ": not started (waits for a job that cannot run "
                         "before it)" << std::endl;
                }
            break;
          }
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
        finished[k] = true;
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
