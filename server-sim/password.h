// Agent passwords through libsodium's crypto_pwhash_str (Argon2id, a salted, self-describing
// hash string): the database never holds a password in clear.
#pragma once

#include <string>

namespace ghostball::server {

struct KdfCost {
  unsigned long long ops;        // crypto_pwhash_OPSLIMIT_*
  std::size_t mem;               // crypto_pwhash_MEMLIMIT_* (bytes)
  static KdfCost interactive();  // libsodium's interactive limits (the default)
  static KdfCost minimal();      // the smallest legal cost (tests and benchmarks)
};

// Throws std::runtime_error if libsodium cannot initialise or runs out of memory.
std::string hashPassword(const std::string& password, KdfCost cost);
bool verifyPassword(const std::string& hash, const std::string& password);

}  // namespace ghostball::server
