#include "server-sim/agent_registry.h"

#include <charconv>
#include <stdexcept>

#include "protocol/display_text.h"
#include "server-sim/credentials.h"
#include "server-sim/game_store.h"
#include "server-sim/game_store_reads.h"

namespace ghostball::server {

using nlohmann::json;

namespace {

// Configs are longer than names (FastFiz stores a config file's name), but follow the same rule.
constexpr std::size_t kMaxConfigBytes = 256;

void checkText(std::string_view s, std::string_view what, std::size_t min_bytes,
               std::size_t max_bytes) {
  if (auto problem = protocol::displayTextProblem(s, what, min_bytes, max_bytes))
    throw std::invalid_argument(*problem);
}

}  // namespace

std::string AgentRef::text() const {
  if (id) {
    std::string s = "#";  // (not "#" + to_string: GCC 12's -Wrestrict false positive)
    s += std::to_string(*id);
    return s;
  }
  return config.empty() ? name : name + ":" + config;
}

AgentRef parseAgentRef(std::string_view text) {
  AgentRef ref;
  if (text.size() > 1 && text[0] == '#' &&
      text.find_first_not_of("0123456789", 1) == std::string_view::npos) {
    std::int64_t id = 0;
    const auto [end, ec] = std::from_chars(text.data() + 1, text.data() + text.size(), id);
    if (ec != std::errc() || end != text.data() + text.size() || id <= 0)
      throw std::invalid_argument("agent id " + protocol::escapeForDisplay(text) +
                                  ": out of range");
    ref.id = id;
    return ref;
  }
  const auto colon = text.find(':');
  ref.name = std::string(text.substr(0, colon));
  if (colon != std::string_view::npos) ref.config = std::string(text.substr(colon + 1));
  checkText(ref.name, "agent name", 1, protocol::kMaxDisplayNameBytes);
  checkText(ref.config, "agent config", 0, kMaxConfigBytes);
  return ref;
}

AgentRef agentRefFromJson(const json& v) {
  if (v.is_number_integer()) {
    AgentRef ref;
    ref.id = v.get<std::int64_t>();
    if (*ref.id <= 0) throw std::invalid_argument("agent id: a positive integer");
    return ref;
  }
  if (!v.is_string()) throw std::invalid_argument("agent: an id or \"name[:config]\"");
  return parseAgentRef(v.get<std::string>());
}

json toJson(const NewAgentCredential& c) {
  return {{"agent_id", c.agent_id},
          {"name", c.name},
          {"config", c.config},
          {"password", c.password},
          {"generated", c.generated}};
}

std::map<std::string, std::string> passwordsFromJson(const json& v) {
  if (!v.is_object()) throw std::invalid_argument("credentials: {\"name[:config]\": password}");
  std::map<std::string, std::string> out;
  for (auto it = v.begin(); it != v.end(); ++it) {
    const AgentRef ref = parseAgentRef(it.key());
    if (ref.id) throw std::invalid_argument("credentials: only for agents named, not by id");
    if (!it.value().is_string() || it.value().get<std::string>().empty() ||
        it.value().get<std::string>().size() > 256)
      throw std::invalid_argument("credentials: " + protocol::escapeForDisplay(it.key()) +
                                  ": a password of 1..256 bytes");
    out[ref.text()] = it.value().get<std::string>();
  }
  return out;
}

std::int64_t resolveAgent(Db& db, const AgentRef& ref, AgentProvisioning& provisioning) {
  if (ref.id) {
    if (!agentExists(db, *ref.id)) throw std::invalid_argument("no agent " + ref.text());
    return *ref.id;
  }
  if (auto id = findAgent(db, ref.name, ref.config)) return *id;
  for (const auto& c : provisioning.created)  // named twice in one command
    if (c.name == ref.name && c.config == ref.config) return c.agent_id;
  NewAgentCredential cred;
  cred.name = ref.name;
  cred.config = ref.config;
  const auto supplied = provisioning.passwords.find(ref.text());
  cred.generated = supplied == provisioning.passwords.end();
  cred.password = cred.generated ? newAgentPassword() : supplied->second;
  cred.agent_id =
      insertAgent(db, ref.name, ref.config, hashPassword(cred.password, provisioning.kdf));
  provisioning.created.push_back(cred);
  return cred.agent_id;
}

std::int64_t setAgentPassword(Db& db, const AgentRef& ref, const std::string& password,
                              KdfCost kdf) {
  std::optional<std::int64_t> id = ref.id;
  if (id && !agentExists(db, *id)) id.reset();
  if (!ref.id) id = findAgent(db, ref.name, ref.config);
  if (!id) throw std::invalid_argument("no agent " + protocol::escapeForDisplay(ref.text()));
  setAgentPwhash(db, *id, hashPassword(password, kdf));
  return *id;
}

}  // namespace ghostball::server
