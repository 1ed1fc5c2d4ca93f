// Prestrain held at the rest in the study: the rest_strain approach kind,
// solved by the study, and <reference_prestrain>, which draws each candidate's target rest
// strains in place of Eq. (2); the strains at each solved rest are the targets; a candidate
// is a pure function of (seed, run, index); the base model's own rest strains are solved.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "app/common/json_reader.h"
#include "app/study/base_response.h"
#include "app/study/candidate_evaluator.h"
#include "app/study/candidate_generator.h"
#include "app/study/candidate_record_json.h"
#include "app/study/variant_sweep.h"
#include "description/approach_kinds.h"
#include "model/joint_forces.h"
#include "model/rest_strain.h"
#include "xml/study_reader.h"

namespace ankle {
namespace {

const std::string kSource = ANKLE_SOURCE_DIR;

StudyDescription study(const std::string& file) { return readStudyFile(kSource + "/xml/" + file); }

// A planar rest as the records hold it: θ about z, x, y.
Pose planarPose(double theta_deg, double x_mm, double y_mm) {
    Pose p;
    p.R = Eigen::AngleAxisd(theta_deg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    p.p_mm = {x_mm, y_mm, 0};
    return p;
}

// Each ligament's strain with the given slack lengths at the given pose of the record's model.
std::vector<double> strainsAt(const ModelDescription& model, const std::vector<double>& slack_mm, const Pose& pose) {
    const JointForces forces(model);
    std::vector<double> out;
    for (int i = 0; i < forces.ligamentCount(); ++i)
        out.push_back(forces.ligament(i).distance(pose) / slack_mm.at(i) - 1);
    return out;
}

TEST(RestStrainApproachInTheStudy, StrainsAtEachApproachRestAreItsTargets) {
    const StudyDescription s = study("study_rest_strain.xml");
    EXPECT_EQ(
        approachVariantNames(s.approaches),
        (std::vector<std::string>{"strain-free", "2% shortening", "2% at the rest", "Table 2 strains at the rest"}));
    const std::vector<std::vector<double>> targets = {std::vector<double>(6, 0.02),
                                                      {0.008, 0.012, 0.010, 0.015, 0.013, 0.016}};  // file order
    CandidateEvaluator evaluator(s);
    int checked = 0;
    for (int j = 0; j < 4; ++j) {
        const CandidateRecord r = evaluator.evaluate(0, j);
        ASSERT_TRUE(r.accepted) << r.reject_reason << ": " << r.reject_detail;
        for (int k = 0; k < 2; ++k) {
            const std::vector<double>& rest = r.approach(2 + k).rest;
            ASSERT_EQ(rest.size(), 3u);
            const std::vector<double> strain =
                strainsAt(r.model, r.approach(2 + k).slack_mm, planarPose(rest[0], rest[1], rest[2]));
            for (size_t i = 0; i < strain.size(); ++i) EXPECT_NEAR(strain[i], targets[k][i], 1e-9) << j << " " << k;
            ++checked;
        }
        // Not the strains reference_strain would give: the rest moved.
        EXPECT_GT(std::abs(r.approach(2).rest.at(0) - r.reference().rest.at(0)), 1e-3);
    }
    EXPECT_EQ(checked, 8);
}

TEST(RestStrainApproachInTheStudy, ARestFarOffTheReferencePoseIsFound) {
    // Run 3 (±1.5 mm), candidate 0: the 2 % held at the rest holds 50° off the reference
    // pose, where Newton from the reference pose stalls; the search finds it.
    const StudyDescription s = study("study_rest_strain.xml");
    CandidateEvaluator evaluator(s);
    const CandidateRecord r = evaluator.evaluate(1, 0);
    ASSERT_TRUE(r.accepted) << r.reject_reason << ": " << r.reject_detail;
    const std::vector<double>& rest = r.approach(2).rest;
    ASSERT_EQ(rest.size(), 3u);
    EXPECT_GT(std::abs(rest[0]), 10.0);
    EXPECT_LT(std::abs(rest[0]), 90.0);
    const std::vector<double> strain =
        strainsAt(r.model, r.approach(2).slack_mm, planarPose(rest[0], rest[1], rest[2]));
    for (double e : strain) EXPECT_NEAR(e, 0.02, 1e-9);
}

TEST(RestStrainApproachInTheStudy, ARestThatNoContactForceHoldsRejectsTheCandidateSayingWhy) {
    // Run 3 (±1.5 mm), candidate 270: no rest within reach holds the 2 % at the rest.
    const StudyDescription s = study("study_rest_strain.xml");
    CandidateEvaluator evaluator(s);
    const CandidateRecord r = evaluator.evaluate(1, 270);
    EXPECT_FALSE(r.accepted);
    EXPECT_EQ(r.failed_variant, "2% at the rest");
    EXPECT_EQ(r.reject_reason, "ligaments_unbalanced");
    EXPECT_EQ(r.reject_detail.rfind("rest strains: the ligaments cannot be balanced", 0), 0u) << r.reject_detail;
    // The failed approach is recorded with the slack lengths the solve stopped at.
    ASSERT_EQ(r.approachCount(), 3u);
    EXPECT_EQ(r.approach(2).slack_mm.size(), 6u);
    EXPECT_TRUE(r.approach(2).curve.response.empty());
    EXPECT_FALSE(r.approach(2).solved);
}

TEST(ReferencePrestrain, StrainsAtEachCandidatesRestAreTheDrawnTargets) {
    const StudyDescription s = study("study_rest_strain_reference.xml");
    ASSERT_TRUE(s.reference_prestrain.rest_strain);
    CandidateEvaluator evaluator(s);
    int accepted = 0;
    for (int run = 0; run < 2; ++run)
        for (int j = 0; j < 6; ++j) {
            const CandidateRecord r = evaluator.evaluate(run, j);
            ASSERT_EQ(r.rest_strain_target.size(), 6u);
            for (double t : r.rest_strain_target) {
                EXPECT_GE(t, 0.0);
                EXPECT_LT(t, 0.04);
            }
            if (!r.accepted) {
                EXPECT_TRUE(r.reject_reason == "ligaments_unbalanced" || r.reject_reason == "contacts_would_pull" ||
                            r.reject_reason == "no_convergence" || r.failed_variant != "reference")
                    << r.reject_reason;
                continue;
            }
            ++accepted;
            for (size_t i = 0; i < 6; ++i) EXPECT_NEAR(r.prestrain[i], r.rest_strain_target[i], 1e-9) << run << j;
            const std::vector<double>& rest = r.reference().rest;
            ASSERT_EQ(rest.size(), 3u);
            const std::vector<double> strain =
                strainsAt(r.model, r.reference().slack_mm, planarPose(rest[0], rest[1], rest[2]));
            for (size_t i = 0; i < 6; ++i) EXPECT_NEAR(strain[i], r.rest_strain_target[i], 1e-9) << run << j;
        }
    EXPECT_GE(accepted, 8);
}

TEST(ReferencePrestrain, TargetsAreDrawnWhereEq2sNumbersAre) {
    StudyDescription with = study("study_rest_strain_reference.xml");
    StudyDescription without = with;
    without.reference_prestrain = ReferencePrestrain{};
    for (int j = 0; j < 5; ++j) {
        const GeneratedCandidate a = generateCandidate(with, 1, j);
        const GeneratedCandidate b = generateCandidate(without, 1, j);
        EXPECT_TRUE(b.rest_strain_target.empty());
        const double m = with.runs[1].m;
        for (size_t i = 0; i < a.rest_strain_target.size(); ++i) {
            // The same uniform u: Eq. (2)'s factor is (100 + m/2 − u m)/100.
            const double u = (100 + m / 2 - 100 * b.slack_mm[i] / b.rest_length_mm[i]) / m;
            EXPECT_NEAR(a.rest_strain_target[i], 0.04 * u, 1e-12);
            EXPECT_NEAR(a.slack_mm[i], a.rest_length_mm[i] / (1 + a.rest_strain_target[i]), 1e-12);
        }
        // Every other draw is the same.
        for (size_t i = 0; i < a.model.ligaments.size(); ++i) {
            EXPECT_EQ(a.model.ligaments[i].origin.point_mm, b.model.ligaments[i].origin.point_mm);
            EXPECT_EQ(a.model.ligaments[i].parameters.at("A"), b.model.ligaments[i].parameters.at("A"));
        }
    }
}

TEST(ReferencePrestrain, ACandidateIsAPureFunctionOfSeedRunAndIndexAndItsRecordReadsBack) {
    const StudyDescription s = study("study_rest_strain_reference.xml");
    CandidateEvaluator first(s), second(s);
    const std::string a = recordJsonLine(s, first.evaluate(0, 3));
    second.evaluate(1, 5);  // another candidate first: nothing carries over
    second.evaluate(0, 1);
    EXPECT_EQ(recordJsonLine(s, second.evaluate(0, 3)), a);
    EXPECT_NE(a.find("\"rest_strain_target\":"), std::string::npos);
    const CandidateRecord back = recordFromJsonLine(s, a);
    EXPECT_EQ(recordJsonLine(s, back), a);
    EXPECT_EQ(back.rest_strain_target.size(), 6u);
}

TEST(ReferencePrestrain, WithoutItTheRecordsHaveNoTargets) {
    const StudyDescription s = readDefaultStudy();
    CandidateEvaluator e(s);
    const CandidateRecord r = e.evaluate(0, 0);
    EXPECT_TRUE(r.rest_strain_target.empty());
    EXPECT_EQ(recordJsonLine(s, r).find("rest_strain_target"), std::string::npos);
}

TEST(BaseModelResponse, RestStrainsOfTheBaseModelAreSolved) {
    StudyDescription s = readDefaultStudy();
    for (Ligament& l : s.base.ligaments) {
        l.slack_kind = SlackKind::RestStrain;
        l.slack_value = 0.02;
    }
    const Curve base = baseModelResponse(s);
    ASSERT_EQ(base.response.size(), static_cast<size_t>(s.base.load.steps));
    // The same as the model with the solved slack lengths, from the solved rest.
    AnkleSystem system(s.base);
    const RestStrainSolution rs = solveRestStrains(system, s.base);
    ASSERT_TRUE(rs.solved);
    const Curve solved = solveVariant(system, s.base, rs.rest).curve;
    EXPECT_EQ(base.response, solved.response);
    // And not the curve of the start value, l_ref / 1.02, which is what was used before.
    AnkleSystem start(s.base);
    const Curve unsolved = solveVariant(start, s.base).curve;
    ASSERT_EQ(unsolved.response.size(), base.response.size());
    double differ = 0;
    for (size_t k = 0; k < base.response.size(); ++k)
        differ = std::max(differ, std::abs(unsolved.response[k] - base.response[k]));
    EXPECT_GT(differ, 1e-3);
}

}  // namespace
}  // namespace ankle
