// Reading a study's records back (candidates.jsonl): what `ankle study --resume`,
// `ankle merge` and `ankle bench-study --records` spend before they summarize. The lines
// are the default study's compact records of 10 candidates of each run (accepted and
// rejected as they come), repeated to N lines in a scratch file.
// Run: ./build/tests/benchmarks/bench_record_reading
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/study/candidate_evaluator.h"
#include "app/study/candidate_file.h"
#include "app/study/candidate_record_json.h"
#include "xml/study_reader.h"

namespace {

const ankle::StudyDescription& study() {
    static const ankle::StudyDescription s = ankle::readDefaultStudy();
    return s;
}

// The distinct lines, evaluated once.
const std::vector<std::string>& lines() {
    static const std::vector<std::string> out = [] {
        std::vector<std::string> v;
        ankle::CandidateEvaluator evaluator(study());
        for (int run = 0; run < static_cast<int>(study().runs.size()); ++run)
            for (int j = 0; j < 10; ++j) v.push_back(ankle::recordJsonLine(study(), evaluator.evaluate(run, j)));
        return v;
    }();
    return out;
}

// A scratch candidates.jsonl of n lines, removed when the benchmark ends.
class RecordFile {
public:
    explicit RecordFile(std::size_t n) {
        path_ = (std::filesystem::temp_directory_path() /
                 ("ankle-bench-records-" + std::to_string(::getpid()) + "-" + std::to_string(n) + ".jsonl"))
                    .string();
        std::FILE* f = std::fopen(path_.c_str(), "wb");
        for (std::size_t i = 0; i < n; ++i) {
            const std::string& line = lines()[i % lines().size()];
            std::fwrite(line.data(), 1, line.size(), f);
            std::fputc('\n', f);
        }
        std::fclose(f);
    }
    ~RecordFile() { std::filesystem::remove(path_); }
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

// The whole file into memory, as bench-study --records and the precision study read it.
void BM_ReadCandidateFile(benchmark::State& state) {
    const RecordFile file(static_cast<std::size_t>(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(ankle::readCandidateFile(file.path(), study()).records.size());
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ReadCandidateFile)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

// A record at a time into one StoredRecord, as merge and resume stream them.
void BM_StreamCandidates(benchmark::State& state) {
    const RecordFile file(static_cast<std::size_t>(state.range(0)));
    for (auto _ : state) {
        ankle::CandidateReader reader(file.path(), study());
        int accepted = 0;
        for (ankle::StoredRecord s; reader.next(s);) accepted += s.record.accepted;
        benchmark::DoNotOptimize(accepted);
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_StreamCandidates)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

// The floor of reading with nlohmann-json: its tokenizing and number conversion alone
// (json::accept, which builds nothing), over the same lines held in memory.
void BM_NlohmannAcceptOnly(benchmark::State& state) {
    const std::size_t n = static_cast<std::size_t>(state.range(0));
    for (auto _ : state) {
        std::size_t valid = 0;
        for (std::size_t i = 0; i < n; ++i) valid += nlohmann::json::accept(lines()[i % lines().size()]);
        benchmark::DoNotOptimize(valid);
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_NlohmannAcceptOnly)->Arg(1000)->Unit(benchmark::kMillisecond);

// Parsing alone into the reused document, over the same lines held in memory.
void BM_ParseIntoDocument(benchmark::State& state) {
    const std::size_t n = static_cast<std::size_t>(state.range(0));
    ankle::JsonDocument doc;
    for (auto _ : state) {
        for (std::size_t i = 0; i < n; ++i) doc.parse(lines()[i % lines().size()]);
        benchmark::DoNotOptimize(doc.root().type());
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ParseIntoDocument)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
