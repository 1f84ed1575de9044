// The OSC server's transport: one UDP socket and one TCP listener on the same port number and bind
// address (127.0.0.1 unless told otherwise), a thread that polls them, hands each packet to the
// Dispatcher with the peer it came from, keeps the Dispatcher's timed commands flowing into the engine,
// observes the audio clock, and sends what the Outbox holds: replies to their peer (rate-limited per
// peer: a token bucket, what does not fit is counted, not sent), the state stream to every subscriber.
// TCP carries OSC packets each prefixed by its size (a 32-bit big-endian count, OSC 1.0's stream
// framing). A peer not on the allow-list gets nothing (its packets are counted as not_allowed). A UDP
// subscriber's stream goes through a socket connected to it, so that a vanished client's refusals
// (ICMP port unreachable) are seen: after three failed sends it is dropped, as a TCP peer whose
// connection fails.
//
//     versor::osc::Server server({.bind = "127.0.0.1", .port = 57130}, dispatcher, outbox, shared);  // throws
//     server.start();   ...   server.stop();
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "versor/osc/commands.hpp"
#include "versor/osc/dispatcher.hpp"

namespace versor::osc {

struct ServerOptions {
  std::string bind = "127.0.0.1";
  int port = 57130;                // 0: any free port (port() tells which)
  std::vector<std::string> allow;  // IPv4 addresses or a.b.c.d/n; empty: everyone
  double reply_rate = 200;         // replies per second per peer
  double reply_burst = 100;
  std::size_t max_tcp_packet = 1 << 20;
};

struct ServerCounters {
  std::atomic<std::uint64_t> replies{0}, replies_suppressed{0}, stream_packets{0}, dropped_peers{0}, tcp_connections{0};
};

class Server {
 public:
  Server(ServerOptions options, Dispatcher& dispatcher, Outbox& outbox, Shared& shared);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  void start();
  // Stops the thread and closes every socket.
  void stop();
  [[nodiscard]] int port() const noexcept { return port_; }
  [[nodiscard]] const ServerCounters& counters() const noexcept { return counters_; }
  // Parses an allow-list entry; false when it is not an IPv4 address or a.b.c.d/n.
  [[nodiscard]] static bool parse_allow(const std::string& entry, std::uint32_t& address, std::uint32_t& mask);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int port_ = 0;
  ServerCounters counters_;
};

}  // namespace versor::osc
