// Connection caps per remote address and in total, for both listeners (the JSON port's and the
// HTTP server's). One client must not be able to take every connection (or every file
// descriptor) the process has: past its per-address share it is refused while other addresses
// still get in. A connection holds its Slot for as long as it lives; the slot's destructor gives
// the place back, so no close path can leak a count.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace ghostball::protocol {

struct ConnectionCaps {
  std::size_t per_address = 64;  // connections one remote address may hold at once
  std::size_t total = 4096;      // connections in all; keep it below RLIMIT_NOFILE
};

class ConnectionLimits : public std::enable_shared_from_this<ConnectionLimits> {
 public:
  enum class Verdict { kAdmitted, kAddressFull, kTotalFull };

  // A held place; releases it on destruction (thread-safe).
  class Slot {
   public:
    ~Slot();
    Slot(const Slot&) = delete;
    Slot& operator=(const Slot&) = delete;
    const std::string& address() const { return address_; }

   private:
    friend class ConnectionLimits;
    Slot(std::shared_ptr<ConnectionLimits> owner, std::string address)
        : owner_(std::move(owner)), address_(std::move(address)) {}
    std::shared_ptr<ConnectionLimits> owner_;
    std::string address_;
  };

  static std::shared_ptr<ConnectionLimits> create(ConnectionCaps caps);

  // A slot for a connection from `address`, or nullptr with the reason in `verdict`.
  std::unique_ptr<Slot> admit(const std::string& address, Verdict* verdict = nullptr);

  std::size_t total() const;
  std::size_t at(const std::string& address) const;
  const ConnectionCaps& caps() const { return caps_; }

 private:
  explicit ConnectionLimits(ConnectionCaps caps) : caps_(caps) {}
  void release(const std::string& address);

  const ConnectionCaps caps_;
  mutable std::mutex mu_;
  std::map<std::string, std::size_t> per_address_;  // addresses with a connection only
  std::size_t total_ = 0;
};

// "127.0.0.1:54321" → "127.0.0.1", "[::1]:80" → "::1"; anything else is returned as it is.
std::string addressOf(const std::string& remote);

}  // namespace ghostball::protocol
