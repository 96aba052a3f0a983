#include "isolated.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <exception>

// Present when the program is built with a sanitizer: the child clears the fuzzer's death
// callback so that a crash there does not write a libFuzzer crash file for the parent's input.
extern "C" void __sanitizer_set_death_callback(void (*)(void)) __attribute__((weak));

namespace hbcli {
namespace {

unsigned g_time_limit = 0;
unsigned long g_deaths = 0;
bool g_heartbeat = false;
volatile sig_atomic_t g_child = 0;  // the running child, 0 if none

// SIGINT / SIGTERM while a child runs: the child (Gmsh meshing, TetGen) goes with the parent,
// then the signal does what it did before (the progress bar's cancel flag, or the default).
struct sigaction g_previous[2];
extern "C" void kill_child_and_forward(int sig) {
  if (g_child > 0) kill(pid_t(g_child), SIGKILL);
  const struct sigaction &prev = g_previous[sig == SIGTERM ? 1 : 0];
  if (prev.sa_handler == SIG_IGN) return;
  if (prev.sa_handler != SIG_DFL && !(prev.sa_flags & SA_SIGINFO)) {
    prev.sa_handler(sig);
    return;
  }
  signal(sig, SIG_DFL);
  raise(sig);
}

// Installs the handler for the life of one child.
class ChildGuard {
 public:
  explicit ChildGuard(pid_t pid) {
    g_child = pid;
    struct sigaction sa;
    std::memset(&sa, 0, sizeof sa);
    sa.sa_handler = kill_child_and_forward;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &g_previous[0]);
    sigaction(SIGTERM, &sa, &g_previous[1]);
  }
  ~ChildGuard() {
    sigaction(SIGINT, &g_previous[0], nullptr);
    sigaction(SIGTERM, &g_previous[1], nullptr);
    g_child = 0;
  }
  ChildGuard(const ChildGuard &) = delete;
  ChildGuard &operator=(const ChildGuard &) = delete;
};

// stdout and stderr to /dev/null while it lives.
class Silence {
 public:
  explicit Silence(bool active) {
    if (!active) return;
    std::fflush(stdout);
    std::fflush(stderr);
    const int null_fd = open("/dev/null", O_WRONLY);
    if (null_fd < 0) return;
    saved_[0] = dup(1);
    saved_[1] = dup(2);
    dup2(null_fd, 1);
    dup2(null_fd, 2);
    close(null_fd);
  }
  ~Silence() {
    std::fflush(stdout);
    std::fflush(stderr);
    for (int k = 0; k < 2; ++k)
      if (saved_[k] >= 0) {
        dup2(saved_[k], k + 1);
        close(saved_[k]);
      }
  }
  Silence(const Silence &) = delete;
  Silence &operator=(const Silence &) = delete;

 private:
  int saved_[2] = {-1, -1};
};

bool write_all(int fd, const char *p, size_t n) {
  while (n > 0) {
    const ssize_t w = write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= size_t(w);
  }
  return true;
}

// The child: runs work, writes 'K' + answer or 'E' + message, and leaves without running
// destructors or atexit handlers (the parent's, copied by fork, are not the child's to run).
[[noreturn]] void child(int fd, pid_t parent, const std::string &what, bool quiet,
                        const std::function<void(std::string &)> &work) {
  // The child dies with the parent, whatever ends the parent (SIGKILL included); a parent gone
  // before prctl took effect is seen as a new parent.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(4);
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
  // A crash must end the child by its signal, not run the parent's handlers (the sanitizers',
  // libFuzzer's) in a copy of the parent.
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGTRAP, SIGALRM}) signal(sig, SIG_DFL);
  if (__sanitizer_set_death_callback) __sanitizer_set_death_callback(nullptr);
  const struct rlimit no_core = {0, 0};
  setrlimit(RLIMIT_CORE, &no_core);  // no core file in the user's directory
  if (g_time_limit) alarm(g_time_limit);
  std::string out(1, 'K');
  try {
    Silence s(quiet);
    work(out);
  } catch (const InputError &e) {
    out = std::string("E") + e.what();
  } catch (const std::exception &e) {
    out = "E" + what + ": " + e.what();
  } catch (...) {
    out = "E" + what + ": unknown failure";
  }
  std::fflush(stdout);
  std::fflush(stderr);
  _exit(write_all(fd, out.data(), out.size()) ? 0 : 3);
}

std::string death(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    if (sig == SIGALRM) return "no answer within " + std::to_string(g_time_limit) + " s";
    const char *name = strsignal(sig);
    return std::string("signal ") + std::to_string(sig) + (name ? std::string(", ") + name : "");
  }
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status)) + " without an answer";
  return "no answer";
}

}  // namespace

void set_isolation_time_limit(unsigned seconds) { g_time_limit = seconds; }

void set_isolation_heartbeat(bool on) { g_heartbeat = on; }

unsigned long isolated_child_deaths() { return g_deaths; }

std::string run_isolated(const std::string &what, const std::string &program, bool quiet,
                         const std::function<void(std::string &answer)> &work) {
  const char *in_process = std::getenv("HB_CLI_IN_PROCESS");
  if (in_process && std::string(in_process) == "1") {
    std::string out;  // not silenced either: a crash report must be seen
    work(out);
    return out;
  }
  int fds[2];
  if (pipe(fds) != 0) throw InputError(what + ": cannot create a pipe: " + std::strerror(errno));
  std::fflush(stdout);  // or the child would print the parent's buffered output again
  std::fflush(stderr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    throw InputError(what + ": cannot start a process: " + std::strerror(errno));
  }
  if (pid == 0) {
    close(fds[0]);
    child(fds[1], parent, what, quiet, work);
  }
  ChildGuard guard(pid);
  close(fds[1]);
  std::string answer;
  char buf[1 << 16];
  // While the child works (Gmsh meshing a fine size takes minutes), a line on the terminal
  // that counts the seconds, from the third one on.
  int seconds = 0;
  bool beat = false;
  for (;;) {
    struct pollfd p = {fds[0], POLLIN, 0};
    const int ready = poll(&p, 1, 1000);
    if (ready == 0) {
      if (g_heartbeat && ++seconds >= 3) {
        std::fprintf(stderr, "\r%s working on the input: %d s (Ctrl-C stops it)", program.c_str(), seconds);
        std::fflush(stderr);
        beat = true;
      }
      continue;
    }
    if (ready < 0 && errno == EINTR) continue;
    const ssize_t r = read(fds[0], buf, sizeof buf);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    answer.append(buf, size_t(r));
  }
  close(fds[0]);
  if (beat) std::fprintf(stderr, "\r\033[K");
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const bool exited = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (exited && !answer.empty() && answer[0] == 'E') throw InputError(answer.substr(1));
  if (!exited || answer.empty() || answer[0] != 'K') {
    ++g_deaths;
    throw InputError(what + ": " + program + " crashed on it (" + death(status) + ")");
  }
  return answer.substr(1);
}

}  // namespace hbcli
