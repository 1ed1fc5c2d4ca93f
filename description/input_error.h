// The one error type for bad input: it names the file and the line.
#pragma once

#include <stdexcept>
#include <string>

namespace ankle {

class InputError : public std::runtime_error {
public:
    InputError(const std::string& file, int line, const std::string& what)
        : std::runtime_error(format(file, line, what)), file_(file), line_(line), message_(what) {}

    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& message() const { return message_; }

private:
    static std::string format(const std::string& file, int line, const std::string& what) {
        const std::string where = file.empty() ? std::string("<model>") : file;
        return line > 0 ? where + ":" + std::to_string(line) + ": " + what : where + ": " + what;
    }
    std::string file_;
    int line_;
    std::string message_;
};

}  // namespace ankle
