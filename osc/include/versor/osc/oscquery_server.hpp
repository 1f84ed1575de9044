// The OSCQuery server: HTTP and WebSocket on one TCP port (Boost.Beast over Asio, one thread), bound to
// the OSC server's address and allow-list. HTTP GET answers with the tree as JSON (oscquery.hpp):
//
//     /                  the whole tree            /scene/ball        a subtree
//     /?HOST_INFO        the server's description  /voice/tone/frequency?VALUE   one attribute
//
// 404 (a JSON body naming the path) for an unknown path, 400 for an unknown attribute or a malformed
// request, 204 for an attribute the path has not, 405 for a method other than GET and HEAD, 431 for
// headers beyond max_header; each counted. The values are those of the Scene at the request: a Snapshot
// the render thread publishes after the frame the request arrived in (publish(); the HTTP thread never
// reads the Scene), waited for asynchronously (at most `fresh_wait`, then the latest is served).
//
// A request with the proposal's upgrade becomes a WebSocket: text frames {"COMMAND": "LISTEN", "DATA":
// "/path"} and "IGNORE" from the client; after a LISTEN, every change of the node's value (seen between
// two snapshots) is pushed as a binary frame holding the OSC message of its value; binary frames from the
// client are OSC packets, handed to on_packet with the client's Peer number (Server::inject dispatches
// them as UDP packets, validation and all) and the replies come back through deliver() as binary frames
// (rate-limited per client as the OSC server's are). A reload's changes go to every WebSocket client as
// {"COMMAND": "PATH_ADDED" | "PATH_REMOVED" | "PATH_CHANGED", "DATA": path}. A client that stops
// answering pings (idle past ws_idle) or cannot keep up (more than ws_queue_bytes waiting) is dropped.
//
// The browser surface (docs/browser.md): the files of `web_root` under /web/ as they are (GET /web/ is its
// index.html; only the file types of a page; nothing outside the folder), /web/layout.json the patch's
// page layout (page.hpp), and a browser's GET / (Accept: text/html) redirected to /web/. A WebSocket
// opened at /web/ (the page's) gets each snapshot's changed values as one OSC bundle, not a frame each.
//
//     versor::osc::QueryServer q({.bind = "127.0.0.1", .port = 57131, .host = {"versor", "127.0.0.1", 57130}}, shared);
//     q.on_packet = [&](std::string p, versor::osc::Peer from) { return server.inject(std::move(p), from); };
//     server.on_external = [&](versor::osc::Peer to, const std::string& p) { q.deliver(to, p); };
//     q.start();
//     q.publish(session.space(), session.scene(), shared.frames);   // render thread, after each frame
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "versor/osc/commands.hpp"
#include "versor/osc/oscquery.hpp"

namespace versor::osc {

struct QueryOptions {
  std::string bind = "127.0.0.1";
  int port = 57131;                // 0: any free port (port() tells which)
  std::vector<std::string> allow;  // as ServerOptions::allow
  HostInfo host;
  std::size_t max_header = 8192;       // bytes of a request's start line and headers
  std::size_t max_body = 4096;         // a GET has none; more is refused (413)
  std::size_t max_ws_message = 65536;  // a WebSocket message (an OSC packet: as a UDP datagram)
  int max_connections = 256;
  std::chrono::milliseconds read_timeout{10000};  // a request not complete by then: the connection closed
  std::chrono::milliseconds fresh_wait{500};
  std::chrono::milliseconds ws_idle{10000};  // pinged at half of it, dropped when silent for all of it
  std::size_t ws_queue_bytes = 4 << 20;
  double reply_rate = 200, reply_burst = 100;  // OSC replies per second per WebSocket client
  std::chrono::seconds interest{2};            // snapshots are taken while a request was this recent
  std::string web_root;                        // the browser surface's folder (web/); empty: none served
  std::vector<std::string> origins;            // pages served elsewhere that may open the WebSocket (origin.hpp)
};

struct QueryCounters {
  std::atomic<std::uint64_t> requests{0}, not_found{0}, bad_requests{0}, bad_methods{0}, headers_too_large{0},
      bodies_too_large{0}, bad_upgrades{0}, not_allowed{0}, refused_connections{0}, websockets{0}, dropped_clients{0},
      pushed{0}, packets{0}, packets_refused{0}, replies_suppressed{0}, notifications{0}, stale_answers{0},
      files{0},  // the browser surface's files served
      bad_origins{0};  // WebSocket upgrades from another site's page, refused (origin.hpp)
};

class QueryServer {
 public:
  // Binds (throws std::runtime_error when it cannot: a port in use, a bad address or allow-list).
  QueryServer(QueryOptions options, Shared& shared);
  ~QueryServer();
  QueryServer(const QueryServer&) = delete;
  QueryServer& operator=(const QueryServer&) = delete;

  void start();
  // Closes every connection and the listener, and joins the thread.
  void stop();
  [[nodiscard]] int port() const noexcept { return port_; }
  [[nodiscard]] const QueryCounters& counters() const noexcept { return counters_; }

  // Render thread, after each frame: the snapshot of every readable node when someone wants values (a
  // recent request, a WebSocket client), and a changed address space noticed (its notifications sent).
  void publish(std::shared_ptr<const AddressSpace> space, const scene::Scene& scene, std::uint64_t frame);
  // The same with the values already read (tests, benchmarks).
  void publish(std::shared_ptr<const Snapshot> snapshot);
  // Whether the next publish would read the values (someone wants them).
  [[nodiscard]] bool wanted() const noexcept;

  // A WebSocket client's OSC packet: true when it was taken (set before start).
  std::function<bool(std::string bytes, Peer from)> on_packet;
  // Any thread: an OSC reply to a WebSocket client (a Peer ≥ Server::external_peers).
  void deliver(Peer to, std::string bytes);
  // Any thread: a packet of the state stream to a WebSocket client that sent /notify 1 (not rate-limited);
  // false when that client is gone (the OSC server then drops its subscription).
  [[nodiscard]] bool stream(Peer to, std::string bytes);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int port_ = 0;
  QueryCounters counters_;
};

}  // namespace versor::osc
