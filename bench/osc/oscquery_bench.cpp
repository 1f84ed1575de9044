// OSCQuery's cost: a tree of 10,000 nodes (400 entities of 25 parameters, as build_space would make them)
// written as JSON, the tree's index built (once per reload), and the whole tree served over HTTP on the
// loopback (a keep-alive GET / answered and read to its end), which must take at most 20 ms.
//
//     oscquery_bench --summary
#include <arpa/inet.h>
#include <benchmark/benchmark.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <versor/osc/oscquery.hpp>
#include <versor/osc/oscquery_server.hpp>

#include "../common/summary.hpp"

namespace {

using namespace versor::osc;

constexpr int entities = 400, per_entity = 25;  // 10,000 nodes

std::shared_ptr<const Snapshot> big_snapshot() {
  static const std::shared_ptr<const Snapshot> s = [] {
    std::vector<Node> nodes;
    std::vector<Value> values;
    for (int e = 0; e < entities; ++e)
      for (int p = 0; p < per_entity; ++p) {
        Node n;
        n.address = "/scene/entity" + std::to_string(e) + "/param" + std::to_string(p) + (p % 5 == 0 ? "" : "/amount");
        const bool vec = p % 4 == 0;
        n.signatures = {vec ? "fff" : "f"};
        n.value_types = n.signatures[0];
        n.ranges.assign(vec ? 3 : 1, {-100.0, 100.0});
        n.unit = p % 3 == 0 ? "m/s" : "";
        n.description = "the parameter's rate per second, damped by its damping";
        nodes.push_back(std::move(n));
        values.push_back(Value{vec ? std::vector<double>{0.1 * e, -0.25, 3.5} : std::vector<double>{0.001 * p}, ""});
      }
    auto snap = std::make_shared<Snapshot>();
    snap->space = std::make_shared<AddressSpace>(std::move(nodes), 1);
    snap->values = std::move(values);
    return snap;
  }();
  return s;
}

void BM_TreeIndex(benchmark::State& st) {
  const auto s = big_snapshot();
  for (auto _ : st) {
    QueryTree t(s->space);
    benchmark::DoNotOptimize(t);
  }
  st.counters["nodes"] = s->space->size();
}

void BM_TreeJson(benchmark::State& st) {
  const auto s = big_snapshot();
  const QueryTree tree(s->space);
  std::size_t bytes = 0;
  for (auto _ : st) {
    const std::string j = tree.json("/", *s);
    bytes = j.size();
    benchmark::DoNotOptimize(j.data());
  }
  st.counters["bytes"] = static_cast<double>(bytes);
}

// One keep-alive GET / read to the end of its body (Content-Length).
std::size_t get_all(int fd, std::string& buf) {
  static const char request[] = "GET / HTTP/1.1\r\nHost: bench\r\nConnection: keep-alive\r\n\r\n";
  if (::send(fd, request, sizeof request - 1, 0) < 0) return 0;
  buf.clear();
  std::size_t need = std::string::npos, head = 0;
  char chunk[65536];
  while (need == std::string::npos || buf.size() < head + need) {
    const ssize_t n = ::recv(fd, chunk, sizeof chunk, 0);
    if (n <= 0) return 0;
    buf.append(chunk, static_cast<std::size_t>(n));
    if (need == std::string::npos) {
      const auto end = buf.find("\r\n\r\n");
      if (end == std::string::npos) continue;
      head = end + 4;
      const auto cl = buf.find("Content-Length: ");
      need = cl < end ? std::stoul(buf.substr(cl + 16)) : 0;
    }
  }
  return buf.size() - head;
}

void BM_ServeTree(benchmark::State& st) {
  Shared shared;
  QueryOptions options;
  options.port = 0;
  QueryServer server(options, shared);
  server.publish(big_snapshot());
  server.start();
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in at{};
  at.sin_family = AF_INET;
  at.sin_port = htons(static_cast<std::uint16_t>(server.port()));
  inet_pton(AF_INET, "127.0.0.1", &at.sin_addr);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&at), sizeof at) != 0) {
    st.SkipWithError("cannot connect");
    return;
  }
  const int one = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  std::string buf;
  // the tree's index is built at a reload, before any request (BM_TreeIndex): once, untimed
  std::size_t body = get_all(fd, buf);
  for (auto _ : st) {
    body = get_all(fd, buf);
    if (body == 0) {
      st.SkipWithError("no answer");
      break;
    }
  }
  ::close(fd);
  server.stop();
  st.counters["bytes"] = static_cast<double>(body);
}

BENCHMARK(BM_TreeIndex)->Unit(benchmark::kMillisecond)->Repetitions(5);
BENCHMARK(BM_TreeJson)->Unit(benchmark::kMillisecond)->Repetitions(5);
BENCHMARK(BM_ServeTree)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5);

}  // namespace

// --summary: the medians against the 20 ms a 10,000-node tree may take to be served.
int main(int argc, char** argv) {
  return versor::bench::run(argc, argv, [](const versor::bench::Medians& m) {
    std::printf("\n%-36s %12s %8s\n", "10,000 nodes", "median (ms)", "≤ 20 ms");
    const auto row = [](const char* what, double ns, bool judged) {
      if (ns > 0) std::printf("%-36s %12.2f %8s\n", what, ns / 1e6, judged ? (ns <= 20e6 ? "yes" : "NO") : "");
    };
    row("the tree's index (once per reload)", m.cpu("BM_TreeIndex"), false);
    row("the JSON written (CPU)", m.cpu("BM_TreeJson"), false);
    row("served over HTTP on loopback (wall)", m.wall("BM_ServeTree"), true);
  });
}
