#include "protocol/connection_limits.h"

namespace ghostball::protocol {

ConnectionLimits::Slot::~Slot() {
  owner_->release(address_);
}

std::shared_ptr<ConnectionLimits> ConnectionLimits::create(ConnectionCaps caps) {
  return std::shared_ptr<ConnectionLimits>(new ConnectionLimits(caps));
}

std::unique_ptr<ConnectionLimits::Slot> ConnectionLimits::admit(const std::string& address,
                                                                Verdict* verdict) {
  std::lock_guard<std::mutex> lock(mu_);
  Verdict v = Verdict::kAdmitted;
  if (total_ >= caps_.total) {
    v = Verdict::kTotalFull;
  } else {
    const auto it = per_address_.find(address);
    if (it != per_address_.end() && it->second >= caps_.per_address) v = Verdict::kAddressFull;
  }
  if (verdict != nullptr) *verdict = v;
  if (v != Verdict::kAdmitted) return nullptr;
  ++per_address_[address];
  ++total_;
  return std::unique_ptr<Slot>(new Slot(shared_from_this(), address));
}

void ConnectionLimits::release(const std::string& address) {
  std::lock_guard<std::mutex> lock(mu_);
  const auto it = per_address_.find(address);
  if (it != per_address_.end() && --it->second == 0) per_address_.erase(it);
  --total_;
}

std::size_t ConnectionLimits::total() const {
  std::lock_guard<std::mutex> lock(mu_);
  return total_;
}

std::size_t ConnectionLimits::at(const std::string& address) const {
  std::lock_guard<std::mutex> lock(mu_);
  const auto it = per_address_.find(address);
  return it == per_address_.end() ? 0 : it->second;
}

std::string addressOf(const std::string& remote) {
  if (!remote.empty() && remote.front() == '[') {
    const auto close = remote.find(']');
    return close == std::string::npos ? remote : remote.substr(1, close - 1);
  }
  const auto colon = remote.rfind(':');
  // More than one colon without brackets is a bare IPv6 address: no port to strip.
  if (colon == std::string::npos || remote.find(':') != colon) return remote;
  return remote.substr(0, colon);
}

}  // namespace ghostball::protocol
