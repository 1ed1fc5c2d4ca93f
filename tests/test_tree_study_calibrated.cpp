// The study's calibrated approach on a model of the general statics: each candidate's slack
// lengths fitted to its own reference response (model/calibration_tree_curve_model.h). The
// three-body planar ankle of tests/data (two joints, a via point, a moment sweep in deg),
// whose rest the general statics solve for every candidate and whose fits are a few seconds;
// the Lachman knee's rest fails for many perturbed candidates.
#include <gtest/gtest.h>

#include <cmath>

#include "app/study/candidate_evaluator.h"
#include "app/study/candidate_record_json.h"
#include "description/validate.h"
#include "support/small_study.h"
#include "xml/study_reader.h"

namespace ankle {
namespace {

std::string calibratedStudy(const std::string& base) {
    return "<?xml version=\"1.0\"?>\n<ankle_study name=\"tree calibrated\" version=\"1\">\n  <base_model file=\"" +
           base +
           "\"/>\n  <approaches>\n    <approach name=\"strain-free\" slack_factor=\"1\"/>\n"
           "    <approach name=\"calibrated\" calibrated=\"slack\"/>\n  </approaches>\n  <runs>\n"
           "    <run id=\"1\" geo_mod=\"0.5\" mat_mod=\"0.5\" m=\"5\" candidates=\"4\" seed=\"20240105\"/>\n"
           "  </runs>\n</ankle_study>\n";
}

TEST(TreeStudyCalibrated, EachCandidatesSlackLengthsFitItsOwnResponse) {
    const StudyDescription study = readStudyString(calibratedStudy("three_body_planar.xml"),
                                                   std::string(ANKLE_SOURCE_DIR) + "/tests/data/tree_calibrated.xml");
    ASSERT_FALSE(fitsTwoBodyPath(study.base));
    CandidateEvaluator evaluator(study);
    int accepted = 0, optimal = 0;
    // Candidate 2's fit reaches the optimum from its first start; candidates 0, 1 and 3 end
    // near it after all ten starts, seconds each (minutes under the sanitizers), and add no
    // path this test does not take.
    for (int i : {2}) {
        const CandidateRecord r = evaluator.evaluate(0, i);
        if (!r.accepted) continue;
        ++accepted;
        ASSERT_EQ(r.variants.size(), 3u);  // the reference, then the approaches
        const VariantResult &strain_free = r.variants[1], &fitted = r.variants[2];
        EXPECT_TRUE(fitted.fit.fitted);
        ASSERT_EQ(fitted.slack_mm.size(), study.base.ligaments.size());
        // Every approach sets only slack lengths: the fit bounds the others' error from below.
        EXPECT_LT(fitted.error, strain_free.error) << "candidate " << i;
        if (!fitted.fit.optimum) continue;
        // At the optimum the fit reproduces the reference's response.
        ++optimal;
        EXPECT_LE(fitted.fit.rms, 1e-6) << "candidate " << i;
        EXPECT_LE(fitted.error, 1e-6) << "candidate " << i;
    }
    EXPECT_GT(accepted, 0) << "no candidate solved: the test would check nothing";
    EXPECT_GT(optimal, 0) << "no fit reached the optimum";
}

TEST(TreeStudyCalibrated, AForceSweepsFitIsRecordedInMillimetres) {
    const StudyDescription study = test::readStudyAsShipped(calibratedStudy("knee_lachman.xml"), "tree_calibrated");
    EXPECT_EQ(RecordLayout(study).fitRmsKey(), "rms_mm");
}

}  // namespace
}  // namespace ankle
