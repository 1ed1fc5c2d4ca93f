#include "app/study/run_statistics.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <future>
#include <limits>
#include <thread>

#include "app/stats/bootstrap.h"
#include "app/stats/holm.h"
#include "app/stats/wilcoxon.h"
#include "app/study/candidate_random.h"

namespace ankle {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

std::uint64_t bootstrapSeed(std::uint64_t run_seed) {
    // A stream of its own: the candidates' streams hash (seed, run, index, stream), this one
    // only the seed with a fixed tag, so it can never coincide with a candidate's.
    return splitMix64(splitMix64(run_seed) ^ 0x626f6f7473747261ULL /* "bootstra" */);
}

std::vector<std::vector<double>> acceptedErrors(const std::vector<const CandidateRecord*>& sorted, int run,
                                                std::size_t approaches) {
    std::vector<std::vector<double>> out(approaches);
    for (const CandidateRecord* c : sorted) {
        if (c->run != run || !c->accepted) continue;
        const std::vector<double> errors = c->errors();
        if (errors.size() >= approaches)
            for (std::size_t k = 0; k < approaches; ++k) out[k].push_back(errors[k]);
    }
    return out;
}

std::string bootstrapRowsDescription() {
    const std::string m = std::to_string(kBootstrapMaxRows);
    return "each resample draws the run's n accepted candidates with replacement; above n = " + m + ", " + m +
           " of them, the mean rescaled about the sample mean by sqrt(" + m + "/n) (rescaled m-out-of-n bootstrap)";
}

RunStatistics pairedStatistics(const std::vector<std::string>& names, const std::vector<std::vector<double>>& errors,
                               std::uint64_t seed, int resamples, std::size_t max_rows) {
    RunStatistics out;
    const std::size_t k = names.size();
    const std::size_t n = k > 0 ? errors.at(0).size() : 0;
    std::vector<std::vector<double>> boot;
    if (n > 0) boot = stats::bootstrapMeans(errors, resamples, seed, max_rows);
    // Closest of all per candidate, ties split evenly (so the shares add up to 1).
    std::vector<double> best(k, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        double lowest = errors[0][i];
        for (std::size_t a = 1; a < k; ++a) lowest = std::min(lowest, errors[a][i]);
        int ties = 0;
        for (std::size_t a = 0; a < k; ++a) ties += errors[a][i] == lowest;
        for (std::size_t a = 0; a < k; ++a)
            if (errors[a][i] == lowest) best[a] += 1.0 / ties;
    }
    for (std::size_t a = 0; a < k; ++a) {
        ApproachError e;
        e.approach = names[a];
        if (n == 0) {
            e.avg = e.max = e.ci95_lo = e.ci95_hi = e.best_share = kNaN;
        } else {
            double sum = 0, mx = errors[a][0];
            for (double x : errors[a]) {
                sum += x;
                mx = std::max(mx, x);
            }
            e.avg = sum / n;
            e.max = mx;
            const stats::Interval ci = stats::percentileInterval(boot[a]);
            e.ci95_lo = ci.lo;
            e.ci95_hi = ci.hi;
            e.best_share = best[a] / n;
        }
        out.approaches.push_back(e);
    }
    std::vector<double> p;
    for (std::size_t a = 0; a < k; ++a)
        for (std::size_t b = a + 1; b < k; ++b) {
            PairComparison c;
            c.a = names[a];
            c.b = names[b];
            c.n = static_cast<int>(n);
            if (n == 0) {
                c.mean_diff = c.ci95_lo = c.ci95_hi = c.wilcoxon_p = c.a_better_share = c.b_better_share = kNaN;
            } else {
                std::vector<double> d(n);
                double sum = 0;
                int a_better = 0, b_better = 0;
                for (std::size_t i = 0; i < n; ++i) {
                    d[i] = errors[a][i] - errors[b][i];
                    sum += d[i];
                    a_better += errors[a][i] < errors[b][i];
                    b_better += errors[b][i] < errors[a][i];
                }
                c.mean_diff = sum / n;
                std::vector<double> diff(boot[a].size());
                for (std::size_t r = 0; r < diff.size(); ++r) diff[r] = boot[a][r] - boot[b][r];
                const stats::Interval ci = stats::percentileInterval(std::move(diff));
                c.ci95_lo = ci.lo;
                c.ci95_hi = ci.hi;
                c.wilcoxon_p = stats::wilcoxonSignedRank(d).p;
                c.a_better_share = static_cast<double>(a_better) / n;
                c.b_better_share = static_cast<double>(b_better) / n;
            }
            p.push_back(c.wilcoxon_p);
            out.comparisons.push_back(c);
        }
    const std::vector<double> holm = stats::holmAdjust(p);
    for (std::size_t i = 0; i < holm.size(); ++i) out.comparisons[i].holm_p = holm[i];
    return out;
}

void addPairedStatistics(const StudyDescription& study, StudySummary& summary) {
    // The runs on as many threads as there are cores, each taking the next run: each run's
    // numbers depend only on its errors and seed, so the bytes do not depend on the threads,
    // and no more runs' working copies are alive at once than there are cores.
    const std::size_t n_runs = summary.runs.size();
    std::vector<RunStatistics> done(n_runs);
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t r; (r = next++) < n_runs;) {
            std::vector<std::string> names;
            for (const ApproachError& e : summary.runs[r].errors) names.push_back(e.approach);
            done[r] = pairedStatistics(names, summary.runs[r].accepted_errors, bootstrapSeed(study.runs.at(r).seed));
        }
    };
    const std::size_t workers = std::min<std::size_t>(n_runs, std::max(1u, std::thread::hardware_concurrency()));
    std::vector<std::future<void>> pending;
    for (std::size_t t = 1; t < workers; ++t) pending.push_back(std::async(std::launch::async, work));
    work();
    for (std::future<void>& f : pending) f.get();
    for (std::size_t r = 0; r < summary.runs.size(); ++r) {
        RunSummary& s = summary.runs[r];
        const std::vector<std::string> names = [&] {
            std::vector<std::string> n;
            for (const ApproachError& e : s.errors) n.push_back(e.approach);
            return n;
        }();
        const RunStatistics& st = done[r];
        for (std::size_t k = 0; k < names.size(); ++k) {
            s.errors[k].ci95_lo = st.approaches[k].ci95_lo;
            s.errors[k].ci95_hi = st.approaches[k].ci95_hi;
            s.errors[k].best_share = st.approaches[k].best_share;
        }
        s.comparisons = st.comparisons;
    }
}

}  // namespace ankle
