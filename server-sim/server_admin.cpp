// The admin commands, the same for the protocol's admin message and Server::admin().
#include "server-sim/server.h"

#include <map>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "server-sim/records.h"
#include "server-sim/server_internal.h"

namespace ghostball::server {

namespace {

struct AdminError {
  Error error;
};
[[noreturn]] void adminFail(ErrorCode code, std::string msg) {
  throw AdminError{Error{code, std::move(msg)}};
}

}  // namespace

protocol::Result<json> Server::admin(const std::string& command, const json& args) {
  std::lock_guard<std::mutex> lock(mu_);
  if (!store_) return Error{ErrorCode::kShuttingDown, "server not running"};
  try {
    return adminLocked(command, args);
  } catch (const AdminError& e) {
    return e.error;
  } catch (const std::invalid_argument& e) {
    return Error{ErrorCode::kBadRequest, std::string(command) + ": " + e.what()};
  } catch (const std::exception& e) {
    return Error{ErrorCode::kInternalError, e.what()};
  }
}

namespace {

std::optional<std::int64_t> optionalId(const json& args, const char* key) {
  if (!args.contains(key)) return std::nullopt;
  if (!args.at(key).is_number_integer()) throw std::invalid_argument(std::string(key) + ": an id");
  return args.at(key).get<std::int64_t>();
}

std::int64_t requiredId(const json& args, const char* key) {
  const auto id = optionalId(args, key);
  if (!id) throw std::invalid_argument(std::string(key) + " is required");
  return *id;
}

}  // namespace

json Server::adminLocked(const std::string& command, const json& args) {
  using Command = json (Server::*)(const json&);
  static const std::map<std::string_view, Command> kCommands{
      {"create_match", &Server::adminCreateMatch},
      {"create_tournament", &Server::adminCreateTournament},
      {"results", &Server::adminResults},
      {"export_game", &Server::adminExportGame},
      {"match_status", &Server::adminMatchStatus},
      {"list_agents", &Server::adminListAgents},
  };
  const auto it = kCommands.find(command);
  if (it == kCommands.end())
    adminFail(ErrorCode::kUnknownCommand, "no admin command '" + command + "'");
  return (this->*(it->second))(args);
}

namespace {

// The "credentials" argument ({"name[:config]": password} for agents the command creates),
// taken out of `args`.
AgentProvisioning takeProvisioning(json& args, KdfCost kdf) {
  AgentProvisioning p;
  p.kdf = kdf;
  if (args.is_object() && args.contains("credentials")) {
    p.passwords = passwordsFromJson(args["credentials"]);
    args.erase("credentials");
  }
  return p;
}

// The agents a command created, with their passwords: the only time a generated one is shown.
json createdAgents(const AgentProvisioning& p) {
  json out = json::array();
  for (const auto& c : p.created) out.push_back(toJson(c));
  return out;
}

}  // namespace

json Server::adminCreateMatch(const json& args) {
  json rest = args;
  AgentProvisioning provisioning = takeProvisioning(rest, options_.kdf);
  const auto id = createMatch(store_->db(), matchSpecFromJson(rest), provisioning);
  startMatch(id);
  return {{"match_id", id}, {"new_agents", createdAgents(provisioning)}};
}

json Server::adminCreateTournament(const json& args) {
  json rest = args;
  AgentProvisioning provisioning = takeProvisioning(rest, options_.kdf);
  std::string name = "tournament";
  if (rest.contains("name")) {
    if (!rest["name"].is_string()) throw std::invalid_argument("name: a string");
    name = rest["name"].get<std::string>();
    rest.erase("name");
  }
  if (!rest.contains("agents") || !rest["agents"].is_array())
    throw std::invalid_argument("agents: a list of agent names");
  std::vector<AgentRef> agents;
  for (const auto& a : rest["agents"]) agents.push_back(agentRefFromJson(a));
  rest.erase("agents");
  rest["agents"] = json::array({"_a", "_b"});
  const auto id =
      createTournament(store_->db(), name, agents, matchSpecFromJson(rest), provisioning);
  pickUpScheduled();
  return {{"tournament_id", id}, {"new_agents", createdAgents(provisioning)}};
}

json Server::adminResults(const json& args) {
  return results(store_->db(), optionalId(args, "match_id"), optionalId(args, "tournament_id"));
}

json Server::adminExportGame(const json& args) {
  const auto id = requiredId(args, "game_id");
  auto g = exportGame(store_->db(), id);
  if (!g) adminFail(ErrorCode::kNotFound, "no game " + std::to_string(id));
  return *g;
}

json Server::adminMatchStatus(const json& args) {
  const auto id = requiredId(args, "match_id");
  auto status = store_->matchStatus(id);
  if (!status) adminFail(ErrorCode::kNotFound, "no match " + std::to_string(id));
  return *status;
}

json Server::adminListAgents(const json&) {
  return store_->listAgents();
}

}  // namespace ghostball::server
