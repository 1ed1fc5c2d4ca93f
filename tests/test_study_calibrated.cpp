// The calibrated approach in the study: each candidate's slack lengths
// fitted to its own reference curve, from the nominal model's and, where that stops in a
// local minimum, from further starts; its error bounds the other approaches' from below and
// the record says how the fit ended; Table 3 shows it and the report draws the slack-length
// recovery.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/report/study_report.h"
#include "app/study/base_response.h"
#include "app/study/calibrated_fit.h"
#include "app/study/candidate_evaluator.h"
#include "app/study/candidate_record_json.h"
#include "app/study/study_runner.h"
#include "description/approach_kinds.h"
#include "xml/study_reader.h"

namespace ankle {
namespace {

namespace fs = std::filesystem;

StudyDescription calibratedStudy() {
    return readStudyFile(std::string(ANKLE_SOURCE_DIR) + "/xml/study_calibrated.xml");
}

TEST(CalibratedApproachInTheStudy, NoOtherApproachComesCloserThanTheFit) {
    const StudyDescription s = calibratedStudy();
    const std::vector<std::string> names = approachVariantNames(s.approaches);
    ASSERT_EQ(names.back(), "calibrated");
    const size_t k = names.size() - 1;
    const std::vector<double> start = baseSlackLengths_mm(s);
    ASSERT_EQ(start.size(), 6u);
    CandidateEvaluator evaluator(s);
    for (int j = 0; j < 2; ++j) {
        const CandidateRecord r = evaluator.evaluate(0, j);
        ASSERT_TRUE(r.accepted) << r.reject_reason << ": " << r.reject_detail;
        for (size_t a = 0; a < k; ++a)
            EXPECT_LE(r.approach(k).error, r.approach(a).error + 1e-9) << j << " " << names[a];
        // The fit reproduces the curve the candidate's own slack lengths give.
        EXPECT_LT(r.approach(k).error, 1e-3) << j;
        // It moved from the nominal slack lengths, towards the candidate's own.
        double moved = 0, to_true_before = 0, to_true_after = 0;
        for (size_t i = 0; i < 6; ++i) {
            const double fitted = r.approach(k).slack_mm.at(i), truth = r.reference().slack_mm.at(i);
            moved += std::abs(fitted - start[i]);
            to_true_before += std::abs(start[i] - truth);
            to_true_after += std::abs(fitted - truth);
        }
        EXPECT_GT(moved, 1e-3);
        EXPECT_LT(to_true_after, to_true_before);
    }
}

// Run 3, candidate 6: from the base model's slack lengths the fit stops at 2.4 deg of error
// where strain-free has 1.5 deg; the candidate's own slack lengths fit its curve exactly.
TEST(CalibratedApproachInTheStudy, FurtherStartsReachTheOptimumTheFirstStartMisses) {
    const StudyDescription s = calibratedStudy();
    const std::vector<std::string> names = approachVariantNames(s.approaches);
    ASSERT_EQ(names.back(), "calibrated");
    const size_t k = names.size() - 1;
    CandidateEvaluator evaluator(s);
    const CandidateRecord r = evaluator.evaluate(1, 6);
    ASSERT_TRUE(r.accepted) << r.reject_reason << ": " << r.reject_detail;
    ASSERT_EQ(r.approachCount(), names.size());
    for (size_t a = 0; a < k; ++a) EXPECT_LE(r.approach(k).error, r.approach(a).error) << names[a];
    EXPECT_LT(r.approach(k).error, kCalibratedOptimum_deg);
    for (size_t a = 0; a < k; ++a) EXPECT_FALSE(r.approach(a).fit.fitted) << names[a];
    const CalibratedFitOutcome& fit = r.approach(k).fit;
    EXPECT_TRUE(fit.fitted);
    EXPECT_TRUE(fit.optimum);
    EXPECT_GE(fit.starts, 2);  // the first start alone does not reach it
    EXPECT_LE(fit.rms, kCalibratedOptimum_deg);
    const std::vector<double>& truth = r.reference().slack_mm;
    for (size_t i = 0; i < truth.size(); ++i) EXPECT_NEAR(r.approach(k).slack_mm[i], truth[i], 1e-3) << i;
}

TEST(CalibratedApproachInTheStudy, TheRecordSaysHowTheFitEnded) {
    const StudyDescription s = calibratedStudy();
    CandidateEvaluator evaluator(s);
    CandidateRecord r = evaluator.evaluate(0, 0);
    ASSERT_TRUE(r.accepted);
    r.variants.back().fit = {true, 0.25, 11, false};  // as a fit that ends above the optimum
    for (RecordDetail detail : {RecordDetail::Compact, RecordDetail::Full}) {
        const std::string line = recordJsonLine(s, r, detail);
        EXPECT_NE(line.find(R"("fit":{"rms_deg":0.25,"starts":11,"optimum":false})"), std::string::npos) << line;
        const CandidateRecord back = recordFromJsonLine(s, line);
        ASSERT_EQ(back.variants.size(), r.variants.size());
        for (size_t a = 0; a + 1 < back.variants.size(); ++a) EXPECT_FALSE(back.variants[a].fit.fitted);
        const CalibratedFitOutcome& f = back.variants.back().fit;
        EXPECT_TRUE(f.fitted);
        EXPECT_EQ(f.rms, 0.25);
        EXPECT_EQ(f.starts, 11);
        EXPECT_FALSE(f.optimum);
    }
}

TEST(CalibratedApproachInTheStudy, Table3ShowsItAndTheReportDrawsTheRecovery) {
    const StudyDescription s = calibratedStudy();
    const fs::path dir = fs::temp_directory_path() / ("ankle_calibrated_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    StudyRunOptions o;
    o.out_dir = dir.string();
    o.models = 1;
    o.threads = 2;
    o.progress = false;
    o.report = writeStudyReport;
    ASSERT_TRUE(runStudy(s, o).summarized);
    std::ifstream in(dir / "report.md");
    std::stringstream md;
    md << in.rdbuf();
    const std::string report = md.str();
    const std::string table3 = report.substr(report.find("## Table 3"));
    EXPECT_NE(table3.find("| calibrated [deg] |"), std::string::npos);
    if (report.find("Figures were skipped") == std::string::npos) {  // gnuplot is there
        EXPECT_NE(report.find("### Slack lengths recovered by calibration: calibrated"), std::string::npos);
        EXPECT_NE(report.find("](figures/slack_recovery."), std::string::npos);
        EXPECT_TRUE(fs::exists(dir / "figures/slack_recovery.png") || fs::exists(dir / "figures/slack_recovery.svg"));
    }
    fs::remove_all(dir);
}

}  // namespace
}  // namespace ankle
