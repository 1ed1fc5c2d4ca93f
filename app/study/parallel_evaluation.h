// Evaluating candidates on worker threads while their records come out in order.
//
// Workers take candidates from a shared counter, each with its own CandidateEvaluator
// (and so its own Simbody system); the calling thread receives the records strictly in
// the order of the list, whatever the threads' timing. So the output does not depend on
// the number of threads, and a consumer can append records to a file as they complete.
// (Ipopt's linear solver, MUMPS, is not thread-safe; model/ipopt_statics.cpp serializes it.)
#pragma once

#include <functional>
#include <vector>

#include "app/study/candidate_evaluator.h"
#include "app/study/study_plan.h"

namespace ankle {

struct ParallelCallbacks {
    // The record of todo[k], called on the calling thread for k = 0, 1, ... in order.
    std::function<void(size_t k, CandidateRecord&& record)> deliver;
    // Called on the calling thread at least every ~200 ms while waiting (progress).
    std::function<void()> idle;
    // Polled by the workers before each candidate and by the calling thread while waiting:
    // when it returns true, no further candidate is started, the records already finished
    // (in order, up to the first unfinished one) are delivered and evaluateInOrder returns.
    std::function<bool()> cancelled;
};

// Evaluates `todo` on `threads` workers (at least 1). An exception in a worker stops the
// others and is rethrown here. Returns the workers' timings summed.
EvaluatorTimings evaluateInOrder(const StudyDescription& study, const std::vector<CandidateId>& todo, int threads,
                                 const ParallelCallbacks& callbacks);

// The same for any `n` tasks: `task(evaluator, k)` computes task k's record on a worker with
// its own evaluator (the sensitivity analysis evaluates models made from given inputs).
using EvaluationTask = std::function<CandidateRecord(CandidateEvaluator& evaluator, size_t k)>;
EvaluatorTimings evaluateTasksInOrder(const StudyDescription& study, size_t n, int threads, const EvaluationTask& task,
                                      const ParallelCallbacks& callbacks);

}  // namespace ankle
