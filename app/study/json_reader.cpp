#include "app/study/json_reader.h"

#include <nlohmann/json.hpp>

#include <climits>
#include <cmath>

namespace ankle {

namespace {

[[noreturn]] void typeError(const char* expected) { throw JsonError(std::string("expected ") + expected); }

}  // namespace

bool JsonValue::asBool() const {
    if (type_ != Type::Bool) typeError("a boolean");
    return bool_;
}

double JsonValue::asNumber() const {
    if (type_ != Type::Number) typeError("a number");
    return number_;
}

int JsonValue::asInt() const {
    const double v = asNumber();
    if (v != std::floor(v) || v < INT_MIN || v > INT_MAX) typeError("an integer");
    return static_cast<int>(v);
}

long long JsonValue::asInt64() const {
    const double v = asNumber();
    if (v != std::floor(v) || std::abs(v) > 9007199254740992.0) typeError("an integer");
    return static_cast<long long>(v);
}

const std::string& JsonValue::asString() const {
    if (type_ != Type::String) typeError("a string");
    return string_;
}

const std::vector<JsonValue>& JsonValue::asArray() const {
    if (type_ != Type::Array) typeError("an array");
    return array_;
}

std::vector<double> JsonValue::asNumbers() const {
    std::vector<double> out;
    for (const JsonValue& v : asArray()) out.push_back(v.asNumber());
    return out;
}

const std::vector<std::pair<std::string, JsonValue>>& JsonValue::members() const {
    if (type_ != Type::Object) typeError("an object");
    return object_;
}

const JsonValue* JsonValue::find(const std::string& key) const {
    for (const auto& [k, v] : members())
        if (k == key) return &v;
    return nullptr;
}

const JsonValue& JsonValue::at(const std::string& key) const {
    const JsonValue* v = find(key);
    if (!v) throw JsonError("missing member '" + key + "'");
    return *v;
}

// Builds the JsonValue tree from nlohmann-json's SAX events: the maintained library does the
// tokenizing, unescaping and number conversion (strtod: correctly rounded, so a number
// written shortest-round-trip reads back to the same double) and reports the errors.
class JsonParser : public nlohmann::json_sax<nlohmann::json> {
public:
    JsonValue document(std::string_view text) {
        const bool ok = nlohmann::json::sax_parse(text.begin(), text.end(), this, nlohmann::json::input_format_t::json,
                                                  /*strict=*/true, /*ignore_comments=*/false);
        if (!ok || stack_.size() != 1) throw JsonError(error_.empty() ? "incomplete JSON" : error_);
        return std::move(stack_.front());
    }

    bool null() override { return add(JsonValue()); }
    bool boolean(bool v) override {
        JsonValue j;
        j.type_ = JsonValue::Type::Bool;
        j.bool_ = v;
        return add(std::move(j));
    }
    bool number_integer(number_integer_t v) override { return number(static_cast<double>(v)); }
    bool number_unsigned(number_unsigned_t v) override { return number(static_cast<double>(v)); }
    bool number_float(number_float_t v, const string_t&) override { return number(v); }
    bool string(string_t& v) override {
        JsonValue j;
        j.type_ = JsonValue::Type::String;
        j.string_ = std::move(v);
        return add(std::move(j));
    }
    bool binary(binary_t&) override { return fail("binary values are not JSON text"); }
    bool start_object(std::size_t) override { return open(JsonValue::Type::Object); }
    bool key(string_t& k) override {
        keys_.push_back(std::move(k));
        return true;
    }
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override { return open(JsonValue::Type::Array); }
    bool end_array() override { return close(); }
    bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) override {
        // e.what() is "[json.exception.parse_error.101] parse error at line 1, column 5: ..."
        const std::string what = e.what();
        const std::size_t colon = what.find(": ", what.find("parse error"));
        error_ = (colon == std::string::npos ? what : what.substr(colon + 2)) + " at byte " +
                 std::to_string(position > 0 ? position - 1 : 0);
        return false;
    }

private:
    static constexpr std::size_t kMaxDepth = 64;

    bool fail(const std::string& what) {
        error_ = what;
        return false;
    }
    bool number(double v) {
        if (!std::isfinite(v)) return fail("a number out of range");
        JsonValue j;
        j.type_ = JsonValue::Type::Number;
        j.number_ = v;
        return add(std::move(j));
    }
    // A finished value goes into the open container (or is the document).
    bool add(JsonValue&& v) {
        if (open_.empty()) {
            stack_.push_back(std::move(v));
            return true;
        }
        JsonValue& parent = stack_[open_.back()];
        if (parent.type_ == JsonValue::Type::Array) {
            parent.array_.push_back(std::move(v));
        } else {
            parent.object_.emplace_back(std::move(keys_.back()), std::move(v));
            keys_.pop_back();
        }
        return true;
    }
    bool open(JsonValue::Type type) {
        if (open_.size() >= kMaxDepth) return fail("nesting deeper than 64 levels");
        JsonValue j;
        j.type_ = type;
        if (type == JsonValue::Type::Array) j.array_.reserve(8);  // fewer moves while a curve grows
        open_.push_back(stack_.size());
        stack_.push_back(std::move(j));
        return true;
    }
    bool close() {
        JsonValue v = std::move(stack_.back());
        stack_.pop_back();
        open_.pop_back();
        return add(std::move(v));
    }

    std::vector<JsonValue> stack_;   // the containers being filled, innermost last
    std::vector<std::size_t> open_;  // their positions in stack_
    std::vector<std::string> keys_;  // the key of each open object's pending member
    std::string error_;
};

JsonValue parseJson(std::string_view text) { return JsonParser().document(text); }

}  // namespace ankle
