#include "protocol/admin_token.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace ghostball::protocol {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("admin token file " + path + ": " + what);
}

}  // namespace

std::string adminTokenPath(const std::string& db_path) {
  return db_path + ".admin-token";
}

std::string readAdminToken(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) fail(path, std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    fail(path, "not a regular file");
  }
  if ((st.st_mode & 077) != 0) {
    ::close(fd);
    fail(path, "readable by others (chmod 600 it, or delete it for a new token)");
  }
  std::string content;
  char buf[512];
  for (ssize_t n; content.size() < 4096 && (n = ::read(fd, buf, sizeof buf)) > 0;)
    content.append(buf, static_cast<std::size_t>(n));
  ::close(fd);
  while (!content.empty() && (content.back() == '\n' || content.back() == '\r')) content.pop_back();
  if (content.empty() || content.size() > 256) fail(path, "holds no token");
  return content;
}

bool createAdminTokenFile(const std::string& path, const std::string& token) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    if (errno == EEXIST) return false;
    fail(path, std::strerror(errno));
  }
  const std::string line = token + "\n";
  const bool ok = ::write(fd, line.data(), line.size()) == static_cast<ssize_t>(line.size());
  const bool closed = ::close(fd) == 0;
  if (!ok || !closed) {
    ::unlink(path.c_str());
    fail(path, "could not be written");
  }
  return true;
}

}  // namespace ghostball::protocol
