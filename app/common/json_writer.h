// A small streaming JSON writer: objects, arrays, strings and numbers. A non-finite
// number is written as null, so no NaN or infinity reaches a file as a number.
#pragma once

#include <string>
#include <vector>

namespace ankle {

class JsonWriter {
public:
    explicit JsonWriter(bool pretty = true) : pretty_(pretty) {}

    JsonWriter& beginObject();
    JsonWriter& endObject();
    JsonWriter& beginArray();
    JsonWriter& endArray();
    JsonWriter& key(const std::string& k);
    JsonWriter& value(double v);
    JsonWriter& value(int v);
    JsonWriter& value(long long v);
    JsonWriter& value(bool v);
    JsonWriter& value(const std::string& v);
    JsonWriter& value(const char* v) { return value(std::string(v)); }
    JsonWriter& null();
    template <typename T>
    JsonWriter& field(const std::string& k, const T& v) {
        return key(k).value(v);
    }

    const std::string& str() const { return out_; }

private:
    void separate();
    JsonWriter& close(char bracket);
    void newline();
    bool pretty_;
    std::string out_;
    std::vector<bool> first_;  // per open container: no element written yet
    bool after_key_ = false;
};

// Shortest text that reads back as the same double ("%.17g" trimmed); "" if not finite.
std::string formatNumber(double v);
std::string jsonEscape(const std::string& s);

}  // namespace ankle
