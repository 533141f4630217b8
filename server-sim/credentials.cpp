#include "server-sim/credentials.h"

#include <stdexcept>
#include <vector>

#include <sodium.h>

#include "protocol/admin_token.h"

namespace ghostball::server {

namespace {

std::string randomHex(std::size_t bytes) {
  if (sodium_init() < 0) throw std::runtime_error("libsodium failed to initialise");
  std::vector<unsigned char> raw(bytes);
  randombytes_buf(raw.data(), raw.size());
  std::string hex(bytes * 2 + 1, '\0');
  sodium_bin2hex(hex.data(), hex.size(), raw.data(), raw.size());
  hex.pop_back();
  return hex;
}

}  // namespace

std::string newAdminToken() {
  return randomHex(32);
}

std::string newAgentPassword() {
  return randomHex(16);
}

std::string loadOrCreateAdminToken(const std::string& path) {
  const std::string token = newAdminToken();
  if (protocol::createAdminTokenFile(path, token)) return token;
  return protocol::readAdminToken(path);
}

}  // namespace ghostball::server
