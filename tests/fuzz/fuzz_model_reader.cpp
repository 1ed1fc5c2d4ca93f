// libFuzzer target: the model reader on arbitrary bytes.
//
// Whatever the input, readModelString() either returns a description or throws
// InputError with a well-formed message; anything else (another exception, a crash, a
// sanitizer report, a leak) is a bug. An accepted description must also survive the
// writer: written and read back it must be accepted again and write the same text.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "description/input_error.h"
#include "xml/model_reader.h"
#include "xml/model_writer.h"

namespace {

constexpr const char* kName = "fuzz.xml";

[[noreturn]] void bug(const std::string& what, const std::string& input) {
    std::fprintf(stderr, "fuzz_model_reader: %s\n--- input (%zu bytes) ---\n%s\n---\n", what.c_str(), input.size(),
                 input.substr(0, 2000).c_str());
    std::abort();
}

// The message is "FILE:LINE: what" or "FILE: what", LINE within the document.
void checkError(const ankle::InputError& e, const std::string& input, const char* name) {
    const std::string what = e.what();
    const long lines = 1 + static_cast<long>(std::count(input.begin(), input.end(), '\n'));
    if (e.file() != name) bug("InputError names file '" + e.file() + "': " + what, input);
    if (e.line() < 0 || e.line() > lines) bug("InputError line out of the document: " + what, input);
    if (e.message().empty()) bug("InputError without a message: " + what, input);
    const std::string where =
        std::string(name) + (e.line() > 0 ? ":" + std::to_string(e.line()) + ": " : std::string(": "));
    if (what != where + e.message()) bug("InputError message not of the form FILE:LINE: what: " + what, input);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string input(reinterpret_cast<const char*>(data), size);
    ankle::ModelDescription model;
    try {
        model = ankle::readModelString(input, kName);
    } catch (const ankle::InputError& e) {
        checkError(e, input, kName);
        return 0;
    } catch (const std::exception& e) {
        bug(std::string("an exception other than InputError: ") + e.what(), input);
    } catch (...) {
        bug("a non-standard exception", input);
    }
    // Accepted: write, read back, write again.
    const std::string written = ankle::writeModelString(model);
    try {
        const ankle::ModelDescription back = ankle::readModelString(written, "written.xml");
        if (ankle::writeModelString(back) != written) bug("write -> read -> write changes the text", input);
    } catch (const std::exception& e) {
        bug(std::string("the written form of an accepted model is refused: ") + e.what() + "\n" + written, input);
    }
    return 0;
}
