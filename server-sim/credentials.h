// Credentials the server issues: the admin token (one per database, kept in a 0600 file beside
// it, protocol/admin_token.h) and the passwords of agents an operator schedules before they
// ever registered. Both come from libsodium's CSPRNG, so nobody can guess one from another or
// from the time.
#pragma once

#include <string>

namespace ghostball::server {

// 32 random bytes as 64 hex digits.
std::string newAdminToken();
// 16 random bytes as 32 hex digits: an agent's first password, shown to the operator once.
std::string newAgentPassword();

// The token in the file at `path`, which is created (0600, a new token) if it does not exist.
// Throws std::runtime_error (see protocol::readAdminToken).
std::string loadOrCreateAdminToken(const std::string& path);

}  // namespace ghostball::server
