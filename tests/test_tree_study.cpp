// The study on models that take the general statics: a small study of the Lachman knee
// (a force sweep) and of the subtalar ankle (a moment sweep) end to end, their error named
// in the response's unit in the records and the summary; and the planar ankle with a third
// body welded to the talus, which the general statics solve, giving the two-body study's
// errors and their ranges over the neutral zones candidate by candidate; and on a tree whose
// variants' rests lie in neutral zones, the error's range over them is an interval holding
// the error.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "app/common/json_reader.h"
#include "app/study/candidate_evaluator.h"
#include "app/study/candidate_record_json.h"
#include "app/study/study_runner.h"
#include "description/validate.h"
#include "support/small_study.h"
#include "support/temp_dir.h"
#include "xml/study_reader.h"

namespace ankle {
namespace {

// A one-run study of `base` (a shipped model) with the paper's approaches.
std::string oneRunStudy(const std::string& base, int candidates) {
    return "<?xml version=\"1.0\"?>\n<ankle_study name=\"tree\" version=\"1\">\n  <base_model file=\"" + base +
           "\"/>\n  <runs>\n    <run id=\"1\" geo_mod=\"0.5\" mat_mod=\"0.5\" m=\"5\" candidates=\"" +
           std::to_string(candidates) + "\" seed=\"20240105\"/>\n  </runs>\n</ankle_study>\n";
}

struct StudyFiles {
    std::string records, summary;
};

StudyFiles runSmallStudy(const StudyDescription& study) {
    test::TempDir dir("tree_study");
    StudyRunOptions o;
    o.out_dir = dir.path.string();
    o.progress = false;
    o.threads = 2;
    const StudyRunResult result = runStudy(study, o);
    EXPECT_TRUE(result.summarized);
    EXPECT_GT(result.accepted, 0) << "no candidate solved: the test would check nothing";
    return {test::readFile(dir.path / study_files::kCandidates), test::readFile(dir.path / study_files::kSummary)};
}

// Every record names its error `key` and not `other`, reads back and writes the same line.
void expectRecordsIn(const StudyDescription& study, const std::string& records, const std::string& key,
                     const std::string& other) {
    std::istringstream in(records);
    std::string line;
    int lines = 0;
    RecordReader reader(study);
    while (std::getline(in, line)) {
        ++lines;
        const CandidateRecord r = reader.readLine(line);
        if (r.accepted) {
            EXPECT_NE(line.find("\"" + key + "\":"), std::string::npos) << line;
        }
        EXPECT_EQ(line.find("\"" + other + "\""), std::string::npos) << line;
        EXPECT_EQ(recordJsonLine(study, r), line);
    }
    EXPECT_GT(lines, 0);
}

void expectSummaryIn(const std::string& summary, const std::string& unit, const std::string& other) {
    JsonDocument doc;
    doc.parse(summary);
    const JsonValue& root = doc.root();
    EXPECT_EQ(root.at("units").at("error").asString(), unit);
    const JsonValue& run = root.at("runs").asArray()[0];
    EXPECT_NE(run.find("error_" + unit), nullptr);
    EXPECT_EQ(run.find("error_" + other), nullptr);
    EXPECT_NE(run.find("error_range_" + unit), nullptr);
    for (const JsonValue& c : run.at("comparisons").asArray()) EXPECT_NE(c.find("mean_diff_" + unit), nullptr);
}

// A small study of the shipped model `base`, its records and summary checked for the error
// in `unit` (and not in `other`).
StudyFiles checkedTreeStudy(const std::string& base, int candidates, const std::string& unit,
                            const std::string& other) {
    const StudyDescription study = test::readStudyAsShipped(oneRunStudy(base, candidates), "tree_" + unit);
    EXPECT_FALSE(fitsTwoBodyPath(study.base));
    const StudyFiles out = runSmallStudy(study);
    expectRecordsIn(study, out.records, "error_" + unit, "error_" + other);
    expectSummaryIn(out.summary, unit, other);
    return out;
}

TEST(TreeStudy, AForceSweepsErrorIsInMillimetres) {
    const StudyFiles out = checkedTreeStudy("knee_lachman.xml", 6, "mm", "deg");
    EXPECT_NE(out.summary.find("\"displacement_mm\":"), std::string::npos);
    EXPECT_NE(out.summary.find("\"force_N\":"), std::string::npos);
    // The sMCL's via point is perturbed and recorded.
    EXPECT_NE(out.records.find("\"via_mm\":"), std::string::npos);
}

TEST(TreeStudy, AMomentSweepsErrorIsInDegreesAndItsRestInEveryJointsCoordinates) {
    const StudyFiles out = checkedTreeStudy("ankle_subtalar.xml", 4, "deg", "mm");
    EXPECT_NE(out.records.find("\"talocrural.theta_deg\":"), std::string::npos);
    EXPECT_NE(out.records.find("\"subtalar.theta_deg\":"), std::string::npos);
}

TEST(TreeStudy, TheErrorRangeIsTheErrorsRangeOverTheZones) {
    const StudyDescription study =
        readStudyFile(std::string(ANKLE_SOURCE_DIR) + "/tests/data/study_subtalar_zones.xml");
    ASSERT_FALSE(fitsTwoBodyPath(study.base));
    CandidateEvaluator evaluator(study);
    int accepted = 0, wide = 0;
    for (int run = 0; run < 2; ++run)
        for (int j = 0; j < 4; ++j) {
            const CandidateRecord r = evaluator.evaluate(run, j);
            if (!r.accepted) continue;
            ++accepted;
            const VariantResult& a = r.approach(0);
            ASSERT_EQ(a.error_range.size(), 2u);
            EXPECT_LE(a.error_range[0], a.error) << run << ", " << j;
            EXPECT_GE(a.error_range[1], a.error) << run << ", " << j;
            // A rest that may lie anywhere in a zone moves the error: the range has width.
            if (a.zone.wide() || r.reference().zone.wide()) {
                EXPECT_GT(a.error_range[1] - a.error_range[0], 1e-3) << run << ", " << j;
                ++wide;
            } else {
                EXPECT_NEAR(a.error_range[0], a.error_range[1], 1e-12);
            }
        }
    EXPECT_GT(accepted, 0);
    EXPECT_GT(wide, 0) << "no variant with a zone: the test would check nothing";
}

// planar_ankle.xml with a third body welded to the talus: the general statics' model.
std::string weldedAnkle(const std::string& planar) {
    std::string s = planar;
    const auto replace = [&](const std::string& from, const std::string& to) {
        const size_t at = s.find(from);
        if (at == std::string::npos) throw std::runtime_error("planar_ankle.xml has no '" + from + "'");
        s.replace(at, from.size(), to);
    };
    replace("<body name=\"talus_calcaneus\"/>", "<body name=\"talus_calcaneus\"/><body name=\"marker\"/>");
    replace("child=\"talus_calcaneus\"/>",
            "child=\"talus_calcaneus\"/><joint type=\"weld\" parent=\"talus_calcaneus\" child=\"marker\"/>");
    replace("<load ", "<load body=\"talus_calcaneus\" ");
    return s;
}

TEST(TreeStudy, AWeldedThirdBodyGivesTheTwoBodyStudysErrors) {
    const std::string xml = oneRunStudy("planar_ankle.xml", 8);
    const StudyDescription two = test::readStudyAsShipped(xml, "weld_two");
    const std::string path = std::string(ANKLE_SOURCE_DIR) + "/xml/weld_three.xml";
    const StudyDescription three = readStudyString(xml, path, [](const std::string& resolved) {
        return ModelText{weldedAnkle(test::readFile(resolved)), resolved};
    });
    ASSERT_TRUE(fitsTwoBodyPath(two.base));
    ASSERT_FALSE(fitsTwoBodyPath(three.base));
    CandidateEvaluator on_two(two), on_three(three);
    int compared = 0;
    for (int j = 0; j < 8; ++j) {
        const CandidateRecord a = on_two.evaluate(0, j), b = on_three.evaluate(0, j);
        // The candidates are the same draws: the third body adds no element to perturb.
        EXPECT_EQ(a.reference().slack_mm, b.reference().slack_mm);
        if (!a.accepted || !b.accepted) continue;  // a path's solver may fail where the other's does not
        ++compared;
        ASSERT_EQ(a.errors().size(), b.errors().size());
        for (size_t k = 0; k < a.errors().size(); ++k) EXPECT_NEAR(a.errors()[k], b.errors()[k], 1e-8) << j;
        for (size_t i = 0; i < a.rest_length_mm.size(); ++i)
            EXPECT_NEAR(a.rest_length_mm[i], b.rest_length_mm[i], 1e-9) << j;
    }
    EXPECT_GE(compared, 6);
}

TEST(TreeStudy, AWeldedThirdBodyGivesTheTwoBodyStudysErrorRanges) {
    // The tree's response range over each zone is the two-body path's flexion range, so the
    // error's range over the zones is the same, where a variant's rest lies in a zone.
    const std::string xml = oneRunStudy("planar_ankle.xml", 60);
    const StudyDescription two = test::readStudyAsShipped(xml, "weld_two");
    const std::string path = std::string(ANKLE_SOURCE_DIR) + "/xml/weld_three.xml";
    const StudyDescription three = readStudyString(xml, path, [](const std::string& resolved) {
        return ModelText{weldedAnkle(test::readFile(resolved)), resolved};
    });
    CandidateEvaluator on_two(two), on_three(three);
    int wide = 0;
    for (int j = 0; j < 60 && wide < 2; ++j) {
        const CandidateRecord a = on_two.evaluate(0, j), b = on_three.evaluate(0, j);
        if (!a.accepted || !b.accepted) continue;
        for (size_t k = 0; k < a.errors().size(); ++k) {
            const std::vector<double>& ra = a.approach(k).error_range;
            const std::vector<double>& rb = b.approach(k).error_range;
            EXPECT_NEAR(ra.at(0), rb.at(0), 1e-6) << j << ", " << k;
            EXPECT_NEAR(ra.at(1), rb.at(1), 1e-6) << j << ", " << k;
            wide += ra[1] - ra[0] > 1e-3;
        }
    }
    EXPECT_GT(wide, 0) << "no rest in a zone: the test would check nothing";
}

}  // namespace
}  // namespace ankle
