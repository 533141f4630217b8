// The admin token file: the credential an admin session presents in its hello
// (Hello::admin_token). The server keeps it beside its database, readable by its owner only;
// a client on the same machine with the right to read the file (the operator, `ghostball
// match`) reads it from there. Nothing else in the protocol is secret.
#pragma once

#include <optional>
#include <string>

namespace ghostball::protocol {

// "<db>.admin-token" for the database file `db_path`.
std::string adminTokenPath(const std::string& db_path);

// The token in `path`. Throws std::runtime_error when the file is missing, not a regular file,
// empty, or readable by the group or others (a token anyone on the machine can read protects
// nothing).
std::string readAdminToken(const std::string& path);

// Creates `path` (mode 0600, exclusively) holding `token`; false if the file already exists.
// Throws std::runtime_error on any other failure.
bool createAdminTokenFile(const std::string& path, const std::string& token);

}  // namespace ghostball::protocol
