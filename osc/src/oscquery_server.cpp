// The OSCQuery server (oscquery_server.hpp): HTTP and WebSocket by Boost.Beast over one Asio thread.
#include "versor/osc/oscquery_server.hpp"

#include <algorithm>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <deque>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <thread>
#include <unordered_map>
#include <unordered_set>

#include "versor/osc/origin.hpp"
#include "versor/osc/page.hpp"
#include "versor/osc/server.hpp"
#include "versor/osc/web_files.hpp"

namespace versor::osc {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using Clock = std::chrono::steady_clock;

std::int64_t ticks(Clock::time_point t) noexcept { return t.time_since_epoch().count(); }

int hex(char c) noexcept {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// A URL path's %XX escapes decoded (false when one is malformed).
bool percent_decode(std::string_view in, std::string& out) {
  out.clear();
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i] != '%') {
      out += in[i];
      continue;
    }
    if (i + 2 >= in.size() || hex(in[i + 1]) < 0 || hex(in[i + 2]) < 0) return false;
    out += static_cast<char>(hex(in[i + 1]) * 16 + hex(in[i + 2]));
    i += 2;
  }
  return true;
}

bool same_value(const Value& a, const Value& b) noexcept { return a.numbers == b.numbers && a.text == b.text; }

}  // namespace

struct QueryServer::Impl {
  struct Http;
  struct Ws;

  // first, so that it can be destroyed (with the handlers and the connections they hold) while the rest
  // is still alive
  std::unique_ptr<net::io_context> io = std::make_unique<net::io_context>(1);
  std::optional<tcp::acceptor> acceptor{std::in_place, *io};
  QueryOptions options;
  Shared& shared;
  QueryCounters& counters;
  std::function<bool(std::string, Peer)>& on_packet;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> allow;
  std::thread thread;
  bool running = false;

  // shared by the render and the io thread
  std::mutex mutex;
  std::shared_ptr<const Snapshot> latest;
  std::shared_ptr<const AddressSpace> current;  // the newest address space published
  std::string layout = "{}";  // the browser surface's /web/layout.json (page.hpp), of the newest patch
  std::atomic<std::int64_t> wanted_until{0};
  std::atomic<int> ws_clients{0};
  bool closed = false;  // stopped: nothing more is posted
  // the WebSocket clients open now, for the OSC thread's state stream (stream(): a gone one is dropped)
  std::mutex open_mutex;
  std::unordered_set<Peer> open_peers;
  void opened(Peer p, bool on) {
    std::lock_guard lock(open_mutex);
    if (on)
      open_peers.insert(p);
    else
      open_peers.erase(p);
  }
  bool is_open(Peer p) {
    std::lock_guard lock(open_mutex);
    return open_peers.count(p) > 0;
  }

  // the render thread's
  std::shared_ptr<const AddressSpace> published;

  // the io thread's
  std::shared_ptr<const QueryTree> tree;
  std::shared_ptr<const AddressSpace> told;  // the tree the WebSocket clients know
  std::unordered_map<Peer, std::weak_ptr<Ws>> clients;
  Peer next_peer = Server::external_peers;
  int connections = 0;

  Impl(QueryOptions o, Shared& s, QueryCounters& c, std::function<bool(std::string, Peer)>& p)
      : options(std::move(o)), shared(s), counters(c), on_packet(p) {}
  ~Impl() { close(); }

  void close() {
    {
      std::lock_guard lock(mutex);
      closed = true;
    }
    acceptor.reset();
    io.reset();
  }

  // Any thread: f on the io thread, unless stopped.
  template <class F>
  void post(F&& f) {
    std::lock_guard lock(mutex);
    if (!closed) net::post(*io, std::forward<F>(f));
  }

  bool allowed(const tcp::endpoint& e) const {
    if (allow.empty()) return true;
    if (!e.address().is_v4()) return false;
    const std::uint32_t x = e.address().to_v4().to_uint();
    return std::any_of(allow.begin(), allow.end(), [&](const auto& a) { return (x & a.second) == a.first; });
  }

  const QueryTree& tree_of(const std::shared_ptr<const AddressSpace>& space) {
    if (!tree || tree->space() != space) tree = std::make_shared<QueryTree>(space);
    return *tree;
  }

  std::shared_ptr<const Snapshot> snapshot() {
    std::lock_guard lock(mutex);
    if (latest && latest->space == current) return latest;
    // no values yet for the newest tree: its structure with no values
    auto s = std::make_shared<Snapshot>();
    s->space = current ? current : std::make_shared<AddressSpace>();
    return s;
  }

  void want() noexcept { wanted_until.store(ticks(Clock::now() + options.interest), std::memory_order_relaxed); }

  void accept();
  void on_snapshot();
  void space_changed(const std::shared_ptr<const AddressSpace>& after);
};

// One HTTP connection: requests read (headers bounded), answered, kept alive; an upgrade hands the
// socket to a Ws.
struct QueryServer::Impl::Http : std::enable_shared_from_this<Http> {
  Impl& m;
  beast::tcp_stream stream;
  beast::flat_buffer buffer;
  std::optional<http::request_parser<http::string_body>> parser;
  http::request<http::string_body> request;
  std::shared_ptr<http::response<http::string_body>> response;
  net::steady_timer timer;
  bool upgraded = false;
  bool page_response = false;  // the answer is the browser surface's (web_headers)

  Http(Impl& impl, tcp::socket socket) : m(impl), stream(std::move(socket)), timer(*impl.io) { ++m.connections; }
  ~Http() {
    if (!upgraded) --m.connections;
  }

  void read() {
    page_response = false;
    parser.emplace();
    parser->header_limit(static_cast<std::uint32_t>(m.options.max_header));
    parser->body_limit(m.options.max_body);
    stream.expires_after(m.options.read_timeout);
    http::async_read(stream, buffer, *parser,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

  void on_read(beast::error_code ec) {
    if (ec == http::error::end_of_stream || ec == beast::error::timeout || ec == net::error::operation_aborted ||
        ec == net::error::connection_reset || ec == net::error::eof)
      return close();
    if (ec == http::error::header_limit) {
      m.counters.headers_too_large.fetch_add(1, std::memory_order_relaxed);
      return error(http::status::request_header_fields_too_large,
                   "the request's headers are larger than " + std::to_string(m.options.max_header) + " bytes", true);
    }
    if (ec == http::error::body_limit) {
      m.counters.bodies_too_large.fetch_add(1, std::memory_order_relaxed);
      return error(http::status::payload_too_large, "a request body (a GET has none)", true);
    }
    if (ec) {
      m.counters.bad_requests.fetch_add(1, std::memory_order_relaxed);
      return error(http::status::bad_request, "not an HTTP/1 request: " + ec.message(), true);
    }
    request = parser->release();
    m.counters.requests.fetch_add(1, std::memory_order_relaxed);
    if (websocket::is_upgrade(request)) {
      const beast::string_view origin = request[http::field::origin], host = request[http::field::host];
      if (!origin_allowed({origin.data(), origin.size()}, {host.data(), host.size()}, m.options.origins)) {
        m.counters.bad_origins.fetch_add(1, std::memory_order_relaxed);
        return error(http::status::forbidden,
                     "a WebSocket from the page at " + std::string(origin) + ", not one of this server's (" +
                         std::string(host) + "): `versor run --web-origin " + std::string(origin) + "` allows it",
                     true);
      }
      return upgrade();
    }
    if (request.method() != http::verb::get && request.method() != http::verb::head) {
      m.counters.bad_methods.fetch_add(1, std::memory_order_relaxed);
      return error(http::status::method_not_allowed,
                   "method " + std::string(request.method_string()) + " (only GET, HEAD and the WebSocket upgrade)",
                   false);
    }
    const std::string_view target(request.target().data(), request.target().size());
    const std::size_t q = target.find('?');
    const std::string_view query = q == std::string_view::npos ? std::string_view() : target.substr(q + 1);
    std::string path;
    if (!percent_decode(target.substr(0, q), path) || path.empty() || path.front() != '/') {
      m.counters.bad_requests.fetch_add(1, std::memory_order_relaxed);
      return error(http::status::bad_request, "not an OSC path: " + std::string(target.substr(0, q)), false);
    }
    if (web(path, query)) return;  // the browser surface's files
    while (path.size() > 1 && path.back() == '/') path.pop_back();
    if (query == "HOST_INFO") return answer(http::status::ok, host_info_json(m.options.host));
    // values wanted: the snapshot of a frame at least as new as this request's
    m.want();
    wait(m.shared.frames.load(std::memory_order_relaxed), Clock::now() + m.options.fresh_wait, std::move(path),
         std::string(query));
  }

  void wait(std::uint64_t frame, Clock::time_point until, std::string path, std::string query) {
    const auto s = m.snapshot();
    const bool fresh = s->frame >= frame && !s->values.empty();
    if (!fresh && Clock::now() < until) {
      timer.expires_after(std::chrono::milliseconds(2));
      timer.async_wait([self = shared_from_this(), frame, until, path = std::move(path),
                        query = std::move(query)](beast::error_code ec) mutable {
        if (!ec) self->wait(frame, until, std::move(path), std::move(query));
      });
      return;
    }
    if (!fresh) m.counters.stale_answers.fetch_add(1, std::memory_order_relaxed);
    const QueryTree& tree = m.tree_of(s->space);
    if (query.empty()) {
      std::string body = tree.json(path, *s);
      if (body.empty()) {
        m.counters.not_found.fetch_add(1, std::memory_order_relaxed);
        return answer(http::status::not_found,
                      nlohmann::ordered_json{{"ERROR", "no node at " + path}, {"PATH", path}}.dump());
      }
      return answer(http::status::ok, std::move(body));
    }
    std::string body;
    const int status = tree.attribute(path, query, *s, body);
    if (status == 404) m.counters.not_found.fetch_add(1, std::memory_order_relaxed);
    if (status == 400) m.counters.bad_requests.fetch_add(1, std::memory_order_relaxed);
    answer(static_cast<http::status>(status), std::move(body));
  }

  // The browser surface: /web/... served from the web folder, /web/layout.json generated, and a browser's
  // GET / sent to /web/ (an OSCQuery client asks for JSON, not text/html). False: not one of these.
  bool web(const std::string& path, std::string_view query) {
    const bool page = path == "/web" || path.rfind("/web/", 0) == 0;
    const bool browser = path == "/" && query.empty() &&
                         request[http::field::accept].find("text/html") != beast::string_view::npos;
    if (!page && !browser) return false;
    page_response = true;
    if (browser || path == "/web") {
      answer(http::status::found, "", false, "/web/");
      return true;
    }
    WebFile f;
    if (path == "/web/layout.json") {
      std::lock_guard lock(m.mutex);
      f = {200, "application/json", m.layout};
    } else if (m.options.web_root.empty()) {
      f = {404, "application/json",
           nlohmann::ordered_json{{"ERROR", "this server has no browser surface (versor run --web-root)"},
                                  {"PATH", path}}
               .dump()};
    } else {
      f = web_file(m.options.web_root, std::string_view(path).substr(4));
    }
    if (f.status == 200) m.counters.files.fetch_add(1, std::memory_order_relaxed);
    if (f.status == 404) m.counters.not_found.fetch_add(1, std::memory_order_relaxed);
    if (f.status == 403) m.counters.bad_requests.fetch_add(1, std::memory_order_relaxed);
    answer(static_cast<http::status>(f.status), std::move(f.body), false, "", f.type);
    return true;
  }

  void error(http::status status, const std::string& why, bool close_after) {
    answer(status, nlohmann::ordered_json{{"ERROR", why}}.dump(), close_after);
  }

  void answer(http::status status, std::string body, bool close_after = false, const std::string& location = {},
              const std::string& type = "application/json") {
    response = std::make_shared<http::response<http::string_body>>(status, request.version() ? request.version() : 11);
    response->set(http::field::server, "versor");
    if (status != http::status::no_content) {
      response->set(http::field::content_type, type);
      response->body() = std::move(body);
    }
    if (!location.empty()) response->set(http::field::location, location);
    if (page_response) web_headers(*response);
    if (status == http::status::method_not_allowed) response->set(http::field::allow, "GET, HEAD");
    response->keep_alive(!close_after && request.keep_alive());
    response->prepare_payload();
    if (request.method() == http::verb::head) {  // GET's headers, its length included, and no body
      const std::size_t length = response->body().size();
      response->body().clear();
      response->content_length(length);
    }
    stream.expires_after(m.options.read_timeout);
    http::async_write(stream, *response, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec || !self->response->keep_alive()) return self->close();
      self->request = {};
      self->read();
    });
  }

  // The page's files: always asked again (a restarted server may serve new ones), never guessed at, and
  // nothing but this server's own files and WebSocket reached from them.
  static void web_headers(http::response<http::string_body>& r) {
    r.set(http::field::cache_control, "no-cache");
    r.set("X-Content-Type-Options", "nosniff");
    r.set("Content-Security-Policy", "default-src 'self'; connect-src 'self'; img-src 'self' data:");
  }

  void close() {
    beast::error_code ec;
    stream.socket().shutdown(tcp::socket::shutdown_send, ec);
    stream.close();
  }

  void upgrade();
};

// One WebSocket client: LISTEN/IGNORE, OSC packets both ways, notifications; writes queued one at a time.
struct QueryServer::Impl::Ws : std::enable_shared_from_this<Ws> {
  Impl& m;
  websocket::stream<beast::tcp_stream> ws;
  beast::flat_buffer buffer;
  Peer peer;
  std::unordered_map<std::string, std::optional<Value>> listens;  // address → the value last pushed
  std::deque<std::pair<std::string, bool>> queue;                 // (bytes, binary)
  std::size_t queued = 0;
  bool writing = false, open = false, dropped = false;
  bool bundled = false;  // the browser surface's socket (ws://host/web/): a frame's values in one bundle
  std::string bundle;    // the values of this snapshot so far, when bundled
  double tokens;
  Clock::time_point refill = Clock::now();

  Ws(Impl& impl, beast::tcp_stream&& s)
      : m(impl), ws(std::move(s)), peer(impl.next_peer++), tokens(impl.options.reply_burst) {
    ++m.connections;
  }
  ~Ws() {
    --m.connections;
    if (open) m.ws_clients.fetch_sub(1), m.shared.web_clients.fetch_sub(1), m.opened(peer, false);
    m.clients.erase(peer);
  }

  void start(http::request<http::string_body> req) {
    beast::get_lowest_layer(ws).expires_never();  // the WebSocket's own timeouts from here
    websocket::stream_base::timeout t{};
    t.handshake_timeout = std::chrono::seconds(5);
    t.idle_timeout = m.options.ws_idle;
    t.keep_alive_pings = true;
    ws.set_option(t);
    ws.read_message_max(m.options.max_ws_message);
    ws.set_option(websocket::stream_base::decorator(
        [](websocket::response_type& res) { res.set(http::field::server, "versor"); }));
    ws.async_accept(req, [self = shared_from_this()](beast::error_code ec) {
      if (ec) {
        // Beast has answered the request with 400 (or 426 for another version) and why
        self->m.counters.bad_upgrades.fetch_add(1, std::memory_order_relaxed);
        return;
      }
      self->open = true;
      self->m.opened(self->peer, true);
      self->m.ws_clients.fetch_add(1);
      self->m.shared.web_clients.fetch_add(1);
      self->m.counters.websockets.fetch_add(1, std::memory_order_relaxed);
      self->m.clients[self->peer] = self->weak_from_this();
      self->read();
    });
  }

  void read() {
    ws.async_read(buffer, [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

  void on_read(beast::error_code ec) {
    if (ec) {
      if (ec != websocket::error::closed && !dropped)
        m.counters.dropped_clients.fetch_add(1, std::memory_order_relaxed);
      return;  // the last handler gone, the client is forgotten
    }
    const auto data = buffer.data();
    std::string bytes(static_cast<const char*>(data.data()), data.size());
    buffer.consume(buffer.size());
    if (ws.got_text())
      command(bytes);
    else
      packet(std::move(bytes));
    read();
  }

  void command(const std::string& text) {
    const auto j = nlohmann::json::parse(text, nullptr, false);
    const auto bad = [&] { m.counters.bad_requests.fetch_add(1, std::memory_order_relaxed); };
    if (j.is_discarded() || !j.is_object() || !j.contains("COMMAND") || !j["COMMAND"].is_string() ||
        !j.contains("DATA") || !j["DATA"].is_string())
      return bad();
    const std::string c = j["COMMAND"], path = j["DATA"];
    if (c == "LISTEN") {
      if (listens.size() < 65536) listens.emplace(path, std::nullopt);
    } else if (c == "IGNORE") {
      listens.erase(path);
    } else {
      bad();
    }
  }

  void packet(std::string bytes) {
    m.counters.packets.fetch_add(1, std::memory_order_relaxed);
    if (!m.on_packet || !m.on_packet(std::move(bytes), peer)) m.counters.packets_refused.fetch_add(1);
  }

  void reply(std::string bytes) {
    const auto now = Clock::now();
    tokens = std::min(m.options.reply_burst,
                      tokens + m.options.reply_rate * std::chrono::duration<double>(now - refill).count());
    refill = now;
    if (tokens < 1) {
      m.counters.replies_suppressed.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    tokens -= 1;
    send(std::move(bytes), true);
  }

  void send(std::string bytes, bool binary) {
    if (!open || dropped) return;
    if (queued + bytes.size() > m.options.ws_queue_bytes) {
      // it cannot keep up: dropped rather than held in memory
      dropped = true;
      m.counters.dropped_clients.fetch_add(1, std::memory_order_relaxed);
      beast::get_lowest_layer(ws).close();
      return;
    }
    queued += bytes.size();
    queue.emplace_back(std::move(bytes), binary);
    if (!writing) write();
  }

  void write() {
    writing = true;
    ws.binary(queue.front().second);
    ws.async_write(net::buffer(queue.front().first), [self = shared_from_this()](beast::error_code ec, std::size_t) {
      self->queued -= self->queue.front().first.size();
      self->queue.pop_front();
      self->writing = false;
      if (ec) return;  // the read fails too and ends the client
      if (!self->queue.empty()) self->write();
    });
  }

  // A new snapshot: each listened node whose value differs from what was last pushed.
  void values(const Snapshot& s) {
    for (auto& [address, last] : listens) {
      const int i = s.space->find(address);
      if (i < 0 || static_cast<std::size_t>(i) >= s.values.size()) continue;
      const Value& v = s.values[static_cast<std::size_t>(i)];
      if ((*s.space)[i].value_types.empty() || (last && same_value(*last, v))) continue;
      last = v;
      m.counters.pushed.fetch_add(1, std::memory_order_relaxed);
      if (bundled)
        add_to_bundle(value_message((*s.space)[i], v));
      else
        send(value_message((*s.space)[i], v), true);
    }
    if (bundled) send_bundle();
  }

  // The browser surface's values: one OSC bundle (timetag 1, "immediately") a snapshot rather than a
  // WebSocket frame a value, so that a page keeps up with hundreds of values a frame; at most
  // max_ws_message bytes a bundle (more are sent as further bundles).
  void add_to_bundle(const std::string& message) {
    if (!bundle.empty() && bundle.size() + 4 + message.size() > m.options.max_ws_message) send_bundle();
    if (bundle.empty()) bundle.assign("#bundle\0\0\0\0\0\0\0\0\1", 16);
    const auto n = static_cast<std::uint32_t>(message.size());
    const char size[4] = {static_cast<char>(n >> 24), static_cast<char>(n >> 16), static_cast<char>(n >> 8),
                          static_cast<char>(n)};
    bundle.append(size, 4);
    bundle += message;
  }
  void send_bundle() {
    if (bundle.empty()) return;
    send(std::move(bundle), true);
    bundle.clear();
  }
};

void QueryServer::Impl::Http::upgrade() {
  upgraded = true;
  --m.connections;
  auto ws = std::make_shared<Ws>(m, std::move(stream));
  const std::string_view target(request.target().data(), request.target().size());
  ws->bundled = target == "/web" || target.rfind("/web/", 0) == 0;  // the browser surface's socket
  ws->start(std::move(request));
}

void QueryServer::Impl::accept() {
  acceptor->async_accept([this](beast::error_code ec, tcp::socket socket) {
    if (ec) {
      if (ec != net::error::operation_aborted) accept();
      return;
    }
    beast::error_code e;
    const auto from = socket.remote_endpoint(e);
    if (e || !allowed(from)) {
      counters.not_allowed.fetch_add(1, std::memory_order_relaxed);  // as OSC: nothing is sent back
      socket.close(e);
    } else if (connections >= options.max_connections) {
      counters.refused_connections.fetch_add(1, std::memory_order_relaxed);
      socket.close(e);
    } else {
      std::make_shared<Http>(*this, std::move(socket))->read();
    }
    accept();
  });
}

void QueryServer::Impl::on_snapshot() {
  std::shared_ptr<const Snapshot> s;
  {
    std::lock_guard lock(mutex);
    s = latest;
  }
  if (!s) return;
  for (auto& [peer, weak] : clients)
    if (auto c = weak.lock(); c && !c->listens.empty()) c->values(*s);
}

void QueryServer::Impl::space_changed(const std::shared_ptr<const AddressSpace>& after) {
  if (told && after && told != after) {
    const auto changes = diff(*told, *after);
    for (const auto& change : changes) {
      const std::string text = notification(change);
      for (auto& [peer, weak] : clients)
        if (auto c = weak.lock()) {
          counters.notifications.fetch_add(1, std::memory_order_relaxed);
          c->send(text, false);
        }
    }
  }
  told = after;
  if (after) (void)tree_of(after);  // indexed now rather than at the next request
}

QueryServer::QueryServer(QueryOptions options, Shared& shared)
    : impl_(std::make_unique<Impl>(std::move(options), shared, counters_, on_packet)) {
  Impl& m = *impl_;
  for (const auto& e : m.options.allow) {
    std::uint32_t a, k;
    if (!Server::parse_allow(e, a, k))
      throw std::runtime_error("--osc-allow: '" + e + "' is not an IPv4 address or a.b.c.d/n");
    m.allow.emplace_back(a, k);
  }
  beast::error_code ec;
  const auto address = net::ip::make_address_v4(m.options.bind, ec);
  if (ec) throw std::runtime_error("--osc-bind: '" + m.options.bind + "' is not an IPv4 address");
  const tcp::endpoint at(address, static_cast<std::uint16_t>(m.options.port));
  const std::string where = m.options.bind + ":" + std::to_string(m.options.port);
  m.acceptor->open(at.protocol(), ec);
  if (!ec) m.acceptor->set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) m.acceptor->bind(at, ec);
  if (!ec) m.acceptor->listen(net::socket_base::max_listen_connections, ec);
  if (ec) throw std::runtime_error("cannot listen on " + where + " (OSCQuery, TCP): " + ec.message());
  port_ = m.acceptor->local_endpoint().port();
  if (std::error_code fe; !m.options.web_root.empty() && !std::filesystem::is_directory(m.options.web_root, fe))
    throw std::runtime_error("--web-root: '" + m.options.web_root + "' is not a folder (the browser surface's files)");
}

QueryServer::~QueryServer() { stop(); }

void QueryServer::start() {
  Impl& m = *impl_;
  if (m.running) return;
  m.running = true;
  m.accept();
  m.thread = std::thread([&m] { m.io->run(); });
}

void QueryServer::stop() {
  if (!impl_) return;
  Impl& m = *impl_;
  if (m.running) {
    m.io->stop();
    if (m.thread.joinable()) m.thread.join();
    m.running = false;
  }
  // every socket closed with the handlers that held them; impl_ itself stays until the destructor, for
  // a render thread that still publishes
  if (m.io) m.close();
}

bool QueryServer::wanted() const noexcept {
  return impl_ && (impl_->ws_clients.load(std::memory_order_relaxed) > 0 ||
                   ticks(Clock::now()) < impl_->wanted_until.load(std::memory_order_relaxed));
}

void QueryServer::publish(std::shared_ptr<const AddressSpace> space, const scene::Scene& scene, std::uint64_t frame) {
  if (!impl_ || !space) return;
  Impl& m = *impl_;
  if (space != m.published) {
    m.published = space;
    std::string layout = page_layout(scene.patch()).json;  // a new tree: perhaps a new patch
    {
      std::lock_guard lock(m.mutex);
      m.current = space;
      m.layout = std::move(layout);
    }
    m.post([&m, space] { m.space_changed(space); });
  }
  if (!wanted()) return;
  auto s = std::make_shared<Snapshot>();
  s->space = space;
  s->frame = frame;
  s->values.resize(static_cast<std::size_t>(space->size()));
  for (int i = 0; i < space->size(); ++i) {
    const Node& n = (*space)[i];
    if ((static_cast<int>(n.access) & 1) && !n.value_types.empty())
      s->values[static_cast<std::size_t>(i)] = space->read(n, scene);
  }
  publish(std::move(s));
}

void QueryServer::publish(std::shared_ptr<const Snapshot> snapshot) {
  if (!impl_ || !snapshot) return;
  Impl& m = *impl_;
  {
    std::lock_guard lock(m.mutex);
    m.latest = std::move(snapshot);
    m.current = m.latest->space;
  }
  if (m.ws_clients.load(std::memory_order_relaxed) > 0) m.post([&m] { m.on_snapshot(); });
}

bool QueryServer::stream(Peer to, std::string bytes) {
  if (!impl_ || !impl_->is_open(to)) return false;
  Impl& m = *impl_;
  m.post([&m, to, bytes = std::move(bytes)]() mutable {
    if (const auto it = m.clients.find(to); it != m.clients.end())
      if (auto c = it->second.lock()) c->send(std::move(bytes), true);  // not rate-limited, as a UDP stream
  });
  return true;
}

void QueryServer::deliver(Peer to, std::string bytes) {
  if (!impl_) return;
  Impl& m = *impl_;
  m.post([&m, to, bytes = std::move(bytes)]() mutable {
    if (const auto it = m.clients.find(to); it != m.clients.end())
      if (auto c = it->second.lock()) c->reply(std::move(bytes));
  });
}

}  // namespace versor::osc
