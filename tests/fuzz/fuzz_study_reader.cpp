// libFuzzer target: the study reader on arbitrary bytes.
//
// Whatever the input, readStudyString() either returns a description or throws
// InputError with a well-formed message naming the study (or, for an error inside the
// base model, the base model); anything else is a bug. The base model is never read
// from disk here: a name ending in planar_ankle.xml gets the embedded reference model,
// any other name does not exist.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "description/input_error.h"
#include "xml/default_model.h"
#include "xml/study_reader.h"

namespace {

constexpr const char* kName = "fuzz_study.xml";

[[noreturn]] void bug(const std::string& what, const std::string& input) {
    std::fprintf(stderr, "fuzz_study_reader: %s\n--- input (%zu bytes) ---\n%s\n---\n", what.c_str(), input.size(),
                 input.substr(0, 2000).c_str());
    std::abort();
}

bool endsWith(const std::string& s, const std::string& end) {
    return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

ankle::ModelText loadBase(const std::string& resolved) {
    if (endsWith(resolved, "planar_ankle.xml")) return {ankle::defaultModelXml(), ankle::defaultModelName()};
    throw ankle::InputError(resolved, 0, "cannot read the file: it does not exist");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string input(reinterpret_cast<const char*>(data), size);
    try {
        const ankle::StudyDescription s = ankle::readStudyString(input, kName, loadBase);
        if (s.runs.empty()) bug("a study without runs was accepted", input);
        for (const ankle::StudyRun& r : s.runs)
            if (r.candidates < 1) bug("a run without candidates was accepted", input);
    } catch (const ankle::InputError& e) {
        const std::string what = e.what();
        // The embedded base model is valid, so every error is the study's own.
        if (e.file() != kName) bug("InputError names file '" + e.file() + "': " + what, input);
        const long lines = 1 + static_cast<long>(std::count(input.begin(), input.end(), '\n'));
        if (e.line() < 0 || e.line() > lines) bug("InputError line out of the document: " + what, input);
        if (e.message().empty()) bug("InputError without a message: " + what, input);
        const std::string where =
            std::string(kName) + (e.line() > 0 ? ":" + std::to_string(e.line()) + ": " : std::string(": "));
        if (what != where + e.message()) bug("InputError message not of the form FILE:LINE: what: " + what, input);
    } catch (const std::exception& e) {
        bug(std::string("an exception other than InputError: ") + e.what(), input);
    } catch (...) {
        bug("a non-standard exception", input);
    }
    return 0;
}
