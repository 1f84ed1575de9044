// The shared main of the benchmark programs: runs the registered Google Benchmarks with the console
// reporter, collects each benchmark's median (of its repetitions) in nanoseconds, wall and CPU, and its
// counters (a benchmark run once: its one run), and with `--summary` calls the program's own table printer afterwards.
//
//     void print_summary(const versor::bench::Medians& m) { ... m.wall_ns.at("BM_MotMulMot") ... }
//     int main(int argc, char** argv) { return versor::bench::run(argc, argv, print_summary); }
#pragma once

#include <benchmark/benchmark.h>

#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace versor::bench {

class Medians : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> wall_ns, cpu_ns;                  // per iteration
  std::map<std::string, std::map<std::string, double>> counters;  // as the benchmark set them

  // The median's wall time in ns, −1 when the benchmark did not run.
  [[nodiscard]] double wall(const std::string& name) const {
    const auto it = wall_ns.find(name);
    return it == wall_ns.end() ? -1.0 : it->second;
  }
  [[nodiscard]] double cpu(const std::string& name) const {
    const auto it = cpu_ns.find(name);
    return it == cpu_ns.end() ? -1.0 : it->second;
  }
  [[nodiscard]] double counter(const std::string& name, const std::string& key) const {
    const auto it = counters.find(name);
    if (it == counters.end()) return -1.0;
    const auto c = it->second.find(key);
    return c == it->second.end() ? -1.0 : c->second;
  }

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs) {
      // a benchmark run once has no aggregates: its one run stands for the median (a median, when
      // repetitions give one, comes after the runs and replaces it)
      const bool single = r.run_type == Run::RT_Iteration && r.repetitions <= 1;
      if (r.aggregate_name != "median" && !single) continue;
      const double to_ns = r.time_unit == benchmark::kSecond        ? 1e9
                           : r.time_unit == benchmark::kMillisecond ? 1e6
                           : r.time_unit == benchmark::kMicrosecond ? 1e3
                                                                    : 1.0;
      const std::string name = r.run_name.function_name;
      wall_ns[name] = r.GetAdjustedRealTime() * to_ns;
      cpu_ns[name] = r.GetAdjustedCPUTime() * to_ns;
      for (const auto& [key, c] : r.counters) counters[name][key] = c.value;
    }
  }
};

// benchmark's main with the `--summary` flag (stripped before benchmark sees the arguments); with it,
// `summary_args` are added (e.g. repetitions, for benchmarks that do not set their own).
inline int run(int argc, char** argv, void (*print_summary)(const Medians&),
               std::vector<std::string> summary_args = {}) {
  bool summary = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--summary") == 0)
      summary = true;
    else
      args.push_back(argv[i]);
  }
  if (summary)
    for (auto& a : summary_args) args.push_back(a.data());
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  Medians medians;
  benchmark::RunSpecifiedBenchmarks(&medians);
  if (summary) print_summary(medians);
  benchmark::Shutdown();
  return 0;
}

}  // namespace versor::bench
