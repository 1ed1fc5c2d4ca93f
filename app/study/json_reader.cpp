#include "app/study/json_reader.h"

#include <charconv>
#include <climits>
#include <cmath>

namespace ankle {

namespace {

[[noreturn]] void typeError(const char* expected) { throw JsonError(std::string("expected ") + expected); }

void appendUtf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
        out += static_cast<char>(cp);
    } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    }
}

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

class JsonParser {
public:
    explicit JsonParser(std::string_view text) : s_(text) {}

    JsonValue document() {
        JsonValue v = value(0);
        blanks();
        if (pos_ != s_.size()) fail("unexpected text after the value");
        return v;
    }

private:
    static constexpr int kMaxDepth = 64;

    [[noreturn]] void fail(const std::string& what) const {
        throw JsonError(what + " at byte " + std::to_string(pos_));
    }
    void blanks() {
        while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r'))
            ++pos_;
    }
    bool consume(char c) {
        blanks();
        if (pos_ < s_.size() && s_[pos_] == c) {
            ++pos_;
            return true;
        }
        return false;
    }
    void expect(char c) {
        if (!consume(c)) fail(std::string("expected '") + c + "'");
    }
    void literal(std::string_view word) {
        if (s_.substr(pos_, word.size()) != word) fail("invalid literal");
        pos_ += word.size();
    }

    JsonValue value(int depth) {
        if (depth > kMaxDepth) fail("nesting too deep");
        blanks();
        if (pos_ >= s_.size()) fail("unexpected end of text");
        JsonValue v;
        const char c = s_[pos_];
        if (c == '{') {
            ++pos_;
            v.type_ = JsonValue::Type::Object;
            if (consume('}')) return v;
            do {
                blanks();
                std::string key = string();
                expect(':');
                v.object_.emplace_back(std::move(key), value(depth + 1));
            } while (consume(','));
            expect('}');
        } else if (c == '[') {
            ++pos_;
            v.type_ = JsonValue::Type::Array;
            if (consume(']')) return v;
            do v.array_.push_back(value(depth + 1));
            while (consume(','));
            expect(']');
        } else if (c == '"') {
            v.type_ = JsonValue::Type::String;
            v.string_ = string();
        } else if (c == 't') {
            literal("true");
            v.type_ = JsonValue::Type::Bool;
            v.bool_ = true;
        } else if (c == 'f') {
            literal("false");
            v.type_ = JsonValue::Type::Bool;
        } else if (c == 'n') {
            literal("null");
        } else if (c == '-' || (c >= '0' && c <= '9')) {
            v.type_ = JsonValue::Type::Number;
            v.number_ = number();
        } else {
            fail(std::string("unexpected character '") + c + "'");
        }
        return v;
    }

    double number() {
        // JSON's grammar is stricter than from_chars's: no "inf", "nan" or hexadecimal.
        const size_t start = pos_;
        if (s_[pos_] == '-') ++pos_;
        while (pos_ < s_.size() && std::string_view("0123456789.eE+-").find(s_[pos_]) != std::string_view::npos) ++pos_;
        double d = 0;
        const char* first = s_.data() + start;
        const char* last = s_.data() + pos_;
        const auto r = std::from_chars(first, last, d);
        if (r.ec != std::errc() || r.ptr != last) {
            pos_ = start;
            fail("invalid number");
        }
        return d;
    }

    std::string string() {
        if (pos_ >= s_.size() || s_[pos_] != '"') fail("expected a string");
        ++pos_;
        std::string out;
        while (true) {
            if (pos_ >= s_.size()) fail("unterminated string");
            const char c = s_[pos_++];
            if (c == '"') return out;
            if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
            if (c != '\\') {
                out += c;
                continue;
            }
            if (pos_ >= s_.size()) fail("unterminated string");
            const char e = s_[pos_++];
            switch (e) {
                case '"': out += '"'; break;
                case '\\': out += '\\'; break;
                case '/': out += '/'; break;
                case 'b': out += '\b'; break;
                case 'f': out += '\f'; break;
                case 'n': out += '\n'; break;
                case 'r': out += '\r'; break;
                case 't': out += '\t'; break;
                case 'u': {
                    unsigned cp = hex4();
                    if (cp >= 0xD800 && cp < 0xDC00 && s_.substr(pos_, 2) == "\\u") {
                        pos_ += 2;
                        const unsigned lo = hex4();
                        if (lo < 0xDC00 || lo >= 0xE000) fail("invalid surrogate pair");
                        cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
                    }
                    appendUtf8(out, cp);
                    break;
                }
                default: fail("invalid escape");
            }
        }
    }

    unsigned hex4() {
        if (pos_ + 4 > s_.size()) fail("truncated \\u escape");
        unsigned v = 0;
        const auto r = std::from_chars(s_.data() + pos_, s_.data() + pos_ + 4, v, 16);
        if (r.ec != std::errc() || r.ptr != s_.data() + pos_ + 4) fail("invalid \\u escape");
        pos_ += 4;
        return v;
    }

    std::string_view s_;
    size_t pos_ = 0;
};

JsonValue parseJson(std::string_view text) { return JsonParser(text).document(); }

}  // namespace ankle
