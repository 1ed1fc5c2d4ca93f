#include "app/study/candidate_file.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "app/study/candidate_record_json.h"
#include "app/study/json_reader.h"

namespace ankle {

CandidateFileContents readCandidateFile(const std::string& path, const StudyDescription& study) {
    CandidateFileContents out;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        if (!std::filesystem::exists(path)) return out;
        throw std::runtime_error(path + ": cannot read: " + std::strerror(errno));
    }
    // Read whole, in one copy: a cluster-sized study's file is hundreds of MB.
    std::string text;
    in.seekg(0, std::ios::end);
    text.resize(static_cast<std::size_t>(std::max<std::streamoff>(0, in.tellg())));
    in.seekg(0, std::ios::beg);
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(in.gcount()));
    size_t start = 0;
    int line_number = 0;
    while (start < text.size()) {
        const size_t end = text.find('\n', start);
        ++line_number;
        if (end == std::string::npos) {
            out.truncated_tail = true;  // cut short mid-line: recomputed
            break;
        }
        StoredRecord stored;
        stored.line.assign(text, start, end - start);
        try {
            stored.record = recordFromJson(study, parseJson(stored.line));
        } catch (const JsonError& e) {
            throw std::runtime_error(path + ":" + std::to_string(line_number) +
                                     ": not a record of this study: " + e.what());
        }
        out.records.push_back(std::move(stored));
        start = end + 1;
    }
    return out;
}

CandidateAppender::CandidateAppender(const std::string& path, long long keep_bytes) : path_(path) {
    std::error_code ec;
    if (keep_bytes > 0) {
        std::filesystem::resize_file(path, static_cast<std::uintmax_t>(keep_bytes), ec);
        if (ec) throw std::runtime_error(path + ": cannot truncate: " + ec.message());
        file_ = std::fopen(path.c_str(), "ab");
    } else {
        file_ = std::fopen(path.c_str(), "wb");
    }
    if (!file_) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
}

CandidateAppender::~CandidateAppender() {
    if (file_) std::fclose(file_);
}

void CandidateAppender::append(const std::string& line) {
    // One write of the whole line, so that a crash leaves at most an unterminated tail.
    const std::string terminated = line + '\n';
    if (std::fwrite(terminated.data(), 1, terminated.size(), file_) != terminated.size() || std::fflush(file_) != 0)
        throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
}

void CandidateAppender::close() {
    if (!file_) return;
    const bool ok = std::fflush(file_) == 0 && ::fsync(::fileno(file_)) == 0;
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!ok || !closed) throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
}

}  // namespace ankle
