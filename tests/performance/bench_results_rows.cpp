// Rank 0's work for each row a worker sends back (docs/MPI.md, "Rank 0's cost per row"): parse
// the reply's CSV row, append it to the results file, count it in the progress. Its time bounds
// how many MPI ranks one rank 0 can serve; the batch measures the rest (MPI's receive and send,
// a cold cache after a sleep) in its last line.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <sstream>
#include <string>

#include "runtime/multistart/progress.hpp"
#include "runtime/multistart/results_file.hpp"

namespace {

using namespace safemotion::multistart;

const std::string kRow =
    "3,classical,time,solved_to_acceptable_level,1,0.047732298255357734,54,0.787178,0.810047,1,"
    "-5.053271879162935e-06,qd_min[l_ankle_pitch]";

// A results file in a fresh directory, removed afterwards.
struct ScratchFile {
  std::string dir, path;
  ScratchFile() {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base && *base ? base : "/tmp") + "/bench-rows-XXXXXX";
    dir = ::mkdtemp(pattern.data()) ? pattern : std::string(".");
    path = dir + "/runs.csv";
  }
  ~ScratchFile() {
    ::unlink(path.c_str());
    ::rmdir(dir.c_str());
  }
};

void BM_ParseRow(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(parse_csv_row(kRow, "(a reply)", 0));
}
BENCHMARK(BM_ParseRow);

void BM_AppendRow(benchmark::State& state) {
  const ScratchFile file;
  ResultsWriter writer(file.path, {{"method", "classical"}});
  RunRecord r = parse_csv_row(kRow, "(a reply)", 0);
  for (auto _ : state) {
    ++r.seed;
    writer.append(r);
  }
}
BENCHMARK(BM_AppendRow);

void BM_RowAsRankZeroHandlesIt(benchmark::State& state) {
  const ScratchFile file;
  ResultsWriter writer(file.path, {{"method", "classical"}});
  std::ostringstream err;
  Progress progress(err, false, 1L << 40, 0);
  std::uint64_t seed = 0;
  for (auto _ : state) {
    RunRecord r = parse_csv_row(kRow, "(a reply)", 0);
    r.seed = ++seed;
    writer.append(r);
    progress.finished(!r.succeeded());
  }
}
BENCHMARK(BM_RowAsRankZeroHandlesIt);

}  // namespace

BENCHMARK_MAIN();
