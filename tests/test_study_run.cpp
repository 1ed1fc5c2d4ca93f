// The study end to end on a small study (2 runs × 6 candidates): records identical for
// any number of threads, for shards merged, and after resuming an interrupted run; the
// summary has every field; records read back exactly.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/common/json_reader.h"
#include "app/study/candidate_evaluator.h"
#include "app/study/candidate_record_json.h"
#include "app/study/study_merge.h"
#include "app/study/study_runner.h"
#include "support/small_study.h"
#include "support/temp_dir.h"
#include "xml/study_reader.h"

namespace ankle {
namespace {

using test::readFile;

namespace fs = std::filesystem;

const std::string kStudyXml =
    test::studyXml("small", {
                                R"(<run id="narrow" geo_mod="0.5" mat_mod="0.5" m="5" candidates="6" seed="11"/>)",
                                R"(<run id="wide" geo_mod="1.5" mat_mod="0.5" m="7" candidates="6" seed="12"/>)",
                            });

StudyDescription smallStudy() { return test::readStudyAsShipped(kStudyXml, "small"); }

class StudyDirectory : public ::testing::Test {
protected:
    StudyRunResult run(const std::string& name, int threads, Shard shard = {}, bool resume = false, int models = 0,
                       RecordDetail records = RecordDetail::Compact) {
        StudyRunOptions o;
        o.records = records;
        o.out_dir = dir(name);
        o.threads = threads;
        o.shard = shard;
        o.resume = resume;
        o.models = models;
        o.progress = false;
        return runStudy(smallStudy(), o);
    }
    std::string dir(const std::string& name) const { return (root_ / name).string(); }
    std::string file(const std::string& name, const char* f) const { return readFile(root_ / name / f); }

    // One unsharded single-thread run that the others are compared with.
    const std::string& reference() {
        if (reference_.empty()) {
            run("reference", 1);
            reference_ = file("reference", study_files::kCandidates);
            reference_summary_ = file("reference", study_files::kSummary);
        }
        return reference_;
    }

    test::TempDir tmp_{"ankle_study_run"};
    const fs::path root_ = tmp_.path;
    std::string reference_, reference_summary_;
};

TEST_F(StudyDirectory, OneRecordPerCandidateInOrder) {
    const std::string text = reference();
    std::istringstream lines(text);
    std::string line;
    int n = 0;
    const StudyDescription study = smallStudy();
    while (std::getline(lines, line)) {
        const CandidateRecord r = recordFromJsonLine(study, line);
        EXPECT_EQ(r.run, n / 6);
        EXPECT_EQ(r.index, n % 6);
        ++n;
    }
    EXPECT_EQ(n, 12);
    EXPECT_EQ(text.back(), '\n');
}

TEST_F(StudyDirectory, SameBytesForOneAndTwoThreads) {
    const std::string one = reference();
    run("two", 2);
    EXPECT_EQ(file("two", study_files::kCandidates), one);
    EXPECT_EQ(file("two", study_files::kSummary), reference_summary_);
}

TEST_F(StudyDirectory, ShardsMergedGiveTheUnshardedOutputs) {
    const std::string whole = reference();
    for (int k = 0; k < 3; ++k) {
        const StudyRunResult r = run("shard" + std::to_string(k), 2, Shard{k, 3});
        EXPECT_EQ(r.planned, 4);
        EXPECT_FALSE(r.summarized);
        EXPECT_FALSE(fs::exists(root_ / ("shard" + std::to_string(k)) / study_files::kSummary));
    }
    // In any order on the command line.
    const MergeResult m = mergeShards({dir("shard2"), dir("shard0"), dir("shard1")}, dir("merged"), nullptr);
    EXPECT_EQ(m.shards, 3);
    EXPECT_EQ(m.candidates, 12);
    EXPECT_EQ(file("merged", study_files::kCandidates), whole);
    EXPECT_EQ(file("merged", study_files::kSummary), reference_summary_);
}

TEST_F(StudyDirectory, MergeRefusesAnIncompleteOrMixedSet) {
    run("s0", 1, Shard{0, 2});
    run("s1", 1, Shard{1, 2});
    EXPECT_THROW(mergeShards({dir("s0")}, dir("m"), nullptr), std::runtime_error);              // 1/2 missing
    EXPECT_THROW(mergeShards({dir("s0"), dir("s0")}, dir("m"), nullptr), std::runtime_error);   // twice
    EXPECT_THROW(mergeShards({dir("s0"), dir("s1")}, dir("s0"), nullptr), std::runtime_error);  // into a shard
    run("other", 1, Shard{1, 2}, false, 2);  // another --models: another study
    EXPECT_THROW(mergeShards({dir("s0"), dir("other")}, dir("m"), nullptr), std::runtime_error);
    // A shard that lost records is not complete.
    const fs::path records = root_ / "s1" / study_files::kCandidates;
    const std::string text = readFile(records);
    std::ofstream(records, std::ios::binary) << text.substr(0, text.find('\n') + 1);
    EXPECT_THROW(mergeShards({dir("s0"), dir("s1")}, dir("m"), nullptr), std::runtime_error);
    EXPECT_FALSE(fs::exists(root_ / "m" / study_files::kSummary));
}

TEST_F(StudyDirectory, ResumeAfterACrashMidLine) {
    const std::string whole = reference();
    run("crashed", 1);
    // A crash during the 8th record's write: 7 complete lines and part of the 8th.
    size_t cut = 0;
    for (int i = 0; i < 7; ++i) cut = whole.find('\n', cut) + 1;
    cut += 100;
    fs::resize_file(root_ / "crashed" / study_files::kCandidates, cut);
    fs::remove(root_ / "crashed" / study_files::kSummary);

    const StudyRunResult r = run("crashed", 2, Shard{}, true);
    EXPECT_EQ(r.reused, 7);
    EXPECT_EQ(r.computed, 5);
    EXPECT_EQ(file("crashed", study_files::kCandidates), whole);
    EXPECT_EQ(file("crashed", study_files::kSummary), reference_summary_);

    // Resuming a finished study computes nothing.
    const StudyRunResult again = run("crashed", 1, Shard{}, true);
    EXPECT_EQ(again.computed, 0);
    EXPECT_EQ(file("crashed", study_files::kCandidates), whole);
}

TEST_F(StudyDirectory, ResumeOfAShardThenMerge) {
    const std::string whole = reference();
    run("a", 1, Shard{0, 2});
    run("b", 1, Shard{1, 2});
    const std::string b = file("b", study_files::kCandidates);
    fs::resize_file(root_ / "b" / study_files::kCandidates, b.find('\n') + 10);
    EXPECT_EQ(run("b", 2, Shard{1, 2}, true).reused, 1);
    EXPECT_EQ(file("b", study_files::kCandidates), b);
    mergeShards({dir("a"), dir("b")}, dir("m"), nullptr);
    EXPECT_EQ(file("m", study_files::kCandidates), whole);
}

// --records full keeps every curve and statistic, and summarizes to the same bytes; a
// directory resumes and merges only with the detail it holds.
TEST_F(StudyDirectory, FullRecordsGiveTheSameSummaryAndKeepTheirDetail) {
    reference();
    run("full", 2, Shard{}, false, 0, RecordDetail::Full);
    EXPECT_EQ(file("full", study_files::kSummary), reference_summary_);
    const std::string full = file("full", study_files::kCandidates);
    EXPECT_GT(full.size(), 2 * reference_.size());
    EXPECT_NE(file("full", study_files::kManifest).find("\"records\": \"full\""), std::string::npos);
    EXPECT_THROW(run("full", 1, Shard{}, true), std::runtime_error);  // compact asked, full held
    fs::resize_file(root_ / "full" / study_files::kCandidates, full.find('\n') + 1);
    EXPECT_EQ(run("full", 1, Shard{}, true, 0, RecordDetail::Full).reused, 1);
    EXPECT_EQ(file("full", study_files::kCandidates), full);
    run("c0", 1, Shard{0, 2});
    run("f1", 1, Shard{1, 2}, false, 0, RecordDetail::Full);
    EXPECT_THROW(mergeShards({dir("c0"), dir("f1")}, dir("m"), nullptr), std::runtime_error);
}

// Merge streams each shard in candidate order: a shard whose records are out of order is
// refused, and the output directory keeps what it had.
TEST_F(StudyDirectory, MergeRefusesAShardOutOfOrder) {
    const std::string whole = reference();
    run("s0", 1, Shard{0, 2});
    run("s1", 1, Shard{1, 2});
    mergeShards({dir("s0"), dir("s1")}, dir("m"), nullptr);
    ASSERT_EQ(file("m", study_files::kCandidates), whole);
    const fs::path records = root_ / "s1" / study_files::kCandidates;
    const std::string text = readFile(records);
    const size_t first = text.find('\n') + 1, second = text.find('\n', first) + 1;
    std::ofstream(records, std::ios::binary)
        << text.substr(first, second - first) << text.substr(0, first) << text.substr(second);
    EXPECT_THROW(mergeShards({dir("s0"), dir("s1")}, dir("m"), nullptr), std::runtime_error);
    EXPECT_EQ(file("m", study_files::kCandidates), whole);
    EXPECT_EQ(file("m", study_files::kSummary), reference_summary_);
}

// A resumed study whose records have a gap (an interrupted run's later records after the
// ones it had not reached) gives the bytes of a fresh run.
TEST_F(StudyDirectory, ResumeAcrossAGapGivesTheFreshBytes) {
    const std::string whole = reference();
    run("gap", 1);
    std::vector<std::string> lines;
    std::istringstream in(whole);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    std::ofstream out(root_ / "gap" / study_files::kCandidates, std::ios::binary);
    for (int i : {0, 1, 2, 3, 7, 8, 10, 2}) out << lines[i] << '\n';  // a gap, and a duplicate
    out.close();
    const StudyRunResult r = run("gap", 2, Shard{}, true);
    EXPECT_EQ(r.reused, 7);
    EXPECT_EQ(r.computed, 5);
    EXPECT_EQ(file("gap", study_files::kCandidates), whole);
    EXPECT_EQ(file("gap", study_files::kSummary), reference_summary_);
}

TEST_F(StudyDirectory, ResumeRefusesAnotherStudy) {
    run("x", 1, Shard{}, false, 2);
    EXPECT_THROW(run("x", 1, Shard{}, true, 3), std::runtime_error);
    EXPECT_THROW(run("x", 1, Shard{0, 2}, true, 2), std::runtime_error);
}

TEST_F(StudyDirectory, ADescriptionChangedAfterReadingIsRefused) {
    StudyDescription changed = smallStudy();
    changed.perturb_radii = true;  // the texts in study.json would not say so
    StudyRunOptions o;
    o.out_dir = dir("changed");
    o.progress = false;
    EXPECT_THROW(runStudy(changed, o), std::invalid_argument);
}

TEST_F(StudyDirectory, AnUnfinishedDirectoryShowsNoSummary) {
    fs::create_directories(root_ / "stale");
    std::ofstream(root_ / "stale" / study_files::kSummary) << "{}";
    std::ofstream(root_ / "stale" / study_files::kReport) << "# old";
    run("stale", 1, Shard{0, 2});  // a shard never writes them
    EXPECT_FALSE(fs::exists(root_ / "stale" / study_files::kSummary));
    EXPECT_FALSE(fs::exists(root_ / "stale" / study_files::kReport));
    const JsonDocument manifest_doc = parseJson(file("stale", study_files::kManifest));
    const JsonValue& manifest = manifest_doc.root();
    EXPECT_TRUE(manifest.at("finished").asBool());
    EXPECT_EQ(manifest.at("shard").asString(), "0/2");
}

TEST_F(StudyDirectory, SummaryHasEveryField) {
    reference();
    const JsonDocument doc = parseJson(reference_summary_);
    const JsonValue& s = doc.root();
    EXPECT_EQ(s.at("study_file").asString(), std::string(ANKLE_SOURCE_DIR) + "/xml/small.xml");
    EXPECT_EQ(s.at("candidates").asInt(), 12);
    const int accepted = s.at("accepted").asInt();
    EXPECT_DOUBLE_EQ(s.at("success_ratio").asNumber(), accepted / 12.0);
    EXPECT_EQ(s.at("seeds").asNumbers(), (std::vector<double>{11, 12}));
    const std::vector<std::string> ligaments = {"ATT", "TC", "PTT", "ATF", "CF", "PTF"};
    const std::vector<std::string> approaches = {"strain-free", "2% shortening", "random #0", "random #1", "random #2"};
    const auto& runs = s.at("runs").asArray();
    ASSERT_EQ(runs.size(), 2u);
    int sum_accepted = 0;
    for (size_t r = 0; r < runs.size(); ++r) {
        const JsonValue& run = runs[r];
        EXPECT_EQ(run.at("id").asString(), r == 0 ? "narrow" : "wide");
        EXPECT_EQ(run.at("geo_mod_mm").asNumber(), r == 0 ? 0.5 : 1.5);
        EXPECT_EQ(run.at("mat_mod_pct").asNumber(), 0.5);
        EXPECT_EQ(run.at("m").asNumber(), r == 0 ? 5 : 7);
        EXPECT_EQ(run.at("candidates").asInt(), 6);
        const int acc = run.at("accepted").asInt();
        sum_accepted += acc;
        ASSERT_GT(acc, 0) << "the small study needs accepted candidates to check the statistics";
        for (const std::string& l : ligaments) {
            const JsonValue& p = run.at("prestrain").at(l);
            const double mean = p.at("mean_pct").asNumber(), max = p.at("max_pct").asNumber();
            const double slack = p.at("slack_share").asNumber();
            EXPECT_GE(mean, 0);
            EXPECT_LE(mean, max);
            EXPECT_GE(slack, 0);
            EXPECT_LE(slack, 1);
        }
        for (const std::string& a : approaches) {
            const JsonValue& e = run.at("error_deg").at(a);
            EXPECT_GE(e.at("avg").asNumber(), 0);
            EXPECT_LE(e.at("avg").asNumber(), e.at("max").asNumber());
        }
        int rejected = 0;
        for (const JsonValue& n : run.at("rejections").members()) {
            EXPECT_NE(n.key().find(" ("), std::string::npos) << n.key();  // "reason (variant)"
            rejected += n.asInt();
        }
        EXPECT_EQ(rejected + acc, 6);
    }
    EXPECT_EQ(sum_accepted, accepted);
}

TEST_F(StudyDirectory, SummaryStatisticsFollowTheirDefinitions) {
    reference();
    const StudyDescription study = smallStudy();
    std::vector<CandidateRecord> records;
    std::istringstream lines(reference_);
    for (std::string line; std::getline(lines, line);) records.push_back(recordFromJsonLine(study, line));
    const JsonDocument doc = parseJson(reference_summary_);
    const JsonValue& s = doc.root();
    for (int r = 0; r < 2; ++r) {
        double sum = 0, max = 0, err_sum = 0, err_max = 0;
        int slack = 0, n = 0;
        for (const CandidateRecord& c : records) {
            if (c.run != r || !c.accepted) continue;
            ++n;
            const double p = c.prestrain[4];  // CF
            sum += p > 0 ? 100 * p : 0;
            max = std::max(max, 100 * p);
            slack += p <= 0;
            err_sum += c.approach(1).error;
            err_max = std::max(err_max, c.approach(1).error);
        }
        const JsonValue& run = s.at("runs").asArray()[r];
        EXPECT_NEAR(run.at("prestrain").at("CF").at("mean_pct").asNumber(), sum / n, 1e-12);
        EXPECT_NEAR(run.at("prestrain").at("CF").at("max_pct").asNumber(), max, 1e-12);
        EXPECT_NEAR(run.at("prestrain").at("CF").at("slack_share").asNumber(), static_cast<double>(slack) / n, 1e-12);
        EXPECT_NEAR(run.at("error_deg").at("2% shortening").at("avg").asNumber(), err_sum / n, 1e-12);
        EXPECT_EQ(run.at("error_deg").at("2% shortening").at("max").asNumber(), err_max);
    }
}

TEST(StudyRecords, ReadBackExactly) {
    const StudyDescription study = smallStudy();
    CandidateEvaluator evaluator(study);
    for (int j = 0; j < 3; ++j) {
        const CandidateRecord r = evaluator.evaluate(1, j);
        const std::string line = recordJsonLine(study, r);
        EXPECT_EQ(line.find('\n'), std::string::npos);
        const CandidateRecord back = recordFromJsonLine(study, line);
        EXPECT_EQ(recordJsonLine(study, back), line);
        EXPECT_EQ(back.reference().slack_mm, r.reference().slack_mm);
        EXPECT_EQ(back.reference().curve.response, r.reference().curve.response);
        EXPECT_EQ(back.errors(), r.errors());
        EXPECT_EQ(back.model.contacts[1].first.centre_mm, r.model.contacts[1].first.centre_mm);
        EXPECT_EQ(back.model.ligaments[2].parameters.at("B"), r.model.ligaments[2].parameters.at("B"));
        if (r.accepted) {
            EXPECT_EQ(r.approachCount(), 5u);
            EXPECT_EQ(r.errors().size(), 5u);
            EXPECT_EQ(r.reference().curve.response.size(), 51u);
        }
    }
}

// Both details read back to the same values, every double exactly: a compact record holds
// what the summary, the report and --resume use, a full one everything.
TEST(StudyRecords, CompactAndFullRecordsReadBackExactly) {
    const StudyDescription study = smallStudy();
    CandidateEvaluator evaluator(study);
    std::vector<CandidateRecord> original, compact, full;
    for (int run = 0; run < 2; ++run)
        for (int j = 0; j < 6; ++j) {
            original.push_back(evaluator.evaluate(run, j));
            const CandidateRecord& r = original.back();
            for (RecordDetail detail : {RecordDetail::Compact, RecordDetail::Full}) {
                const std::string line = recordJsonLine(study, r, detail);
                const CandidateRecord back = recordFromJsonLine(study, line);
                EXPECT_EQ(recordJsonLine(study, back, detail), line);
                EXPECT_EQ(back.accepted, r.accepted);
                EXPECT_EQ(back.reject_reason, r.reject_reason);
                EXPECT_EQ(back.reference().slack_mm, r.reference().slack_mm);
                EXPECT_EQ(back.rest_length_mm, r.rest_length_mm);
                EXPECT_EQ(back.prestrain, r.prestrain);
                EXPECT_EQ(back.reference().rest, r.reference().rest);
                EXPECT_EQ(back.reference().curve.response, r.reference().curve.response);
                EXPECT_EQ(back.reference().solved, r.reference().solved);
                EXPECT_EQ(back.errors(), r.errors());
                EXPECT_EQ(back.reference().zone.wide(), r.reference().zone.wide());
                ASSERT_EQ(back.approachCount(), r.approachCount());
                for (size_t k = 0; k < r.approachCount(); ++k) {
                    EXPECT_EQ(back.approach(k).solved, r.approach(k).solved);
                    EXPECT_EQ(back.approach(k).error_range, r.approach(k).error_range);
                    EXPECT_EQ(back.approach(k).zone.wide(), r.approach(k).zone.wide());
                }
                EXPECT_EQ(back.solves, r.solves);
                for (size_t i = 0; i < r.model.ligaments.size(); ++i) {
                    EXPECT_EQ(back.model.ligaments[i].origin.point_mm, r.model.ligaments[i].origin.point_mm);
                    EXPECT_EQ(back.model.ligaments[i].insertion.point_mm, r.model.ligaments[i].insertion.point_mm);
                    EXPECT_EQ(back.model.ligaments[i].parameters.at("A"), r.model.ligaments[i].parameters.at("A"));
                }
                for (size_t c = 0; c < r.model.contacts.size(); ++c) {
                    EXPECT_EQ(back.model.contacts[c].first.centre_mm, r.model.contacts[c].first.centre_mm);
                    EXPECT_EQ(back.model.contacts[c].second.E_MPa, r.model.contacts[c].second.E_MPa);
                }
                if (detail == RecordDetail::Full) {
                    for (size_t k = 0; k < r.approachCount(); ++k) {
                        EXPECT_EQ(back.approach(k).curve.response, r.approach(k).curve.response);
                        EXPECT_EQ(back.approach(k).slack_mm, r.approach(k).slack_mm);
                        EXPECT_EQ(back.approach(k).rest, r.approach(k).rest);
                        EXPECT_EQ(back.approach(k).stats.iterations, r.approach(k).stats.iterations);
                    }
                    EXPECT_EQ(back.reference().stats.iterations, r.reference().stats.iterations);
                    full.push_back(back);
                } else {
                    EXPECT_LT(line.size(), recordJsonLine(study, r, RecordDetail::Full).size() / 2);
                    compact.push_back(back);
                }
            }
        }
    EXPECT_EQ(summaryJson(study, summarize(study, compact)), summaryJson(study, summarize(study, original)));
    EXPECT_EQ(summaryJson(study, summarize(study, full)), summaryJson(study, summarize(study, original)));
}

TEST(StudyRecords, FreeJointRecordsReadBack) {
    const std::string model = std::string(ANKLE_SOURCE_DIR) + "/xml/ankle_3d.xml";
    if (!fs::exists(model)) GTEST_SKIP() << model << " is not there";
    std::string xml = kStudyXml;
    xml.replace(xml.find("planar_ankle.xml"), 16, "ankle_3d.xml");
    const StudyDescription study = test::readStudyAsShipped(xml, "small3d");
    ASSERT_EQ(study.base.joints.front().type, JointType::Free);
    CandidateEvaluator evaluator(study);
    const CandidateRecord r = evaluator.evaluate(0, 0);
    const std::string line = recordJsonLine(study, r);
    EXPECT_NE(line.find("\"internal_rotation_deg\""), std::string::npos);
    const CandidateRecord back = recordFromJsonLine(study, line);
    EXPECT_EQ(recordJsonLine(study, back), line);
    ASSERT_EQ(back.reference().rest.size(), 6u);  // the free joint's reported coordinates
    EXPECT_EQ(back.reference().rest, r.reference().rest);
    EXPECT_EQ(back.model.ligaments[0].origin.point_mm.z(), r.model.ligaments[0].origin.point_mm.z());
}

TEST(StudyRecords, BlankevoortRecordsKeepTheirLawsParameters) {
    std::string xml = kStudyXml;
    xml.replace(xml.find("planar_ankle.xml"), 16, "planar_ankle_blankevoort.xml");
    const StudyDescription study = test::readStudyAsShipped(xml, "smallb");
    ASSERT_EQ(study.base.ligaments[0].law, "blankevoort");
    CandidateEvaluator evaluator(study);
    const CandidateRecord r = evaluator.evaluate(0, 1);
    const std::string line = recordJsonLine(study, r);
    EXPECT_NE(line.find("\"stiffness_N\""), std::string::npos);
    EXPECT_EQ(line.find("\"A_N\""), std::string::npos);
    EXPECT_EQ(line.find("\"transition_strain\""), std::string::npos);  // not perturbed
    const CandidateRecord back = recordFromJsonLine(study, line);
    EXPECT_EQ(recordJsonLine(study, back), line);
    EXPECT_EQ(back.model.ligaments[4].parameters.at("stiffness"), r.model.ligaments[4].parameters.at("stiffness"));
    EXPECT_NE(r.model.ligaments[4].parameters.at("stiffness"), study.base.ligaments[4].parameters.at("stiffness"));
}

TEST(StudyRecords, ARejectedGeometryRecordsItsReason) {
    StudyDescription study = smallStudy();
    study.perturb_radii = true;  // ±1.5 mm on radii 22 and 21 swaps them now and then
    CandidateEvaluator evaluator(study);
    for (int j = 0; j < 6; ++j) {
        const CandidateRecord r = evaluator.evaluate(1, j);
        if (r.failed_variant != "geometry") continue;
        EXPECT_FALSE(r.accepted);
        EXPECT_EQ(r.reject_reason, "invalid_geometry");
        EXPECT_NE(r.reject_detail.find("radius"), std::string::npos);
        const std::string line = recordJsonLine(study, r);
        EXPECT_EQ(recordJsonLine(study, recordFromJsonLine(study, line)), line);
        return;
    }
    GTEST_SKIP() << "no invalid geometry among these candidates";
}

TEST(JsonReader, ParsesWhatTheWriterWrites) {
    const JsonDocument doc =
        parseJson(R"({"a": [1, -2.5e-3, 1.7976931348623157e308], "s": "x\"\\\n\u00e9", "t": true, "n": null})");
    const JsonValue& v = doc.root();
    EXPECT_EQ(v.at("a").asNumbers(), (std::vector<double>{1, -2.5e-3, 1.7976931348623157e308}));
    EXPECT_EQ(v.at("s").asString(), "x\"\\\n\xC3\xA9");
    EXPECT_TRUE(v.at("t").asBool());
    EXPECT_TRUE(v.at("n").isNull());
    EXPECT_THROW(parseJson(R"({"a": [1, 2)"), JsonError);
    EXPECT_THROW(parseJson("{\"a\": nan}"), JsonError);
    EXPECT_THROW(parseJson("{} x"), JsonError);
    EXPECT_THROW(v.at("missing"), JsonError);
    EXPECT_THROW(v.at("s").asNumber(), JsonError);
}

// The document is flat (each container's elements side by side, filled as each closes):
// nesting, member keys and empty containers come back as written, and a document parsed
// again holds the new text alone.
TEST(JsonReader, NestedContainersAndReuse) {
    JsonDocument doc;
    doc.parse(R"({"p": [[1, 2], [], [3, [4, {"k": "v", "e": {}}]]], "q": {"r": [5], "s": "t"}, "u": 6})");
    const JsonValue& v = doc.root();
    const JsonValue::Elements members = v.members();
    ASSERT_EQ(members.size(), 3u);
    EXPECT_EQ(members[0].key(), "p");
    EXPECT_EQ(members[1].key(), "q");
    EXPECT_EQ(members[2].key(), "u");
    const JsonValue::Elements p = v.at("p").asArray();
    ASSERT_EQ(p.size(), 3u);
    EXPECT_EQ(p[0].asNumbers(), (std::vector<double>{1, 2}));
    EXPECT_TRUE(p[1].asArray().empty());
    EXPECT_EQ(p[2].asArray()[0].asNumber(), 3);
    const JsonValue& inner = p[2].asArray()[1].asArray()[1];
    EXPECT_EQ(inner.at("k").asStringView(), "v");
    EXPECT_TRUE(inner.at("e").members().empty());
    EXPECT_EQ(v.at("q").at("r").asNumbers(), (std::vector<double>{5}));
    EXPECT_EQ(v.at("q").at("s").asString(), "t");
    EXPECT_EQ(v.at("u").asInt(), 6);
    EXPECT_THROW(v.at("p").members(), JsonError);

    doc.parse(R"(["w", {"p": 7}])");
    const JsonValue::Elements a = doc.root().asArray();
    ASSERT_EQ(a.size(), 2u);
    EXPECT_EQ(a[0].asStringView(), "w");
    EXPECT_EQ(a[1].members().size(), 1u);
    EXPECT_EQ(a[1].at("p").asNumber(), 7);
    EXPECT_THROW(doc.parse("[1, "), JsonError);
    EXPECT_THROW(doc.root(), JsonError);  // a failed parse leaves the document empty
    EXPECT_THROW(doc.parse(std::string(65, '[') + std::string(65, ']')), JsonError);
    doc.parse(std::string(64, '[') + std::string(64, ']'));
    EXPECT_EQ(doc.root().asArray().size(), 1u);
}

}  // namespace
}  // namespace ankle

namespace ankle {
namespace {

// A variant whose no-load equilibria form a zone: its rest is the rest rule's pose of that
// zone, whichever solver path reached the zone. (Default study, run 2, candidate 173,
// approach random #1: Newton from the reference pose stalls; a damped step on the normal
// equations meets the tolerance at a root on the zone's edge, 2° from the rule's pose,
// which is why that step is not taken without a load; the zone's phase I from where
// Newton stopped finds the zone without Ipopt.)
TEST(StudyCandidate, ARestInANeutralZoneIsTheRestRulesPose) {
    const StudyDescription study = readDefaultStudy();
    CandidateEvaluator evaluator(study);
    const CandidateRecord r = evaluator.evaluate(1, 173);
    ASSERT_TRUE(r.accepted) << r.reject_reason << ": " << r.reject_detail;
    ASSERT_GT(r.approachCount(), 3u);
    const ZoneBounds& zone = r.approach(3).zone;
    ASSERT_TRUE(zone.wide());
    EXPECT_NEAR(zone.lo[0], 0.74316, 1e-4);
    EXPECT_NEAR(zone.hi[0], 3.15626, 1e-4);
    EXPECT_NEAR(r.approach(3).rest.at(0), 0.74316, 1e-4);
    // Found by the zone's own phase I where Newton stalled, not by a minimising path.
    EXPECT_EQ(r.approach(3).stats.ipopt, 0);
    EXPECT_EQ(r.approach(3).stats.assembler, 0);
}

// A variant whose no-load equilibrium is unique, where Newton from the reference pose
// stalls and the zone's phase I finds no interior: Newton allowed Levenberg–Marquardt
// steps on the normal equations goes on from where it stopped to the rest that the
// minimising paths found before (their poses below, to the solver's tolerance).
// (Default study, run 1: candidate 8's strain-free variant, a zone of zero width where
// every element is at its limit, went to Ipopt; candidate 69's random #0, a loaded rest
// with a stiff joint, to the Assembler.)
TEST(StudyCandidate, AUniqueRestWhereNewtonStallsNeedsNoMinimisingPath) {
    const StudyDescription study = readDefaultStudy();
    const std::vector<std::string> names = approachNames(study);
    CandidateEvaluator evaluator(study);
    struct Case {
        int index;
        std::string approach;
        double theta_deg, x_mm, y_mm, tolerance;  // the rest before, and how near it must be
    };
    for (const Case& c :
         {Case{8, "strain-free", 2.033377504066093, -0.11087464358646984, 0.24853714102704827, 1e-6},
          Case{69, "random #0", -1.8992465132297438, -0.025514206614990157, 0.11115711753289094, 1e-10}}) {
        SCOPED_TRACE("candidate " + std::to_string(c.index) + ", " + c.approach);
        const CandidateRecord r = evaluator.evaluate(0, c.index);
        ASSERT_TRUE(r.accepted) << r.reject_reason << ": " << r.reject_detail;
        const size_t k = std::find(names.begin(), names.end(), c.approach) - names.begin();
        ASSERT_LT(k, r.approachCount());
        const VariantResult& a = r.approach(k);
        EXPECT_EQ(a.stats.ipopt, 0);
        EXPECT_EQ(a.stats.assembler, 0);
        EXPECT_FALSE(a.zone.wide());
        ASSERT_EQ(a.rest.size(), 3u);
        EXPECT_NEAR(a.rest[0], c.theta_deg, c.tolerance);
        EXPECT_NEAR(a.rest[1], c.x_mm, c.tolerance);
        EXPECT_NEAR(a.rest[2], c.y_mm, c.tolerance);
    }
}

}  // namespace
}  // namespace ankle
