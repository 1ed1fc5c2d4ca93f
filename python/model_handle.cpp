#include "python/model_handle.h"

#include "model/load_sweep.h"

namespace ankle::python {

ResponseTable ModelHandle::solve() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!system_ || (changed_ && !system_->reset(model_))) system_ = std::make_unique<AnkleSystem>(model_);
    changed_ = false;
    const SweepResult sweep = solveSweep(*system_, model_.load, model_.solver);
    return responseTable(*system_, sweep);
}

}  // namespace ankle::python
