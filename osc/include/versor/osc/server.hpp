// The OSC server's transport: one UDP socket (read by recvmmsg, up to 64 datagrams a call; its receive
// buffer as large as net.core.rmem_max allows; the kernel's drops counted) and one TCP listener on the same port number
// and bind address (127.0.0.1 unless told otherwise), a thread that polls them, hands each packet to the Dispatcher
// with the peer it came from, keeps the Dispatcher's timed commands flowing into the engine, observes the audio clock,
// and sends what the Outbox holds: replies to their peer (rate-limited per peer: a token bucket, what does not fit is
// counted, not sent), the state stream to every subscriber. TCP carries OSC packets each prefixed by its size (a 32-bit
// big-endian count, OSC 1.0's stream framing). A peer not on the allow-list gets nothing (its packets are counted as
// not_allowed). A UDP subscriber's stream goes through a socket connected to it, so that a vanished client's refusals
// (ICMP port unreachable) are seen: after three failed sends it is dropped, as a TCP peer whose
// connection fails.
//
//     versor::osc::Server server({.bind = "127.0.0.1", .port = 57130}, dispatcher, outbox, shared);  // throws
//     server.start();   ...   server.stop();
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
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
  std::atomic<std::uint64_t> kernel_drops{0};    // UDP datagrams the kernel dropped, its receive buffer full
  std::atomic<std::uint64_t> udp_batches{0};     // recvmmsg calls that returned datagrams
  std::atomic<std::uint64_t> receive_buffer{0};  // the UDP socket's receive buffer, bytes (as the kernel reports)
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

  // Peers of another transport (the OSCQuery WebSocket, oscquery_server.hpp) are numbered from here up:
  // their packets come through inject (any thread; dispatched on the OSC thread as a UDP packet is) and
  // the replies to them go to on_external (called on the OSC thread; set before start). False when 4096
  // injected packets already wait (the OSC thread far behind): the packet is not taken.
  static constexpr Peer external_peers = 1 << 20;
  [[nodiscard]] bool inject(std::string bytes, Peer from);
  std::function<void(Peer, const std::string&)> on_external;
  // The state stream to an external peer that sent /notify 1 (OSC thread; set before start): false when
  // the peer is gone, which ends its subscription.
  std::function<bool(Peer, const std::string&)> on_external_stream;
  // Parses an allow-list entry; false when it is not an IPv4 address or a.b.c.d/n.
  [[nodiscard]] static bool parse_allow(const std::string& entry, std::uint32_t& address, std::uint32_t& mask);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int port_ = 0;
  ServerCounters counters_;
};

}  // namespace versor::osc
