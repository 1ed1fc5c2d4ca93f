#include "app/study/parallel_evaluation.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

namespace ankle {

EvaluatorTimings evaluateInOrder(const StudyDescription& study, const std::vector<CandidateId>& todo, int threads,
                                 const ParallelCallbacks& callbacks) {
    return evaluateTasksInOrder(
        study, todo.size(), threads,
        [&todo](CandidateEvaluator& evaluator, size_t k) { return evaluator.evaluate(todo[k].run, todo[k].index); },
        callbacks);
}

EvaluatorTimings evaluateTasksInOrder(const StudyDescription& study, size_t n, int threads, const EvaluationTask& task,
                                      const ParallelCallbacks& callbacks) {
    threads = std::max(1, std::min<int>(threads, static_cast<int>(std::max<size_t>(n, 1))));

    std::vector<std::unique_ptr<CandidateRecord>> slots(n);  // finished, not yet delivered
    std::mutex mutex;
    std::condition_variable ready;
    std::atomic<size_t> next{0};
    std::atomic<bool> stop{false};
    std::exception_ptr failure;
    EvaluatorTimings total;
    auto cancelled = [&] { return callbacks.cancelled && callbacks.cancelled(); };

    auto work = [&] {
        CandidateEvaluator evaluator(study);
        try {
            for (size_t k; !stop && !cancelled() && (k = next++) < n;) {
                auto record = std::make_unique<CandidateRecord>(task(evaluator, k));
                std::lock_guard<std::mutex> lock(mutex);
                slots[k] = std::move(record);
                ready.notify_all();
            }
        } catch (...) {
            std::lock_guard<std::mutex> lock(mutex);
            if (!failure) failure = std::current_exception();
            stop = true;
            ready.notify_all();
        }
        std::lock_guard<std::mutex> lock(mutex);
        total += evaluator.timings();
    };

    std::vector<std::thread> workers;
    for (int t = 0; t < threads; ++t) workers.emplace_back(work);

    auto join = [&] {
        stop = true;
        for (std::thread& w : workers)
            if (w.joinable()) w.join();
    };
    try {
        for (size_t k = 0; k < n; ++k) {
            std::unique_ptr<CandidateRecord> record;
            {
                std::unique_lock<std::mutex> lock(mutex);
                while (!slots[k] && !failure && !cancelled()) {
                    ready.wait_for(lock, std::chrono::milliseconds(50));
                    if (!slots[k] && !failure && !cancelled() && callbacks.idle) {
                        lock.unlock();
                        callbacks.idle();
                        lock.lock();
                    }
                }
                if (failure) break;
                if (!slots[k]) {  // cancelled: let the workers finish what they started
                    lock.unlock();
                    join();
                    lock.lock();
                    if (failure) break;
                    if (!slots[k]) break;
                }
                record = std::move(slots[k]);
            }
            callbacks.deliver(k, std::move(*record));
        }
    } catch (...) {
        join();
        throw;
    }
    join();
    if (failure) std::rethrow_exception(failure);
    return total;
}

}  // namespace ankle
