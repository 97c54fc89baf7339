// exec_time ROUNDS PROGRAM [ARGS...]: runs PROGRAM (found on PATH without a slash) as a fresh
// process ROUNDS times (stdout to /dev/null) and prints the minimum, 10th percentile, median and
// 90th percentile of the wall time from fork() to the end of waitpid(), in ms. Used by
// scripts/bench_startup.sh.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
  const int rounds = argc > 2 ? std::atoi(argv[1]) : 0;
  if (rounds < 1) {
    std::fprintf(stderr, "usage: exec_time ROUNDS PROGRAM [ARGS...]\n");
    return 2;
  }
  std::vector<double> ms;
  for (int i = 0; i < rounds; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid < 0) return 1;
    if (pid == 0) {
      const int null = open("/dev/null", O_WRONLY);
      if (null >= 0) {
        dup2(null, 1);
        close(null);
      }
      execvp(argv[2], argv + 2);
      _exit(127);
    }
    int status = 0;
    if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      if (WIFEXITED(status))
        std::fprintf(stderr, "exec_time: %s exited with %d\n", argv[2], WEXITSTATUS(status));
      else
        std::fprintf(stderr, "exec_time: %s ended by signal %d\n", argv[2], WTERMSIG(status));
      return 1;
    }
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  const auto at = [&](double q) { return ms[static_cast<std::size_t>(q * (ms.size() - 1))]; };
  std::printf("min %.2f  p10 %.2f  median %.2f  p90 %.2f ms\n", ms.front(), at(0.1), at(0.5),
              at(0.9));
  return 0;
}
