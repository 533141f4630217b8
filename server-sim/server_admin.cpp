// The admin commands, the same for the protocol's admin message and Server::admin(). They run
// on the admin thread with its own database connection (SQLite's WAL lets it read while the
// games write), never holding the games' lock (mu_) for a read or a bulk insert: an export of a
// long game or a big tournament cannot stall play.
#include "server-sim/server.h"

#include <future>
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

// A round robin of n agents is n(n-1)/2 matches: 64 agents make 2016, scheduled in one command.
constexpr std::size_t kMaxTournamentAgents = 64;

}  // namespace

void Server::postAdmin(std::string command, json args,
                       std::function<void(protocol::Result<json>)> done, bool trusted) {
  if (!admin_queue_ || stopping_.load()) {
    done(Error{ErrorCode::kShuttingDown, "server not running"});
    return;
  }
  auto shared_done = std::make_shared<std::function<void(protocol::Result<json>)>>(std::move(done));
  const bool queued =
      admin_queue_->post([this, command = std::move(command), args = std::move(args),
                          shared_done] { (*shared_done)(runAdmin(*admin_store_, command, args)); },
                         [shared_done] {
                           (*shared_done)(Error{ErrorCode::kShuttingDown, "server stopping"});
                         },
                         trusted);
  if (!queued)
    (*shared_done)(Error{ErrorCode::kOverloaded, "admin commands are queued to the limit; retry"});
}

protocol::Result<json> Server::admin(const std::string& command, const json& args) {
  auto p = std::make_shared<std::promise<protocol::Result<json>>>();
  auto answer = p->get_future();
  postAdmin(
      command, args, [p](protocol::Result<json> r) { p->set_value(std::move(r)); }, true);
  return answer.get();
}

std::optional<std::pair<std::string, std::string>> Server::agentIdentity(std::int64_t agent_id) {
  std::lock_guard<std::mutex> lock(mu_);
  if (!store_) return std::nullopt;
  return store_->agentIdentity(agent_id);
}

protocol::Result<json> Server::runAdmin(GameStore& store, const std::string& command,
                                        const json& args) {
  try {
    return (this->*adminCommand(command))(store, args);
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

Server::AdminCommand Server::adminCommand(const std::string& command) {
  static const std::map<std::string_view, AdminCommand> kCommands{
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
  return it->second;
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

json Server::adminCreateMatch(GameStore& store, const json& args) {
  json rest = args;
  AgentProvisioning provisioning = takeProvisioning(rest, options_.kdf);
  // Written (new agents' passwords hashed) on the admin connection; starting one match under
  // the lock is short.
  const auto id = createMatch(store.db(), matchSpecFromJson(rest), provisioning);
  std::lock_guard<std::mutex> lock(mu_);
  if (store_) startMatch(id);
  return {{"match_id", id}, {"new_agents", createdAgents(provisioning)}};
}

json Server::adminCreateTournament(GameStore& store, const json& args) {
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
  if (agents.size() > kMaxTournamentAgents)
    throw std::invalid_argument("agents: at most " + std::to_string(kMaxTournamentAgents) +
                                " per tournament, got " + std::to_string(agents.size()));
  rest.erase("agents");
  rest["agents"] = json::array({"_a", "_b"});
  // Inserted on the admin connection without the games' lock; the poll starts the matches in
  // batches (pickup_batch per tick).
  const auto id = createTournament(store.db(), name, agents, matchSpecFromJson(rest), provisioning);
  return {{"tournament_id", id}, {"new_agents", createdAgents(provisioning)}};
}

json Server::adminResults(GameStore& store, const json& args) {
  return results(store.db(), optionalId(args, "match_id"), optionalId(args, "tournament_id"));
}

json Server::adminExportGame(GameStore& store, const json& args) {
  const auto id = requiredId(args, "game_id");
  auto g = exportGame(store.db(), id);
  if (!g) adminFail(ErrorCode::kNotFound, "no game " + std::to_string(id));
  return *g;
}

json Server::adminMatchStatus(GameStore& store, const json& args) {
  const auto id = requiredId(args, "match_id");
  auto status = store.matchStatus(id);
  if (!status) adminFail(ErrorCode::kNotFound, "no match " + std::to_string(id));
  return *status;
}

json Server::adminListAgents(GameStore& store, const json&) {
  return store.listAgents();
}

}  // namespace ghostball::server
