#include "common/process_pool.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

namespace torshear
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

  namespace
  {
    using pool_clock = std::chrono::steady_clock;

    /** The jobs' states while the pool runs. */
    struct PoolState
    {
      const std::vector<ChildJob> &jobs;
      std::ostream &log;
      std::vector<int> status;
      std::vector<bool> started, finished;
      std::map<pid_t, std::pair<std::size_t, pool_clock::time_point>> running;
      std::size_t done = 0;
      pool_clock::time_point t0 = pool_clock::now();

      PoolState(const std::vector<ChildJob> &j, std::ostream &l)
        : jobs(j)
        , log(l)
        , status(j.size(), -1)
        , started(j.size(), false)
        , finished(j.size(), false)
      {}

      // a job can start when its `after` finished well; it never can if
      // that failed (it is then counted as not started)
      bool ready(const std::size_t k) const
      {
        const int a = jobs[k].after;
        return a < 0 || (finished[a] && status[a] == 0);
      }

      bool blocked(const std::size_t k) const
      {
        const int a = jobs[k].after;
        return a >= 0 && static_cast<std::size_t>(a) < jobs.size() &&
               finished[a] && status[a] != 0;
      }

      void give_up(const std::size_t k, const std::string &why)
      {
        started[k] = finished[k] = true;
        ++done;
        log << "[pool] " << jobs[k].label << ": " << why << std::endl;
      }

      // starts what may start, up to `width` running
      void start_ready(const unsigned int width,
                       const std::vector<std::string> &env)
      {
        for (std::size_t k = 0; k < jobs.size() && running.size() < width; ++k)
          {
            if (started[k])
              continue;
            if (blocked(k) ||
                (jobs[k].after >= 0 &&
                 static_cast<std::size_t>(jobs[k].after) >= jobs.size()))
              {
                give_up(k, "not started (the run it needs failed)");
                continue;
              }
            if (!ready(k))
              continue;
            started[k] = true;
            const pid_t pid = spawn(jobs[k], env);
            if (pid < 0)
              {
                log << "[pool] " << jobs[k].label << ": could not be started ("
                    << std::strerror(errno) << ")" << std::endl;
                finished[k] = true;
                ++done;
              }
            else
              running[pid] = {k, pool_clock::now()};
          }
      }

      // nothing runs and nothing could start: what is left waits for a job
      // that never comes (an `after` of its own or a later one)
      void drop_the_rest()
      {
        for (std::size_t k = 0; k < jobs.size(); ++k)
          if (!started[k])
            give_up(k, "not started (waits for a job that cannot run "
                       "before it)");
      }

      // waits for one child; false when there is none left to wait for
      bool wait_one()
      {
        int ws = 0;
        const pid_t pid = waitpid(-1, &ws, 0);
        const auto it = running.find(pid);
        if (pid < 0 || it == running.end())
          return !(pid < 0 && errno == ECHILD);
        const std::size_t k = it->second.first;
        const double s =
          std::chrono::duration<double>(pool_clock::now() - it->second.second)
            .count();
        running.erase(it);
        status[k] = WIFEXITED(ws) ? WEXITSTATUS(ws) : -1;
        finished[k] = true;
        ++done;
        const double elapsed =
          std::chrono::duration<double>(pool_clock::now() - t0).count();
        log << "[pool] " << jobs[k].label << ": "
            << (status[k] == 0 ? "done" :
                                 "FAILED (exit " + std::to_string(status[k]) +
                                   ", its "
                                   "log: " +
                                   jobs[k].log_file + ")")
            << " in " << static_cast<long>(s) << " s; " << done << " of "
            << jobs.size() << " finished, ETA "
            << static_cast<long>(elapsed / done * (jobs.size() - done)) << " s"
            << std::endl;
        return true;
      }
    };
  } // namespace

  std::vector<int> run_process_pool(
    const std::vector<ChildJob> &jobs, const unsigned int parallel,
    const std::map<std::string, std::string> &environment, std::ostream &log)
  {
    const auto env = child_environment(environment);
    PoolState pool(jobs, log);
    const unsigned int width = parallel == 0 ? 1 : parallel;
    while (pool.done < jobs.size())
      {
        pool.start_ready(width, env);
        if (pool.running.empty())
          {
            pool.drop_the_rest();
            break;
          }
        if (!pool.wait_one())
          break;
      }
    return pool.status;
  }
} // namespace torshear
