#include "app/study/study_merge.h"

#include <filesystem>
#include <map>
#include <stdexcept>

#include "app/common/output_files.h"
#include "app/study/candidate_file.h"
#include "app/study/study_manifest.h"
#include "app/study/study_runner.h"

namespace ankle {
namespace {

std::string join(const std::string& dir, const char* file) { return dir + "/" + file; }

bool samePath(const std::string& a, const std::string& b) {
    std::error_code ec1, ec2;
    const auto ca = std::filesystem::weakly_canonical(a, ec1);
    const auto cb = std::filesystem::weakly_canonical(b, ec2);
    return !ec1 && !ec2 && ca == cb;
}

}  // namespace

MergeResult mergeShards(const std::vector<std::string>& dirs, const std::string& out_dir, bool report) {
    if (dirs.empty()) throw std::runtime_error("merge: no shard directories given");
    std::vector<StudyManifest> manifests;
    for (const std::string& d : dirs) {
        if (samePath(d, out_dir))
            throw std::runtime_error("merge: the output directory " + out_dir + " is also a shard; choose another");
        manifests.push_back(readManifest(join(d, study_files::kManifest)));
    }
    const StudyManifest& first = manifests.front();
    const int n = first.shard.count;
    std::map<int, size_t> by_shard;  // K → position in dirs
    for (size_t i = 0; i < dirs.size(); ++i) {
        const StudyManifest& m = manifests[i];
        if (!sameStudy(m, first))
            throw std::runtime_error("merge: " + dirs[i] + " holds another study than " + dirs[0] + " (" +
                                     m.study_file + ", --models " + std::to_string(m.models) + ")");
        if (m.shard.count != n)
            throw std::runtime_error("merge: " + dirs[i] + " is shard " + m.shard.str() + " but " + dirs[0] +
                                     " is shard " + first.shard.str());
        if (!by_shard.emplace(m.shard.index, i).second)
            throw std::runtime_error("merge: " + dirs[by_shard[m.shard.index]] + " and " + dirs[i] +
                                     " are both shard " + m.shard.str());
        if (!m.finished)
            throw std::runtime_error("merge: shard " + m.shard.str() + " in " + dirs[i] +
                                     " has not finished (continue it with --resume)");
    }
    if (static_cast<int>(dirs.size()) != n) {
        std::string missing;
        for (int k = 0; k < n; ++k)
            if (!by_shard.count(k))
                missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(n);
        throw std::runtime_error("merge: shards missing: " + missing);
    }

    const StudyDescription study = studyFromManifest(first);
    const std::vector<CandidateId> plan = planCandidates(study, Shard{});
    std::vector<StoredRecord> by_ordinal(plan.size());
    std::vector<bool> present(plan.size(), false);
    for (size_t i = 0; i < dirs.size(); ++i) {
        const Shard shard = manifests[i].shard;
        const std::string path = join(dirs[i], study_files::kCandidates);
        CandidateFileContents contents = readCandidateFile(path, study);
        if (contents.truncated_tail) throw std::runtime_error(path + ": ends in an unfinished line");
        int count = 0;
        for (StoredRecord& s : contents.records) {
            const int ordinal = ordinalOf(study, s.record.run, s.record.index);
            if (!shard.owns(ordinal) || present[ordinal])
                throw std::runtime_error(path + ": candidate " + std::to_string(s.record.index) + " of run '" +
                                         study.runs[s.record.run].id + "' is " +
                                         (present[ordinal] ? "duplicated" : "not in shard " + shard.str()));
            present[ordinal] = true;
            by_ordinal[ordinal] = std::move(s);
            ++count;
        }
        if (count != manifests[i].planned)
            throw std::runtime_error(path + ": " + std::to_string(count) + " records where shard " + shard.str() +
                                     " has " + std::to_string(manifests[i].planned) + " candidates");
    }

    MergeResult result;
    result.shards = n;
    std::string text;
    std::vector<CandidateRecord> records;
    records.reserve(plan.size());
    for (StoredRecord& s : by_ordinal) {
        text += s.line;
        text += '\n';
        result.accepted += s.record.accepted;
        records.push_back(std::move(s.record));
    }
    result.candidates = static_cast<int>(records.size());

    makeDirectories(out_dir);
    const DirectoryLock lock(out_dir);
    removeFinalOutputs(out_dir);
    StudyManifest merged = first;
    merged.shard = Shard{};
    merged.threads = 0;
    merged.planned = static_cast<int>(plan.size());
    merged.finished = true;
    writeFileAtomically(join(out_dir, study_files::kCandidates), text);
    writeFileAtomically(join(out_dir, study_files::kManifest), manifestJson(merged));
    writeStudyOutputs(study, records, out_dir, report);
    return result;
}

}  // namespace ankle
