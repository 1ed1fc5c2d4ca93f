// Reading the study's own files (candidates.jsonl, study.json) back, so that --resume and
// merge can read what the study wrote: parsed by nlohmann-json (Debian's
// nlohmann-json3-dev) into this small read-only tree. Numbers are read correctly rounded,
// so a number written by formatNumber() reads back to the same double.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ankle {

class JsonValue {
public:
    enum class Type { Null, Bool, Number, String, Array, Object };

    Type type() const { return type_; }
    bool isNull() const { return type_ == Type::Null; }

    // Each accessor throws JsonError naming the expected type if the value is of another.
    bool asBool() const;
    double asNumber() const;
    int asInt() const;          // a number that is an integer fitting an int
    long long asInt64() const;  // an integer within ±2^53 (exact in a double)
    const std::string& asString() const;
    const std::vector<JsonValue>& asArray() const;
    std::vector<double> asNumbers() const;  // an array of numbers

    // Object members: `find` returns nullptr if absent, `at` throws JsonError.
    const JsonValue* find(const std::string& key) const;
    const JsonValue& at(const std::string& key) const;
    const std::vector<std::pair<std::string, JsonValue>>& members() const;

private:
    friend class JsonParser;
    Type type_ = Type::Null;
    bool bool_ = false;
    double number_ = 0;
    std::string string_;
    std::vector<JsonValue> array_;
    std::vector<std::pair<std::string, JsonValue>> object_;
};

class JsonError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Parses one complete JSON text (surrounding blanks allowed); throws JsonError with the
// byte offset of the problem. Nesting is limited to 64 levels.
JsonValue parseJson(std::string_view text);

}  // namespace ankle
