// A kind's parameter values by name, in the order they were given (a ligament's law
// parameters, say): the data that a KindSpec describes.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace ankle {

struct ParameterValue {
    std::string name;
    double value = 0;
};

class ParameterValues {
public:
    ParameterValues() = default;
    ParameterValues(std::initializer_list<ParameterValue> values) : values_(values) {}

    const std::vector<ParameterValue>& all() const { return values_; }
    bool has(const std::string& name) const { return find(name) != nullptr; }
    const double* find(const std::string& name) const {
        for (const ParameterValue& v : values_)
            if (v.name == name) return &v.value;
        return nullptr;
    }
    double* find(const std::string& name) {
        for (ParameterValue& v : values_)
            if (v.name == name) return &v.value;
        return nullptr;
    }
    // A validated description has every parameter its kind declares.
    double at(const std::string& name) const {
        if (const double* v = find(name)) return *v;
        throw std::out_of_range("no parameter '" + name + "'");
    }
    // Sets a parameter, adding it at the end if it is new.
    void set(const std::string& name, double value) {
        if (double* v = find(name)) *v = value;
        else values_.push_back({name, value});
    }

private:
    std::vector<ParameterValue> values_;
};

}  // namespace ankle
