// candidates.jsonl on disk: reading back what an earlier (possibly interrupted) run wrote,
// and appending records one line at a time, flushed as each is written, so that a crash
// loses at most the line being written.
#pragma once

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "app/study/candidate_record_json.h"
#include "app/study/study_types.h"

namespace ankle {

struct StoredRecord {
    std::string line;  // as written, without the newline
    CandidateRecord record;
};

struct CandidateFileContents {
    std::vector<StoredRecord> records;  // in file order
    bool truncated_tail = false;        // an unterminated last line was found (and ignored)
};

// Reads candidates.jsonl one line at a time, so that memory does not grow with the file.
// A missing file reads as empty; an unterminated last line (a write cut short by a crash)
// ends the records, with truncatedTail() set; any other line that is not a record of
// `study` throws std::runtime_error("PATH:LINE: ...").
class CandidateReader {
public:
    CandidateReader(const std::string& path, const StudyDescription& study);
    // The next record, or false at the end.
    bool next(StoredRecord& out);
    bool truncatedTail() const { return truncated_tail_; }
    const std::string& path() const { return path_; }

private:
    std::string path_;
    RecordReader records_;
    std::ifstream in_;
    int line_number_ = 0;
    bool truncated_tail_ = false;
};

// Reads the records of `path` whole (CandidateReader's rules); a missing file reads as empty. An unterminated last line
// (a write cut short by a crash) is ignored; any other line that is not a record of
// `study` throws std::runtime_error("PATH:LINE: ...").
CandidateFileContents readCandidateFile(const std::string& path, const StudyDescription& study);

class CandidateAppender {
public:
    // Opens `path` for appending after truncating it to `keep_bytes` (0: start afresh).
    CandidateAppender(const std::string& path, long long keep_bytes);
    ~CandidateAppender();
    CandidateAppender(const CandidateAppender&) = delete;
    CandidateAppender& operator=(const CandidateAppender&) = delete;

    void append(const std::string& line);  // writes line + '\n' and flushes
    void close();                          // fsyncs and closes; throws on failure

private:
    std::string path_;
    std::FILE* file_ = nullptr;
};

}  // namespace ankle
