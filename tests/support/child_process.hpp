// Programs of the project in child processes, for the tests that run them
// as a user does (robot_sim --pty with a client on its pty, the dxl tool).
// The binaries come from FUMANOID_HOST_DIR (default build/host) and the AVR
// images from FUMANOID_AVR_DIR (default build/avr); the tests run from the
// repository's root.
#pragma once
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace child {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

inline std::string env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}
inline std::string host_dir() { return env_or("FUMANOID_HOST_DIR", "build/host"); }
inline std::string avr_dir() { return env_or("FUMANOID_AVR_DIR", "build/avr"); }
inline std::string robot_sim_path() { return host_dir() + "/robot_sim"; }

// A host tool run to its end through the shell: `name args` (args as one
// shell string), its stdout, stderr dropped, and its exit code (-1 when it
// did not exit).
struct ToolRun {
  int status;
  std::string out;
};
inline ToolRun run_tool(const std::string& name, const std::string& args) {
  const std::string command = host_dir() + "/" + name + " " + args + " 2>/dev/null";
  ToolRun r{-1, ""};
  std::FILE* p = popen(command.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

inline std::string describe_status(int status) {
  if (WIFEXITED(status)) return "exit code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + strsignal(WTERMSIG(status));
  return "status " + std::to_string(status);
}

// A program in a child process: stdout on a pipe (a test reads lines such
// as robot_sim's "pty: /dev/pts/N" from it), stderr into a temporary file
// (printed when a test fails).
class ChildProcess {
 public:
  ChildProcess() = default;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      int status = 0;
      waitpid(pid_, &status, 0);
    }
    if (out_ >= 0) ::close(out_);
    if (!err_path_.empty()) std::remove(err_path_.c_str());
  }

  // Starts `binary args...`; false with the reason in `error`.
  bool start(const std::string& binary, const std::vector<std::string>& args, std::string& error) {
    if (access(binary.c_str(), X_OK) != 0) {
      error = binary + " is missing (build it with `make`, or set FUMANOID_HOST_DIR)";
      return false;
    }
    char err_template[] = "/tmp/child_stderr_XXXXXX";
    int err_fd = mkstemp(err_template);
    if (err_fd < 0) {
      error = std::string("mkstemp: ") + strerror(errno);
      return false;
    }
    err_path_ = err_template;
    int pipe_fds[2];
    if (pipe2(pipe_fds, O_CLOEXEC) != 0) {
      ::close(err_fd);
      error = std::string("pipe2: ") + strerror(errno);
      return false;
    }
    std::vector<std::string> all = {binary};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(&a[0]);
    argv.push_back(nullptr);
    command_line_.clear();
    for (const std::string& a : all) command_line_ += (command_line_.empty() ? "" : " ") + a;

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], 1);
    posix_spawn_file_actions_adddup2(&actions, err_fd, 2);
    // The child gets default signal handling whatever the test runner set.
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t defaults, none;
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGTERM);
    sigaddset(&defaults, SIGINT);
    sigaddset(&defaults, SIGPIPE);
    sigemptyset(&none);
    posix_spawnattr_setsigdefault(&attr, &defaults);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
    int r = posix_spawn(&pid_, binary.c_str(), &actions, &attr, argv.data(), environ);
    posix_spawnattr_destroy(&attr);
    posix_spawn_file_actions_destroy(&actions);
    ::close(pipe_fds[1]);
    ::close(err_fd);
    if (r != 0) {
      pid_ = -1;
      ::close(pipe_fds[0]);
      error = "posix_spawn " + binary + ": " + strerror(r);
      return false;
    }
    out_ = pipe_fds[0];
    return true;
  }

  // Reads stdout until a line that starts with `prefix` and returns the rest
  // of it; empty, with the reason in `error`, if it does not come within
  // `timeout` or the process ends first.
  std::string wait_for_line(const std::string& prefix, milliseconds timeout, std::string& error) {
    Clock::time_point deadline = Clock::now() + timeout;
    for (;;) {
      std::size_t nl;
      while ((nl = stdout_.find('\n', scanned_)) != std::string::npos) {
        std::string line = stdout_.substr(scanned_, nl - scanned_);
        scanned_ = nl + 1;
        if (line.rfind(prefix, 0) == 0) return line.substr(prefix.size());
      }
      auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now()).count();
      if (left <= 0) {
        error = "no '" + prefix + "' line on the child's stdout within " + std::to_string(timeout.count()) + " ms";
        return "";
      }
      pollfd p{out_, POLLIN, 0};
      int n = poll(&p, 1, static_cast<int>(left));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) continue;  // the deadline check above ends it
      if (!read_stdout_once()) {
        int status = 0;
        std::string how = wait_for_exit(milliseconds(2000), status) ? describe_status(status) : "stdout closed";
        error = "the child ended (" + how + ") before printing a '" + prefix + "' line";
        return "";
      }
    }
  }

  // Waits for the process to end; false if it is still running after `timeout`.
  bool wait_for_exit(milliseconds timeout, int& status) {
    if (pid_ <= 0) {
      status = status_;
      return true;
    }
    Clock::time_point deadline = Clock::now() + timeout;
    for (;;) {
      pid_t r = waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        pid_ = -1;
        status_ = status;
        drain_stdout();
        return true;
      }
      if (Clock::now() >= deadline) return false;
      std::this_thread::sleep_for(milliseconds(5));
    }
  }

  void signal(int sig) {
    if (pid_ > 0) kill(pid_, sig);
  }
  bool running() const { return pid_ > 0; }

  // robot_sim with `args`, from FUMANOID_HOST_DIR.
  bool start_robot_sim(const std::vector<std::string>& args, std::string& error) {
    return start(robot_sim_path(), args, error);
  }
  // robot_sim --pty's "pty: /dev/pts/N" line: the path, or empty (see wait_for_line).
  std::string wait_for_pty(milliseconds timeout, std::string& error) { return wait_for_line("pty: ", timeout, error); }

  const std::string& command_line() const { return command_line_; }
  const std::string& stdout_text() const { return stdout_; }
  std::string stderr_text() const {
    std::ifstream f(err_path_);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  }

 private:
  bool read_stdout_once() {
    char buffer[4096];
    ssize_t n;
    do n = ::read(out_, buffer, sizeof buffer);
    while (n < 0 && errno == EINTR);
    if (n <= 0) return false;
    stdout_.append(buffer, static_cast<std::size_t>(n));
    return true;
  }
  void drain_stdout() {
    if (out_ < 0) return;
    for (;;) {
      pollfd p{out_, POLLIN, 0};
      if (poll(&p, 1, 100) <= 0 || !read_stdout_once()) break;
    }
  }

  pid_t pid_ = -1;
  int status_ = 0;
  int out_ = -1;
  std::string err_path_;
  std::string stdout_;
  std::size_t scanned_ = 0;
  std::string command_line_;
};

}  // namespace child
