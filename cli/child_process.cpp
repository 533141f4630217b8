#include "cli/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <utility>

extern char** environ;

namespace ghostball::process {

using SteadyClock = std::chrono::steady_clock;

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const ChildIo& io) {
  if (argv.empty()) throw std::runtime_error("cannot start a process without a program");
  int fds[2] = {-1, -1};
  if (io.stdout_pipe && ::pipe(fds) != 0)
    throw std::runtime_error("pipe: " + std::string(std::strerror(errno)));
  const int flags = O_WRONLY | O_CREAT | (io.truncate ? O_TRUNC : O_APPEND);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  // The working directory first: relative paths below are the child's.
  if (!io.cwd.empty()) posix_spawn_file_actions_addchdir_np(&fa, io.cwd.c_str());
  if (!io.stderr_path.empty())
    posix_spawn_file_actions_addopen(&fa, 2, io.stderr_path.c_str(), flags, 0644);
  if (io.stdout_pipe) {
    posix_spawn_file_actions_adddup2(&fa, fds[1], 1);
    posix_spawn_file_actions_addclose(&fa, fds[0]);
    posix_spawn_file_actions_addclose(&fa, fds[1]);
  } else if (io.stdout_to_stderr) {
    posix_spawn_file_actions_adddup2(&fa, 2, 1);
  } else if (!io.stdout_path.empty()) {
    posix_spawn_file_actions_addopen(&fa, 1, io.stdout_path.c_str(), flags, 0644);
  }
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int rc = io.search_path ? ::posix_spawnp(&pid_, args[0], &fa, nullptr, args.data(), environ)
                                : ::posix_spawn(&pid_, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (io.stdout_pipe) ::close(fds[1]);
  if (rc != 0) {
    if (io.stdout_pipe) ::close(fds[0]);
    pid_ = -1;
    throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
  }
  if (io.stdout_pipe) {
    out_fd_ = fds[0];
    ::fcntl(out_fd_, F_SETFL, ::fcntl(out_fd_, F_GETFL) | O_NONBLOCK);
  }
}

ChildProcess::~ChildProcess() {
  release();
}

ChildProcess::ChildProcess(ChildProcess&& o) noexcept
    : pid_(std::exchange(o.pid_, -1)),
      out_fd_(std::exchange(o.out_fd_, -1)),
      reaped_(o.reaped_),
      status_(o.status_),
      pending_(std::move(o.pending_)) {}

ChildProcess& ChildProcess::operator=(ChildProcess&& o) noexcept {
  if (this != &o) {
    release();
    pid_ = std::exchange(o.pid_, -1);
    out_fd_ = std::exchange(o.out_fd_, -1);
    reaped_ = o.reaped_;
    status_ = o.status_;
    pending_ = std::move(o.pending_);
  }
  return *this;
}

void ChildProcess::release() {
  if (pid_ > 0) stop();
  if (out_fd_ >= 0) ::close(out_fd_);
  pid_ = -1;
  out_fd_ = -1;
}

bool ChildProcess::running() {
  if (pid_ <= 0 || reaped_) return false;
  int st = 0;
  if (::waitpid(pid_, &st, WNOHANG) == pid_) {
    reaped_ = true;
    status_ = st;
  }
  return !reaped_;
}

bool ChildProcess::waitExit(std::chrono::milliseconds limit) {
  const auto until = SteadyClock::now() + limit;
  while (running() && SteadyClock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return reaped_;
}

void ChildProcess::signal(int sig) {
  if (running()) ::kill(pid_, sig);
}

int ChildProcess::stop(int sig, std::chrono::milliseconds grace) {
  if (!running()) return status_;
  ::kill(pid_, sig);
  if (!waitExit(grace)) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, &status_, 0);
    reaped_ = true;
  }
  return status_;
}

std::vector<std::string> ChildProcess::readLines() {
  std::vector<std::string> out;
  if (out_fd_ < 0) return out;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(out_fd_, buf, sizeof buf);
    if (n <= 0) break;
    pending_.append(buf, static_cast<std::size_t>(n));
  }
  std::size_t start = 0;
  for (std::size_t nl; (nl = pending_.find('\n', start)) != std::string::npos; start = nl + 1)
    out.push_back(pending_.substr(start, nl - start));
  pending_.erase(0, start);
  return out;
}

Captured capture(const std::string& command) {
  Captured r;
  FILE* p = ::popen(command.c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf{};
  for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), p)) > 0;)
    r.output.append(buf.data(), n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

}  // namespace ghostball::process
