#include "server-sim/http/http_server.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <exception>
#include <mutex>
#include <thread>
#include <unordered_map>

#include <spdlog/spdlog.h>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <boost/asio/thread_pool.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <nlohmann/json.hpp>

#include "protocol/connection_limits.h"

namespace ghostball::server::http {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace bhttp = beast::http;
using tcp = asio::ip::tcp;

std::optional<std::string> percentDecode(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '+') {
      out.push_back(' ');
    } else if (c == '%') {
      if (i + 2 >= s.size()) return std::nullopt;
      const auto hex = [](char h) -> int {
        if (h >= '0' && h <= '9') return h - '0';
        if (h >= 'a' && h <= 'f') return h - 'a' + 10;
        if (h >= 'A' && h <= 'F') return h - 'A' + 10;
        return -1;
      };
      const int hi = hex(s[i + 1]);
      const int lo = hex(s[i + 2]);
      if (hi < 0 || lo < 0) return std::nullopt;
      out.push_back(static_cast<char>(hi * 16 + lo));
      i += 2;
    } else {
      out.push_back(c);
    }
  }
  return out;
}

std::optional<std::string> Request::queryParam(std::string_view name) const {
  std::string_view q = query;
  while (!q.empty()) {
    const std::size_t amp = q.find('&');
    const std::string_view pair = q.substr(0, amp);
    const std::size_t eq = pair.find('=');
    const std::string_view key = pair.substr(0, eq);
    if (percentDecode(key) == std::string(name)) {
      return eq == std::string_view::npos ? std::optional<std::string>("")
                                          : percentDecode(pair.substr(eq + 1));
    }
    if (amp == std::string_view::npos) break;
    q.remove_prefix(amp + 1);
  }
  return std::nullopt;
}

std::string Request::header(std::string_view name) const {
  const auto it = headers.find(std::string(name));
  return it == headers.end() ? std::string() : it->second;
}

Response Response::jsonError(int status, std::string_view message) {
  // The message often quotes the request (its path, a parameter), which need not be UTF-8:
  // invalid bytes become U+FFFD instead of making dump() throw (a 500 for a client's typo).
  return json(nlohmann::json{{"error", std::string(message)}}.dump(
                  -1, ' ', false, nlohmann::json::error_handler_t::replace),
              status);
}

Response Response::json(std::string body, int status) {
  Response r;
  r.status = status;
  r.body = std::move(body);
  return r;
}

namespace {

class Session;

}  // namespace

struct HttpServer::Impl {
  explicit Impl(HttpOptions o) : options(std::move(o)) {}

  HttpOptions options;
  std::unordered_map<std::string, Handler> exact;
  std::vector<std::pair<std::string, Handler>> prefixes;  // longest first after start()

  std::mutex mu;  // sessions, started, stopped
  std::vector<std::weak_ptr<Session>> sessions;
  std::shared_ptr<protocol::ConnectionLimits> limits;
  bool started = false;
  bool stopped = false;
  std::atomic<bool> stopping{false};
  std::uint16_t port = 0;

  // Destroyed in reverse: the pool and the thread are gone before the acceptor and io.
  asio::io_context io;
  std::optional<asio::executor_work_guard<asio::io_context::executor_type>> work;
  std::unique_ptr<tcp::acceptor> acceptor;
  std::unique_ptr<asio::steady_timer> retry_timer;
  std::unique_ptr<asio::thread_pool> pool;
  std::thread io_thread;

  void doAccept();
  void accept(tcp::socket socket);
  void track(const std::shared_ptr<Session>& s);
  bool evictSlowest();  // frees the place of the longest wait for a request head
  const Handler* find(std::string_view path) const;
};

namespace {

bool isParseError(const beast::error_code& ec) {
  return &ec.category() == &bhttp::make_error_code(bhttp::error::bad_target).category();
}

// One connection: read a request, hand it to the handler pool, write the answer, repeat while
// keep-alive holds. Everything here runs on the connection's strand.
using SteadyClock = std::chrono::steady_clock;

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, HttpServer::Impl& server, std::string remote,
          std::unique_ptr<protocol::ConnectionLimits::Slot> slot)
      : stream_(std::move(socket)),
        server_(server),
        remote_(std::move(remote)),
        slot_(std::move(slot)) {}

  // Without a slot (over the caps): answer 503 without reading and close.
  void start() {
    asio::dispatch(stream_.get_executor(), [self = shared_from_this()] {
      if (!self->holdsSlot()) {
        self->reply(Response::jsonError(503, "too many connections"), 11, false);
      } else {
        self->doRead();
      }
    });
  }

  bool holdsSlot() {
    std::lock_guard lock(slot_mu_);
    return slot_ != nullptr;
  }
  // Since when this connection has waited for a request head (0: it is not waiting).
  std::int64_t headWaitSince() const { return head_wait_since_.load(); }

  // From any thread: gives the connection's place back now (for a newcomer) and closes it.
  void evict() {
    {
      std::lock_guard lock(slot_mu_);
      slot_.reset();
    }
    head_wait_since_.store(0);
    close();
  }

  // From any thread: closes the socket; pending operations finish with an error.
  void close() {
    asio::post(stream_.get_executor(), [self = shared_from_this()] {
      beast::error_code ec;
      self->stream_.socket().shutdown(tcp::socket::shutdown_both, ec);
      self->stream_.close();
    });
  }

 private:
  void doRead() {
    if (server_.stopping.load()) return;
    parser_.emplace();
    parser_->body_limit(server_.options.max_body_bytes);
    parser_->header_limit(static_cast<std::uint32_t>(server_.options.max_header_bytes));
    // The first head: header_timeout (or read_timeout, if shorter: a whole request must fit).
    stream_.expires_after(
        served_ == 0 ? std::min(server_.options.header_timeout, server_.options.read_timeout)
                     : server_.options.idle_timeout);
    head_wait_since_.store(SteadyClock::now().time_since_epoch().count());
    // The head first: a client that sent "Expect: 100-continue" (libcurl, for bodies over
    // 1 KiB) waits for "100 Continue" before it sends the body.
    bhttp::async_read_header(
        stream_, buffer_, *parser_,
        [self = shared_from_this()](beast::error_code ec, std::size_t) { self->onHeader(ec); });
  }

  void onHeader(beast::error_code ec) {
    head_wait_since_.store(0);
    if (ec) return onRead(ec);
    stream_.expires_after(server_.options.read_timeout);
    if (beast::iequals(parser_->get()[bhttp::field::expect], "100-continue")) {
      auto cont = std::make_shared<bhttp::response<bhttp::empty_body>>(bhttp::status::continue_,
                                                                       parser_->get().version());
      bhttp::async_write(stream_, *cont,
                         [self = shared_from_this(), cont](beast::error_code e, std::size_t) {
                           if (e) return;
                           self->readBody();
                         });
      return;
    }
    readBody();
  }

  void readBody() {
    bhttp::async_read(
        stream_, buffer_, *parser_,
        [self = shared_from_this()](beast::error_code ec, std::size_t) { self->onRead(ec); });
  }

  void onRead(beast::error_code ec) {
    if (ec == bhttp::error::end_of_stream) return shutdown();
    if (ec == bhttp::error::body_limit) {
      return reply(
          Response::jsonError(413, "request body over " +
                                       std::to_string(server_.options.max_body_bytes) + " bytes"),
          11, false);
    }
    if (ec == bhttp::error::header_limit) {
      return reply(Response::jsonError(431, "request head too large"), 11, false);
    }
    if (ec && isParseError(ec) && ec != bhttp::error::partial_message) {
      return reply(Response::jsonError(400, "malformed request: " + ec.message()), 11, false);
    }
    if (ec) return;  // timeout, reset, partial message: nothing to answer
    ++served_;
    bhttp::request<bhttp::string_body> req = parser_->release();
    auto request = std::make_shared<Request>();
    request->method = std::string(req.method_string());
    request->target = std::string(req.target());
    const std::size_t q = request->target.find('?');
    request->path = request->target.substr(0, q);
    if (q != std::string::npos) request->query = request->target.substr(q + 1);
    for (const auto& field : req) {
      std::string name(field.name_string());
      std::transform(name.begin(), name.end(), name.begin(),
                     [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      request->headers[name] = std::string(field.value());
    }
    request->body = std::move(req.body());
    request->remote = remote_;
    const unsigned version = req.version();
    const bool keep_alive = req.keep_alive();
    const bool head = req.method() == bhttp::verb::head;
    asio::post(*server_.pool, [self = shared_from_this(), request, version, keep_alive, head] {
      Response res = self->handle(*request);
      asio::post(self->stream_.get_executor(),
                 [self, res = std::move(res), version, keep_alive, head]() mutable {
                   self->reply(std::move(res), version, keep_alive, head);
                 });
    });
  }

  Response handle(const Request& request) {
    const Handler* h = server_.find(request.path);
    if (h == nullptr) return Response::jsonError(404, "no such resource: " + request.path);
    try {
      return (*h)(request);
    } catch (const std::exception& e) {
      spdlog::warn("http: {} {} failed: {}", request.method, request.path, e.what());
      return Response::jsonError(500, std::string("internal error: ") + e.what());
    } catch (...) {
      return Response::jsonError(500, "internal error");
    }
  }

  // `head`: the answer to a HEAD request — the GET's headers and length, no body.
  void reply(Response r, unsigned version, bool keep_alive, bool head = false) {
    auto res = std::make_shared<bhttp::response<bhttp::string_body>>(
        static_cast<bhttp::status>(r.status), version);
    res->set(bhttp::field::server, server_.options.server_name);
    res->set(bhttp::field::content_type, r.content_type);
    for (const auto& [name, value] : r.headers) res->set(name, value);
    res->keep_alive(keep_alive && !server_.stopping.load());
    if (head) {
      res->content_length(r.body.size());
    } else {
      res->body() = std::move(r.body);
      res->prepare_payload();
    }
    stream_.expires_after(server_.options.write_timeout);
    bhttp::async_write(stream_, *res,
                       [self = shared_from_this(), res](beast::error_code ec, std::size_t) {
                         if (ec) return;  // the client went away: drop the connection
                         if (!res->keep_alive()) return self->shutdown();
                         self->doRead();
                       });
  }

  // Ends the connection gracefully: FIN, then discard input for up to `kLinger` so a client
  // still sending (an oversized body) reads our answer instead of a reset.
  void shutdown() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
    stream_.expires_after(kLinger);
    drain();
  }

  void drain() {
    stream_.async_read_some(asio::buffer(drain_buf_),
                            [self = shared_from_this()](beast::error_code ec, std::size_t) {
                              if (!ec) self->drain();
                            });
  }

  static constexpr std::chrono::milliseconds kLinger{1'000};
  std::array<char, 4096> drain_buf_{};

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::optional<bhttp::request_parser<bhttp::string_body>> parser_;
  HttpServer::Impl& server_;
  std::uint64_t served_ = 0;
  std::string remote_;
  std::mutex slot_mu_;
  std::unique_ptr<protocol::ConnectionLimits::Slot> slot_;
  std::atomic<std::int64_t> head_wait_since_{0};
};

}  // namespace

void HttpServer::Impl::track(const std::shared_ptr<Session>& s) {
  std::lock_guard lock(mu);
  std::erase_if(sessions, [](const std::weak_ptr<Session>& w) { return w.expired(); });
  sessions.push_back(s);
}

bool HttpServer::Impl::evictSlowest() {
  std::shared_ptr<Session> victim;
  {
    std::lock_guard lock(mu);
    std::int64_t oldest = 0;
    for (const auto& w : sessions) {
      auto s = w.lock();
      if (!s) continue;
      const std::int64_t since = s->headWaitSince();
      if (since != 0 && (victim == nullptr || since < oldest) && s->holdsSlot()) {
        victim = s;
        oldest = since;
      }
    }
  }
  if (!victim) return false;
  victim->evict();
  return true;
}

void HttpServer::Impl::accept(tcp::socket socket) {
  beast::error_code ec;
  const auto ep = socket.remote_endpoint(ec);
  const std::string remote = ec ? std::string("?") : ep.address().to_string();
  protocol::ConnectionLimits::Verdict why{};
  auto slot = limits->admit(remote, &why);
  if (!slot && why == protocol::ConnectionLimits::Verdict::kTotalFull && evictSlowest())
    slot = limits->admit(remote, &why);
  if (!slot) spdlog::warn("http: refused a connection from {} (connection caps)", remote);
  auto s = std::make_shared<Session>(std::move(socket), *this, remote, std::move(slot));
  track(s);
  s->start();
}

void HttpServer::Impl::doAccept() {
  acceptor->async_accept(asio::make_strand(io), [this](beast::error_code ec, tcp::socket socket) {
    if (stopping.load() || !acceptor->is_open()) return;
    if (!ec) {
      accept(std::move(socket));
      doAccept();
      return;
    }
    // EMFILE and the like: back off briefly instead of spinning on the error.
    spdlog::warn("http: accept failed: {}", ec.message());
    retry_timer->expires_after(std::chrono::milliseconds(50));
    retry_timer->async_wait([this](beast::error_code e) {
      if (!e && !stopping.load()) doAccept();
    });
  });
}

HttpServer::HttpServer(HttpOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}

HttpServer::~HttpServer() {
  stop();
}

void HttpServer::route(std::string path, Handler handler) {
  impl_->exact[std::move(path)] = std::move(handler);
}

void HttpServer::routePrefix(std::string prefix, Handler handler) {
  impl_->prefixes.emplace_back(std::move(prefix), std::move(handler));
}

const Handler* HttpServer::find(std::string_view path) const {
  return impl_->find(path);
}

const Handler* HttpServer::Impl::find(std::string_view path) const {
  const auto it = exact.find(std::string(path));
  if (it != exact.end()) return &it->second;
  const Handler* best = nullptr;
  std::size_t best_len = 0;
  for (const auto& [prefix, handler] : prefixes) {
    if (path.substr(0, prefix.size()) == prefix && (best == nullptr || prefix.size() > best_len)) {
      best = &handler;
      best_len = prefix.size();
    }
  }
  return best;
}

std::optional<std::string> HttpServer::start() {
  Impl& m = *impl_;
  std::lock_guard lock(m.mu);
  if (m.started) return "already started";
  beast::error_code ec;
  const auto address = asio::ip::make_address(m.options.address, ec);
  if (ec) return "bad HTTP address '" + m.options.address + "': " + ec.message();
  const tcp::endpoint at(address, m.options.port);
  auto acceptor = std::make_unique<tcp::acceptor>(m.io);
  acceptor->open(at.protocol(), ec);
  if (!ec) acceptor->set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) acceptor->bind(at, ec);
  if (!ec) acceptor->listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    return "cannot listen for HTTP on " + m.options.address + ":" + std::to_string(m.options.port) +
           ": " + ec.message();
  }
  m.acceptor = std::move(acceptor);
  m.retry_timer = std::make_unique<asio::steady_timer>(m.io);
  m.port = m.acceptor->local_endpoint().port();
  m.limits = protocol::ConnectionLimits::create(
      {m.options.max_connections_per_address, m.options.max_connections});
  m.pool = std::make_unique<asio::thread_pool>(std::max(1, m.options.handler_threads));
  m.work.emplace(m.io.get_executor());
  m.doAccept();
  m.io_thread = std::thread([&m] { m.io.run(); });
  m.started = true;
  return std::nullopt;
}

void HttpServer::stop() {
  Impl& m = *impl_;
  {
    std::lock_guard lock(m.mu);
    if (!m.started || m.stopped) return;
    m.stopped = true;
  }
  m.stopping.store(true);
  asio::post(m.io, [&m] {
    beast::error_code ec;
    m.acceptor->close(ec);
    m.retry_timer->cancel();
  });
  {
    std::lock_guard lock(m.mu);
    for (const auto& w : m.sessions) {
      if (auto s = w.lock()) s->close();
    }
    m.sessions.clear();
  }
  // Handlers still running finish; their replies meet closed sockets and end there.
  m.pool->join();
  m.work.reset();
  if (m.io_thread.joinable()) m.io_thread.join();
}

std::uint16_t HttpServer::port() const {
  return impl_->port;
}

const HttpOptions& HttpServer::options() const {
  return impl_->options;
}

}  // namespace ghostball::server::http
