// The OSC server's transport (server.hpp): UDP and TCP sockets, one polling thread.
#include "versor/osc/server.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <linux/sock_diag.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <unordered_map>

namespace versor::osc {
namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

struct Server::Impl {
  struct PeerInfo {
    bool tcp = false;
    sockaddr_in addr{};
    int fd = -1;          // TCP: the connection
    int stream_fd = -1;   // UDP subscriber: a socket connected to it
    int stream_port = 0;  // the port it was given (/notify 1 <port>, /handshake <name> <port>)
    bool subscribed = false;
    int failures = 0;
    double tokens = 0;
    Clock::time_point refill{}, seen{};
    std::string inbox;  // TCP: bytes not yet a whole packet
    bool live = false;
  };

  ServerOptions options;
  Dispatcher& dispatcher;
  Outbox& outbox;
  Shared& shared;
  ServerCounters& counters;
  int udp = -1, listener = -1, wake = -1;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> allow;
  std::vector<PeerInfo> peers;
  std::unordered_map<std::uint64_t, int> udp_peers;  // address:port → peer
  std::thread thread;
  std::atomic<bool> running{false};
  std::vector<std::uint8_t> buffer = std::vector<std::uint8_t>(65536);  // TCP
  std::vector<Outbox::Packet> out;
  std::mutex injected_mutex;
  std::vector<std::pair<std::string, Peer>> injected, injected_now;
  std::function<void(Peer, const std::string&)>* external = nullptr;
  std::function<bool(Peer, const std::string&)>* external_stream = nullptr;
  std::vector<Peer> external_subscribers;  // WebSocket clients subscribed to the stream

  Impl(ServerOptions o, Dispatcher& d, Outbox& ob, Shared& s, ServerCounters& c)
      : options(std::move(o)), dispatcher(d), outbox(ob), shared(s), counters(c) {}

  ~Impl() {
    for (auto& p : peers) close_peer(p);
    for (int fd : {udp, listener, wake})
      if (fd >= 0) ::close(fd);
  }

  bool allowed(const sockaddr_in& a) const {
    if (allow.empty()) return true;
    const std::uint32_t x = ntohl(a.sin_addr.s_addr);
    return std::any_of(allow.begin(), allow.end(), [&](const auto& e) { return (x & e.second) == e.first; });
  }

  void close_peer(PeerInfo& p) {
    if (p.fd >= 0) ::close(p.fd);
    if (p.stream_fd >= 0) ::close(p.stream_fd);
    if (p.subscribed) shared.subscribers.fetch_sub(1);
    p = PeerInfo{};
  }

  int new_peer() {
    for (std::size_t i = 0; i < peers.size(); ++i)
      if (!peers[i].live) return static_cast<int>(i);
    if (peers.size() < 4096) {
      peers.emplace_back();
      return static_cast<int>(peers.size() - 1);
    }
    // full: the UDP peer heard from longest ago that is not subscribed makes room
    int oldest = -1;
    for (std::size_t i = 0; i < peers.size(); ++i)
      if (!peers[i].tcp && !peers[i].subscribed &&
          (oldest < 0 || peers[i].seen < peers[static_cast<std::size_t>(oldest)].seen))
        oldest = static_cast<int>(i);
    if (oldest < 0) return -1;
    auto& p = peers[static_cast<std::size_t>(oldest)];
    udp_peers.erase((std::uint64_t{p.addr.sin_addr.s_addr} << 16) | p.addr.sin_port);
    close_peer(p);
    return oldest;
  }

  int udp_peer(const sockaddr_in& a) {
    const std::uint64_t key = (std::uint64_t{a.sin_addr.s_addr} << 16) | a.sin_port;
    if (auto it = udp_peers.find(key); it != udp_peers.end()) {
      peers[static_cast<std::size_t>(it->second)].seen = Clock::now();
      return it->second;
    }
    const int id = new_peer();
    if (id < 0) return -1;
    PeerInfo& p = peers[static_cast<std::size_t>(id)];
    p.live = true, p.addr = a, p.tokens = options.reply_burst, p.refill = p.seen = Clock::now();
    udp_peers.emplace(key, id);
    return id;
  }

  // An external peer's /notify (a WebSocket client): the stream over its own socket; a port is ignored.
  bool notify_external(Peer id, bool on) {
    if (!*external_stream) return false;
    const auto it = std::find(external_subscribers.begin(), external_subscribers.end(), id);
    if (on && it == external_subscribers.end()) {
      external_subscribers.push_back(id);
      shared.subscribers.fetch_add(1);
    } else if (!on && it != external_subscribers.end()) {
      external_subscribers.erase(it);
      shared.subscribers.fetch_sub(1);
    }
    return true;
  }

  void stream_external(const std::string& bytes, Peer only) {
    std::size_t kept = 0;
    for (const Peer id : external_subscribers) {
      bool alive = true;
      if (only < 0 || id == only) {
        counters.stream_packets.fetch_add(1, std::memory_order_relaxed);
        alive = (*external_stream)(id, bytes);
      }
      if (alive) {
        external_subscribers[kept++] = id;
      } else {  // the client closed its socket: its subscription ends
        counters.dropped_peers.fetch_add(1, std::memory_order_relaxed);
        shared.subscribers.fetch_sub(1);
      }
    }
    external_subscribers.resize(kept);
  }

  bool notify(Peer id, bool on, int port) {
    if (id >= external_peers) return notify_external(id, on);
    if (id < 0 || static_cast<std::size_t>(id) >= peers.size()) return false;
    PeerInfo& p = peers[static_cast<std::size_t>(id)];
    if (!on && port > 0 && !(p.subscribed && p.stream_port == port)) {
      // ended from another socket of the same host (/handshake/bye <name> <port>)
      for (auto& q : peers)
        if (q.live && q.subscribed && !q.tcp && q.addr.sin_addr.s_addr == p.addr.sin_addr.s_addr &&
            q.stream_port == port) {
          if (q.stream_fd >= 0) ::close(q.stream_fd), q.stream_fd = -1;
          q.subscribed = false;
          shared.subscribers.fetch_sub(1);
          return true;
        }
      return false;
    }
    if (p.subscribed && !on) {
      if (p.stream_fd >= 0) ::close(p.stream_fd), p.stream_fd = -1;
      p.subscribed = false;
      shared.subscribers.fetch_sub(1);
      return true;
    }
    if (!on || p.subscribed) return true;
    if (!p.tcp) {
      sockaddr_in to = p.addr;
      if (port > 0) to.sin_port = htons(static_cast<std::uint16_t>(port));
      p.stream_fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0);
      if (p.stream_fd < 0 || ::connect(p.stream_fd, reinterpret_cast<sockaddr*>(&to), sizeof to) != 0) return false;
      p.stream_port = port;
    }
    p.subscribed = true;
    p.failures = 0;
    shared.subscribers.fetch_add(1);
    return true;
  }

  bool send_tcp(PeerInfo& p, const std::string& bytes) {
    const std::uint32_t n = htonl(static_cast<std::uint32_t>(bytes.size()));
    std::string framed(reinterpret_cast<const char*>(&n), 4);
    framed += bytes;
    return ::send(p.fd, framed.data(), framed.size(), MSG_NOSIGNAL | MSG_DONTWAIT) ==
           static_cast<ssize_t>(framed.size());
  }

  void reply(Peer id, const std::string& bytes) {
    if (id >= external_peers) {
      if (*external) (*external)(id, bytes);  // the other transport limits its own replies
      return;
    }
    if (id < 0 || static_cast<std::size_t>(id) >= peers.size() || !peers[static_cast<std::size_t>(id)].live) return;
    PeerInfo& p = peers[static_cast<std::size_t>(id)];
    const auto now = Clock::now();
    p.tokens = std::min(options.reply_burst,
                        p.tokens + options.reply_rate * std::chrono::duration<double>(now - p.refill).count());
    p.refill = now;
    if (p.tokens < 1) {
      counters.replies_suppressed.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    p.tokens -= 1;
    counters.replies.fetch_add(1, std::memory_order_relaxed);
    if (p.tcp) {
      if (!send_tcp(p, bytes)) drop(p);
    } else {
      ::sendto(udp, bytes.data(), bytes.size(), MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&p.addr),
               sizeof p.addr);
    }
  }

  void drop(PeerInfo& p) {
    counters.dropped_peers.fetch_add(1, std::memory_order_relaxed);
    if (!p.tcp) udp_peers.erase((std::uint64_t{p.addr.sin_addr.s_addr} << 16) | p.addr.sin_port);
    close_peer(p);
  }

  // To every subscriber, or only to `only` (a hub's listing for the controller that registered).
  void stream(const std::string& bytes, Peer only) {
    if (!external_subscribers.empty()) stream_external(bytes, only);
    for (std::size_t i = 0; i < peers.size(); ++i) {
      PeerInfo& p = peers[i];
      if (!p.live || !p.subscribed || (only >= 0 && static_cast<Peer>(i) != only)) continue;
      counters.stream_packets.fetch_add(1, std::memory_order_relaxed);
      bool ok;
      if (p.tcp) {
        ok = send_tcp(p, bytes);
      } else {
        const ssize_t n = ::send(p.stream_fd, bytes.data(), bytes.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
        ok = n >= 0 || errno == EAGAIN || errno == EWOULDBLOCK;  // a full buffer is not a vanished client
      }
      p.failures = ok ? 0 : p.failures + 1;
      if (p.failures >= 3 || (!ok && p.tcp)) drop(p);
    }
  }

  void send_outbox() {
    outbox.take(out);
    for (const auto& pk : out) {
      if (pk.stream)
        stream(pk.bytes, pk.peer);
      else
        reply(pk.peer, pk.bytes);
    }
  }

  // UDP: datagrams taken `batch` at a time (recvmmsg: one system call for many), each slot as large as a
  // datagram can be; the kernel's count of datagrams dropped for a full receive buffer (SO_RXQ_OVFL) comes
  // with each one.
  static constexpr int batch = 64;
  static constexpr std::size_t slot = 65536;
  static constexpr std::size_t control = CMSG_SPACE(sizeof(std::uint32_t));
  std::vector<std::uint8_t> slots = std::vector<std::uint8_t>(batch * slot);
  std::array<mmsghdr, batch> headers{};
  std::array<iovec, batch> vectors{};
  std::array<sockaddr_in, batch> senders{};
  std::array<std::array<char, control>, batch> controls{};

  void read_udp() {
    for (int round = 0; round < 16; ++round) {  // then the others get their turn
      for (int k = 0; k < batch; ++k) {
        vectors[k] = {slots.data() + static_cast<std::size_t>(k) * slot, slot};
        msghdr& h = headers[k].msg_hdr;
        h.msg_name = &senders[k];
        h.msg_namelen = sizeof(sockaddr_in);
        h.msg_iov = &vectors[k];
        h.msg_iovlen = 1;
        h.msg_control = controls[k].data();
        h.msg_controllen = control;
        h.msg_flags = 0;
      }
      const int n = ::recvmmsg(udp, headers.data(), batch, MSG_DONTWAIT, nullptr);
      if (n <= 0) return;
      counters.udp_batches.fetch_add(1, std::memory_order_relaxed);
      for (int k = 0; k < n; ++k) {
        msghdr& h = headers[k].msg_hdr;
        for (cmsghdr* c = CMSG_FIRSTHDR(&h); c; c = CMSG_NXTHDR(&h, c))
          if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) {
            std::uint32_t dropped;
            std::memcpy(&dropped, CMSG_DATA(c), sizeof dropped);
            counters.kernel_drops.store(dropped, std::memory_order_relaxed);
          }
        const sockaddr_in& from = senders[k];
        if (!allowed(from)) {
          dispatcher.not_allowed();
          continue;
        }
        dispatcher.packet({slots.data() + static_cast<std::size_t>(k) * slot, headers[k].msg_len}, udp_peer(from));
      }
      if (n < batch) return;
    }
  }

  // The kernel's drops now (SO_MEMINFO), for the ones after the last datagram read (SO_RXQ_OVFL comes only
  // with a datagram).
  void kernel_drops() {
    std::array<std::uint32_t, SK_MEMINFO_VARS> info{};
    socklen_t len = sizeof info;
    if (getsockopt(udp, SOL_SOCKET, SO_MEMINFO, info.data(), &len) == 0 &&
        len > SK_MEMINFO_DROPS * sizeof(std::uint32_t))
      counters.kernel_drops.store(info[SK_MEMINFO_DROPS], std::memory_order_relaxed);
  }

  void accept_tcp() {
    for (;;) {
      sockaddr_in from{};
      socklen_t len = sizeof from;
      const int fd = ::accept4(listener, reinterpret_cast<sockaddr*>(&from), &len, SOCK_NONBLOCK);
      if (fd < 0) return;
      if (!allowed(from)) {
        dispatcher.not_allowed();
        ::close(fd);
        continue;
      }
      const int id = new_peer();
      if (id < 0) {
        ::close(fd);
        continue;
      }
      const int one = 1;
      setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
      PeerInfo& p = peers[static_cast<std::size_t>(id)];
      p.live = true, p.tcp = true, p.fd = fd, p.addr = from, p.tokens = options.reply_burst;
      p.refill = p.seen = Clock::now();
      counters.tcp_connections.fetch_add(1, std::memory_order_relaxed);
    }
  }

  void read_tcp(int id) {
    PeerInfo& p = peers[static_cast<std::size_t>(id)];
    for (;;) {
      const ssize_t n = ::recv(p.fd, buffer.data(), buffer.size(), MSG_DONTWAIT);
      if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK)) {
        close_peer(p);  // the client hung up
        return;
      }
      if (n < 0) break;
      p.inbox.append(reinterpret_cast<const char*>(buffer.data()), static_cast<std::size_t>(n));
      p.seen = Clock::now();
    }
    std::size_t at = 0;
    while (p.inbox.size() - at >= 4) {
      std::uint32_t size;
      std::memcpy(&size, p.inbox.data() + at, 4);
      size = ntohl(size);
      if (size > options.max_tcp_packet) {
        Dispatcher::fail(outbox, id, "?", Reason::too_large,
                         "a TCP packet of " + std::to_string(size) + " bytes (at most " +
                             std::to_string(options.max_tcp_packet) + "); the connection is closed");
        dispatcher.not_allowed();  // counted; the stream cannot be resynchronised
        send_outbox();
        close_peer(p);
        return;
      }
      if (p.inbox.size() - at - 4 < size) break;
      dispatcher.packet({reinterpret_cast<const std::uint8_t*>(p.inbox.data() + at + 4), size}, id);
      at += 4 + size;
    }
    p.inbox.erase(0, at);
  }

  void loop() {
    std::vector<pollfd> fds;
    std::vector<int> ids;
    const int rate = static_cast<int>(dispatcher.clock().sample_rate());
    auto last_count = Clock::now();
    while (running.load(std::memory_order_acquire)) {
      fds.clear(), ids.clear();
      fds.push_back({wake, POLLIN, 0});
      fds.push_back({udp, POLLIN, 0});
      fds.push_back({listener, POLLIN, 0});
      for (std::size_t i = 0; i < peers.size(); ++i)
        if (peers[i].live && peers[i].tcp) fds.push_back({peers[i].fd, POLLIN, 0}), ids.push_back(static_cast<int>(i));
      // wake for the next timed command, and at least every 2 ms to follow the audio clock
      const std::int64_t due = dispatcher.pump(engine_now());
      int timeout = 2;
      if (due >= 0) timeout = std::clamp(static_cast<int>(due * 1000 / std::max(rate, 1)), 0, 2);
      ::poll(fds.data(), fds.size(), timeout);
      dispatcher.clock().observe(engine_now(), AudioClock::ntp_now());
      if (fds[0].revents & POLLIN) {
        std::uint64_t x;
        [[maybe_unused]] const auto r = ::read(wake, &x, sizeof x);
      }
      if (fds[1].revents & POLLIN) read_udp();
      kernel_drops();
      if (fds[2].revents & POLLIN) accept_tcp();
      {
        std::lock_guard lock(injected_mutex);
        injected_now.swap(injected);
      }
      for (const auto& [bytes, peer] : injected_now)
        dispatcher.packet({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()}, peer);
      injected_now.clear();
      for (std::size_t k = 3; k < fds.size(); ++k)
        if (fds[k].revents & (POLLIN | POLLHUP | POLLERR)) read_tcp(ids[k - 3]);
      dispatcher.pump(engine_now());
      send_outbox();
      if (Clock::now() - last_count > std::chrono::seconds(1)) {
        last_count = Clock::now();
        int n = 0;
        for (const auto& p : peers)
          if (p.live && (p.tcp || p.subscribed || Clock::now() - p.seen < std::chrono::seconds(10))) ++n;
        shared.clients.store(n);
      }
    }
  }

  std::function<std::int64_t()> engine_now;
};

bool Server::parse_allow(const std::string& entry, std::uint32_t& address, std::uint32_t& mask) {
  std::string ip = entry;
  int bits = 32;
  if (const auto slash = entry.find('/'); slash != std::string::npos) {
    ip = entry.substr(0, slash);
    try {
      std::size_t used = 0;
      bits = std::stoi(entry.substr(slash + 1), &used);
      if (used != entry.size() - slash - 1) return false;
    } catch (...) {
      return false;
    }
    if (bits < 0 || bits > 32) return false;
  }
  in_addr a{};
  if (inet_pton(AF_INET, ip.c_str(), &a) != 1) return false;
  mask = bits == 0 ? 0 : ~std::uint32_t{0} << (32 - bits);
  address = ntohl(a.s_addr) & mask;
  return true;
}

Server::Server(ServerOptions options, Dispatcher& dispatcher, Outbox& outbox, Shared& shared)
    : impl_(std::make_unique<Impl>(std::move(options), dispatcher, outbox, shared, counters_)) {
  Impl& m = *impl_;
  for (const auto& e : m.options.allow) {
    std::uint32_t a, k;
    if (!parse_allow(e, a, k)) throw std::runtime_error("--osc-allow: '" + e + "' is not an IPv4 address or a.b.c.d/n");
    m.allow.emplace_back(a, k);
  }
  sockaddr_in at{};
  at.sin_family = AF_INET;
  at.sin_port = htons(static_cast<std::uint16_t>(m.options.port));
  if (inet_pton(AF_INET, m.options.bind.c_str(), &at.sin_addr) != 1)
    throw std::runtime_error("--osc-bind: '" + m.options.bind + "' is not an IPv4 address");
  const std::string where = m.options.bind + ":" + std::to_string(m.options.port);
  m.udp = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (m.udp < 0 || ::bind(m.udp, reinterpret_cast<sockaddr*>(&at), sizeof at) != 0)
    throw std::runtime_error("cannot listen on " + where + " (UDP): " + std::strerror(errno));
  // the receive buffer as large as the system allows (net.core.rmem_max; the kernel doubles what is asked
  // for its bookkeeping), so that a burst waits in it rather than being dropped
  int big = 4 << 20;
  if (std::ifstream max("/proc/sys/net/core/rmem_max"); max) {
    long v = 0;
    if (max >> v && v > big) big = static_cast<int>(std::min<long>(v, 1L << 30));
  }
  setsockopt(m.udp, SOL_SOCKET, SO_RCVBUF, &big, sizeof big);
  int got = 0;
  socklen_t got_len = sizeof got;
  getsockopt(m.udp, SOL_SOCKET, SO_RCVBUF, &got, &got_len);
  counters_.receive_buffer.store(static_cast<std::uint64_t>(got));
  const int on = 1;
  setsockopt(m.udp, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on);
  socklen_t len = sizeof at;
  getsockname(m.udp, reinterpret_cast<sockaddr*>(&at), &len);
  port_ = ntohs(at.sin_port);
  m.listener = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  const int one = 1;
  setsockopt(m.listener, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (m.listener < 0 || ::bind(m.listener, reinterpret_cast<sockaddr*>(&at), sizeof at) != 0 ||
      ::listen(m.listener, 16) != 0)
    throw std::runtime_error("cannot listen on " + m.options.bind + ":" + std::to_string(port_) +
                             " (TCP): " + std::strerror(errno));
  m.wake = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  outbox.on_push([fd = m.wake] {
    const std::uint64_t one_event = 1;
    [[maybe_unused]] const auto r = ::write(fd, &one_event, sizeof one_event);
  });
  dispatcher.on_notify = [this](Peer p, bool on, int port) { return impl_->notify(p, on, port); };
  m.engine_now = [&dispatcher] { return dispatcher.now(); };
  m.external = &on_external;
  m.external_stream = &on_external_stream;
}

Server::~Server() { stop(); }

bool Server::inject(std::string bytes, Peer from) {
  if (!impl_) return false;
  {
    std::lock_guard lock(impl_->injected_mutex);
    if (impl_->injected.size() >= 4096) return false;
    impl_->injected.emplace_back(std::move(bytes), from);
  }
  const std::uint64_t one = 1;
  [[maybe_unused]] const auto r = ::write(impl_->wake, &one, sizeof one);
  return true;
}

void Server::start() {
  Impl& m = *impl_;
  if (m.running.exchange(true)) return;
  m.thread = std::thread([&m] { m.loop(); });
}

void Server::stop() {
  if (!impl_) return;
  Impl& m = *impl_;
  if (m.running.exchange(false) && m.thread.joinable()) {
    const std::uint64_t one = 1;
    [[maybe_unused]] const auto r = ::write(m.wake, &one, sizeof one);
    m.thread.join();
  }
  m.outbox.on_push(nullptr);
  m.dispatcher.on_notify = nullptr;
  impl_.reset();
}

}  // namespace versor::osc
