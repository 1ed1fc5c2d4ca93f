// A model as Python holds it: the validated description, edited only through edit() (which
// re-validates and keeps the old description on bad input), and the Simbody system built
// from it, kept between solves and reset when the description changed.
#pragma once

#include <memory>
#include <mutex>
#include <utility>

#include "app/response_table.h"
#include "description/description.h"
#include "description/validate.h"
#include "model/ankle_system.h"

namespace ankle::python {

class ModelHandle {
public:
    explicit ModelHandle(ModelDescription model) : model_(std::move(model)) {}
    ModelHandle(const ModelHandle& other) : model_(other.description()) {}

    // A copy: edits read and validate the description while no solve runs.
    ModelDescription description() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return model_;
    }

    // Applies `change` to a copy of the description and keeps it if validateModel() accepts
    // it; otherwise the InputError propagates and the model is as it was.
    template <typename Change>
    void edit(Change&& change) {
        std::lock_guard<std::mutex> lock(mutex_);
        ModelDescription next = model_;
        change(next);
        validateModel(next);
        model_ = std::move(next);
        changed_ = true;
    }

    // The rest location and the load sweep, as `ankle solve` tabulates them. Safe to call
    // without the GIL; calls on one model are serialised.
    ResponseTable solve();

private:
    mutable std::mutex mutex_;
    ModelDescription model_;
    std::unique_ptr<AnkleSystem> system_;
    bool changed_ = false;
};

}  // namespace ankle::python
