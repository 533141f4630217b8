// The one way Ghostball starts child processes: `ghostball match` (a server and two agents) and
// the tests that drive the real executables (ghostball, ghostball-server, ghostball-agent).
// posix_spawn, not fork: the parents are multi-threaded (Asio, Catch2's reporters), and between
// fork and exec only async-signal-safe calls are allowed.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <csignal>
#include <string>
#include <vector>

namespace ghostball::process {

struct ChildIo {
  std::string stdout_path;        // "": inherited
  std::string stderr_path;        // "": inherited
  bool stdout_pipe = false;       // stdout into a pipe the parent reads with readLines()
  bool stdout_to_stderr = false;  // stdout where stderr goes (one log for both)
  bool truncate = false;          // the files opened afresh rather than appended to
  std::string cwd;                // "": the parent's
  bool search_path = false;       // argv[0] may be a name looked up in PATH
};

// A started child. Destroying one that still runs stops it (stop(): SIGTERM, then SIGKILL after
// 10 s), so a test that fails early leaves no process behind.
class ChildProcess {
 public:
  ChildProcess() = default;
  // Throws std::runtime_error ("cannot start argv[0]: why") when the process cannot be started.
  explicit ChildProcess(const std::vector<std::string>& argv, const ChildIo& io = {});
  ~ChildProcess();
  ChildProcess(ChildProcess&& o) noexcept;
  ChildProcess& operator=(ChildProcess&& o) noexcept;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  int outFd() const { return out_fd_; }  // the read end of the stdout pipe, or -1

  // Still running? Reaps the child when it has exited (no zombie, status() valid).
  bool running();
  // Waits up to `limit` for the child to exit by itself; whether it has.
  bool waitExit(std::chrono::milliseconds limit);
  // Sends `sig` without waiting (SIGKILL to simulate a crash; reap with waitExit()).
  void signal(int sig);
  // Sends `sig`, waits up to `grace` and then kills (SIGKILL); the wait status.
  int stop(int sig = SIGTERM, std::chrono::milliseconds grace = std::chrono::seconds(10));
  bool exited() const { return reaped_; }
  int status() const { return status_; }  // the wait status (sys/wait.h) once exited()

  // The complete lines the child has written to the pipe since the last call (non-blocking).
  std::vector<std::string> readLines();

 private:
  void release();

  pid_t pid_ = -1;
  int out_fd_ = -1;
  bool reaped_ = false;
  int status_ = 0;
  std::string pending_;  // an unterminated line from the pipe
};

// `command` run by /bin/sh: its standard output (redirect stderr in the command to see it) and
// its exit status (-1 when it did not start or did not exit).
struct Captured {
  int status = -1;
  std::string output;
};
Captured capture(const std::string& command);

}  // namespace ghostball::process
