// The reference server (issue 4): FastFiz's tournament server (spec §14) over the protocol of
// protocol/. One io_context thread carries the network (Listener, one Session + ConnHandler per
// connection); a worker pool runs everything slow — password hashing, simulations, database
// transactions — so neither a simulation nor a disk write blocks the network.
//
// The game rules of a match (who breaks, noise, what a submission does, when a deadline has
// passed) are the match engine's (match_engine.h); the server adds what needs a clock or a
// socket:
//  * every pending state has a global state id; the shooter's clock starts when the state is
//    ready — recorded, committed and announced (a chess clock) — not when the shooter asks for
//    it: the state can be read elsewhere (export_game, the viewer's HTTP API) and recomputed from
//    the previous one and the recorded executed shot, so withholding it until get_shot would be
//    theatre, and timing from get_shot let an agent think for free (issue 15). submit_shot
//    charges the server's measurement from readiness (the client's time_spent is recorded only);
//    a game resumed after a restart is ready, and its clock starts, at the resumption;
//  * a deadline timer per pending state, from readiness: loss on time once the shooter has
//    collected the state, or crashed for a state nobody collects within its clock +
//    unclaimed_grace (FastFiz's rule, spec §14; also the only deadline of a clock of 0);
//  * every transition is one SQLite transaction, so after kill -9 a restart on the same file
//    resumes every unfinished game from its last recorded state with the recorded clocks. A
//    transition is computed, written and committed before memory changes: a failed commit (a
//    full disk) leaves the game as it was, its pending state still submittable;
//  * bounded work per client (issue 15): password checks on their own small pool with failed-
//    login backoff (login_guard.h), administration on its own thread and database connection
//    (work_queue.h), connection caps per address and in total, a deadline for hello and
//    register_agent, a cap on requests in flight per connection and output backpressure.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/thread_pool.hpp>
#include <nlohmann/json.hpp>

#include "protocol/connection_limits.h"
#include "protocol/errors.h"
#include "protocol/listener.h"
#include "protocol/messages.h"
#include "rules/game_state.h"
#include "rules/names.h"
#include "server-sim/db.h"
#include "server-sim/game_store.h"
#include "server-sim/login_guard.h"
#include "server-sim/match_engine.h"
#include "server-sim/password.h"
#include "server-sim/records.h"
#include "server-sim/work_queue.h"

namespace ghostball::server {

namespace asio = boost::asio;
using Clock = std::chrono::steady_clock;

// The server's sessions: a client that does not read is cut at a few MB (not the library's
// 32 MB), and it is not served while a quarter MB of answers waits for it.
inline protocol::SessionOptions serverSessionOptions() {
  protocol::SessionOptions o;
  o.max_write_queue_bytes = 4u << 20;
  o.pause_reading_above = 256u << 10;
  return o;
}

struct ServerOptions {
  std::string db_path = "ghostball.db";
  std::string host = "127.0.0.1";
  std::uint16_t port = 4590;  // 0: any free port (see Server::port())
  int workers = 2;
  protocol::SessionOptions session = serverSessionOptions();
  protocol::ConnectionCaps connections{};  // the JSON port's, per remote address and in total
  std::chrono::milliseconds register_deadline{10'000};  // hello + register_agent, from connect
  int max_in_flight = 16;         // requests of one connection awaiting their answer
  LoginGuardOptions login{};      // the password checks' pool and failed-login backoff
  std::size_t admin_queue = 32;   // admin commands waiting for the admin thread
  std::size_t pickup_batch = 16;  // scheduled matches started per db_poll tick
  bool allow_admin = true;        // accept admin requests on the protocol (from admin sessions)
  // What an admin session presents in its hello (protocol Hello::admin_token). Empty: start()
  // draws a random one (adminToken()); `serve` keeps it in a 0600 file beside the database.
  std::string admin_token;
  std::chrono::milliseconds max_long_poll{60'000};       // the server's cap on wait_ms
  std::chrono::milliseconds unclaimed_grace{3'600'000};  // FastFiz's 1 h before "crashed"
  std::chrono::milliseconds db_poll{250};  // how often scheduled matches are picked up
  KdfCost kdf = KdfCost::interactive();
};

class Server {
  class ConnHandler;

 public:
  explicit Server(ServerOptions options);
  ~Server();  // stop()
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  // Opens the database (schema, recovery), binds, starts the threads. connect_failed if the
  // address cannot be bound, internal_error for a database failure.
  std::optional<protocol::Error> start();
  // Stops listening, tells connected clients (shutting_down), joins the threads. Idempotent.
  void stop();

  std::uint16_t port() const { return port_; }
  // The token admin sessions must present (after start()).
  const std::string& adminToken() const { return options_.admin_token; }
  // Whether `token` is the admin token, compared in constant time.
  bool isAdminToken(const std::string& token) const;

  // Administration (thread-safe, synchronous): create_match, create_tournament, results,
  // export_game, match_status, list_agents. The same commands the protocol's admin message runs,
  // on the admin thread with its own database connection, never holding the games' lock while
  // it reads or bulk-inserts. Queued even when clients' admin requests fill the queue.
  protocol::Result<nlohmann::json> admin(const std::string& command, const nlohmann::json& args);

  // An agent's (name, config), for the XML-RPC gateway's logins by id; nullopt: no such agent.
  std::optional<std::pair<std::string, std::string>> agentIdentity(std::int64_t agent_id);
  // Whether a login of (name, config) from `address` would be refused now without a check
  // (failed-login backoff; see login_guard.h). Lock-free of the games: a cheap early answer.
  bool loginRefused(const std::string& address, const std::string& name, const std::string& config);

  // For tests: the number of games currently being played, and of finished matches.
  std::size_t activeGames();

  // The agent requests as typed calls: what a JSON session's handlers run, and what a gateway
  // that speaks another wire format calls (the XML-RPC API, server-sim/xmlrpc/). Each checks
  // its request as the protocol's decoder does (protocol::validate), refuses with
  // shutting_down once stop() has begun, and answers exactly once through `done` (on any
  // thread) or its return value.
  //
  // A login: creates the agent (name, config) with this password, or checks the password
  // against its stored hash, on the login guard's own pool with its backoff per `address` (the
  // caller's IP address) and per agent. The agent's id, or bad_password / overloaded.
  void loginAgent(const protocol::RegisterAgent& request, const std::string& address,
                  std::function<void(protocol::Result<std::int64_t>)> done);
  // The agent's pending state, if any, handed out as get_shot hands it out; no long poll.
  protocol::Result<std::optional<protocol::PendingShot>> pendingShot(std::int64_t agent_id);
  // A submission of an authenticated agent: checked under the lock, then played and recorded
  // on the game workers.
  void submitShot(std::int64_t agent_id, protocol::SubmitShot request,
                  std::function<void(protocol::Result<protocol::SubmitStatus>)> done);

 private:
  class ConnHandler;
  friend class ConnHandler;
  struct Waiter {
    std::weak_ptr<ConnHandler> conn;
    protocol::RequestId request_id;
    std::shared_ptr<asio::steady_timer> timer;
  };
  struct AgentLinks {
    std::set<ConnHandler*> conns;  // registered connections (for notices)
    std::vector<Waiter> waiters;   // long polls, oldest first
  };
  struct LiveMatch : MatchSetup {
    int games_done = 0;
  };
  // A game in play with its timing: when its pending state became ready (its clock runs from
  // then) and whether the shooter has collected it.
  struct LiveGame : GameInPlay {
    bool ready = false;  // announced; ready_at is set
    Clock::time_point ready_at{};
    bool handed_out = false;  // collected by the shooter (get_shot, or a submission)
    bool in_flight = false;   // a submission is being simulated
    std::unique_ptr<asio::steady_timer> timer;
  };

  // Everything below runs with mu_ held. A transition is written (write*) in the caller's
  // transaction and applied to memory (apply*) only after its commit.
  struct EndPlan {  // what a game's end changes once committed
    std::vector<std::pair<std::int64_t, protocol::GameEnded>> notices;  // to agents
    std::unique_ptr<LiveGame> next;  // the match's next game, recorded
    bool match_finished = false;
  };
  void recover();
  void pickUpScheduled();
  void startMatch(std::int64_t match_id);
  std::unique_ptr<LiveGame> writeNewGame(const LiveMatch& m, int game_no);
  EndPlan writeEnd(const GameInPlay& g, const GameOver& over);
  void applyEnd(std::int64_t game_id, const GameOver& over, EndPlan plan);  // erases the game
  void announce(LiveGame& g);   // after commit: ready now; long polls, your_turn, the timer
  void markReady(LiveGame& g);  // the clock starts (once per state)
  void collect(LiveGame& g);    // the shooter has the state: its deadline may change
  void armTimer(LiveGame& g);
  void retryDeadline(LiveGame& g);  // a timeout whose record failed: try again shortly
  void onDeadline(std::int64_t game_id, std::int64_t state_id);
  protocol::PendingShot handOut(LiveGame& g);
  LiveGame* pendingFor(std::int64_t agent_id);
  void dropConn(ConnHandler* conn, std::int64_t agent_id);
  // The admin commands, one each (server_admin.cpp's table names them), on the admin thread
  // with its own store.
  using AdminCommand = nlohmann::json (Server::*)(GameStore&, const nlohmann::json&);
  static AdminCommand adminCommand(const std::string& command);
  protocol::Result<nlohmann::json> runAdmin(GameStore& store, const std::string& command,
                                            const nlohmann::json& args);
  // Queues `command` for the admin thread; `done` gets the answer there (overloaded at once if
  // the queue is full, unless `trusted`: the in-process operator; shutting_down if the server
  // stops first).
  void postAdmin(std::string command, nlohmann::json args,
                 std::function<void(protocol::Result<nlohmann::json>)> done, bool trusted = false);
  nlohmann::json adminCreateMatch(GameStore& store, const nlohmann::json& args);
  nlohmann::json adminCreateTournament(GameStore& store, const nlohmann::json& args);
  nlohmann::json adminResults(GameStore& store, const nlohmann::json& args);
  nlohmann::json adminExportGame(GameStore& store, const nlohmann::json& args);
  nlohmann::json adminMatchStatus(GameStore& store, const nlohmann::json& args);
  nlohmann::json adminListAgents(GameStore& store, const nlohmann::json& args);

  // Request handling (called from a connection's strand).
  void handleRegister(std::shared_ptr<ConnHandler> conn, protocol::RegisterAgent req);
  void handleGetShot(std::shared_ptr<ConnHandler> conn, const protocol::GetShot& req);
  void handleSubmit(std::shared_ptr<ConnHandler> conn, protocol::SubmitShot req);
  using SubmitDone = std::function<void(protocol::Result<protocol::SubmitStatus>)>;
  void finishSubmit(const protocol::SubmitShot& req, std::int64_t agent_id, double time_spent,
                    const SubmitDone& done);
  std::optional<protocol::PendingShot> pendingShotLocked(std::int64_t agent_id);

  ServerOptions options_;
  asio::io_context io_;
  std::optional<asio::executor_work_guard<asio::io_context::executor_type>> work_;
  std::unique_ptr<asio::thread_pool> pool_;
  std::thread io_thread_;
  std::shared_ptr<protocol::Listener> listener_;
  std::shared_ptr<protocol::ConnectionLimits> limits_;
  // Addresses one of whose connections was cut for abuse (ConnHandler::reject): their new
  // connections are refused at accept until the time, so a client that reconnects at once to
  // send more refused requests costs an accept, not a session and its parsing.
  static constexpr std::chrono::seconds kAbusePenalty{2};
  void penalize(const std::string& address);
  bool penalized(const std::string& address);
  std::mutex penalty_mu_;
  std::map<std::string, Clock::time_point> penalty_until_;
  std::unique_ptr<LoginGuard> login_;
  std::unique_ptr<GameStore> admin_store_;  // the admin thread's connection
  std::unique_ptr<WorkQueue> admin_queue_;
  std::unique_ptr<asio::steady_timer> poll_timer_;
  std::uint16_t port_ = 0;
  bool started_ = false;
  std::atomic<bool> stopping_{false};

  std::mutex mu_;
  std::unique_ptr<GameStore> store_;
  std::map<std::int64_t, AgentLinks> agents_;
  std::map<std::int64_t, LiveMatch> matches_;
  std::map<std::int64_t, std::unique_ptr<LiveGame>> games_;  // games being played
  std::set<std::shared_ptr<ConnHandler>> conns_;
};

}  // namespace ghostball::server
