// A candidate's record, one list of variants, reads back from its line: every approach
// kind's variant, solved or failed, at either detail; and the error's keys carry the
// response's unit.
#include <gtest/gtest.h>

#include "app/study/candidate_evaluator.h"
#include "app/study/candidate_record_json.h"
#include "xml/study_reader.h"

namespace ankle {
namespace {

// One approach of every kind.
const std::string kEveryKindXml = R"XML(<?xml version="1.0"?>
<ankle_study name="every kind" version="1">
  <base_model file="planar_ankle.xml"/>
  <approaches>
    <approach name="strain-free" slack_factor="1"/>
    <approach name="Table 2 strains" reference_strain="0.02">
      <strain ligament="CF" value="0.013"/>
    </approach>
    <approach name="random" random="eq2" count="1"/>
    <approach name="2% at the rest" rest_strain="0.02"/>
    <approach name="calibrated" calibrated="slack"/>
  </approaches>
  <runs>
    <run id="1" geo_mod="0.5" mat_mod="0.5" m="5" candidates="4" seed="20240105"/>
  </runs>
</ankle_study>
)XML";

StudyDescription everyKindStudy() {
    return readStudyString(kEveryKindXml, std::string(ANKLE_SOURCE_DIR) + "/xml/every_kind.xml");
}

void expectSameStats(const SolverStats& a, const SolverStats& b) {
    EXPECT_EQ(a.solves, b.solves);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.newton, b.newton);
    EXPECT_EQ(a.assembler, b.assembler);
    EXPECT_EQ(a.ipopt, b.ipopt);
    EXPECT_EQ(a.max_subdivisions, b.max_subdivisions);
    EXPECT_EQ(a.max_residual, b.max_residual);
}

// What a full record keeps of a variant: all of it.
void expectSameVariant(const VariantResult& back, const VariantResult& v) {
    EXPECT_EQ(back.curve.response, v.curve.response);
    EXPECT_EQ(back.slack_mm, v.slack_mm);
    EXPECT_EQ(back.rest, v.rest);
    EXPECT_EQ(back.zone.lo, v.zone.lo);
    EXPECT_EQ(back.zone.hi, v.zone.hi);
    EXPECT_EQ(back.solved, v.solved);
    if (v.solved) {
        EXPECT_EQ(back.error, v.error);
    }
    EXPECT_EQ(back.error_range, v.error_range);
    expectSameStats(back.stats, v.stats);
}

// What a compact record keeps of an approach's variant: its error, its zone where it is
// wide, and the slack lengths its kind solves for.
void expectCompactApproach(const VariantResult& back, const VariantResult& v, bool solves_slack) {
    EXPECT_TRUE(back.curve.response.empty());
    EXPECT_TRUE(back.rest.empty());
    EXPECT_EQ(back.slack_mm, solves_slack ? v.slack_mm : std::vector<double>{});
    EXPECT_EQ(back.zone.wide(), v.zone.wide());
    if (v.zone.wide()) {
        EXPECT_EQ(back.zone.lo, v.zone.lo);
    }
    EXPECT_EQ(back.solved, v.solved);
    if (v.solved) {
        EXPECT_EQ(back.error, v.error);
    }
    EXPECT_EQ(back.error_range, v.error_range);
    expectSameStats(back.stats, SolverStats{});
}

void reject(CandidateRecord& r, const std::string& reason, const std::string& variant, const std::string& detail) {
    r.accepted = false;
    r.reject_reason = reason;
    r.failed_variant = variant;
    r.reject_detail = detail;
}

void expectReadsBack(const RecordLayout& layout, const CandidateRecord& r) {
    for (RecordDetail detail : {RecordDetail::Compact, RecordDetail::Full}) {
        SCOPED_TRACE(recordDetailName(detail));
        const std::string line = recordJsonLine(layout, r, detail);
        RecordReader reader(layout);
        const CandidateRecord back = reader.readLine(line);
        EXPECT_EQ(recordJsonLine(layout, back, detail), line);
        EXPECT_EQ(back.accepted, r.accepted);
        EXPECT_EQ(back.failed_variant, r.failed_variant);
        EXPECT_EQ(back.prestrain, r.prestrain);
        EXPECT_EQ(back.rest_length_mm, r.rest_length_mm);
        EXPECT_EQ(back.solves, r.solves);
        ASSERT_EQ(back.variants.size(), r.variants.size());
        EXPECT_EQ(back.errors(), r.errors());
        const VariantResult& ref = back.reference();
        EXPECT_EQ(ref.curve.response, r.reference().curve.response);
        EXPECT_EQ(ref.slack_mm, r.reference().slack_mm);
        EXPECT_EQ(ref.rest, r.reference().rest);
        EXPECT_EQ(ref.solved, r.reference().solved);
        if (detail == RecordDetail::Full) {
            expectSameVariant(ref, r.reference());
            for (size_t k = 0; k < r.approachCount(); ++k) expectSameVariant(back.approach(k), r.approach(k));
        } else {
            EXPECT_EQ(ref.zone.wide(), r.reference().zone.wide());
            for (size_t k = 0; k < r.approachCount(); ++k)
                expectCompactApproach(back.approach(k), r.approach(k), layout.solves_slack.at(k));
        }
    }
}

TEST(CandidateRecordJson, EveryApproachKindsVariantReadsBack) {
    const StudyDescription study = everyKindStudy();
    const RecordLayout layout(study);
    ASSERT_EQ(layout.approach_names.size(), 5u);
    EXPECT_EQ(layout.solves_slack, (std::vector<bool>{false, false, false, true, true}));
    CandidateEvaluator evaluator(study);
    int accepted = 0;
    for (int j = 0; j < 2; ++j) {
        SCOPED_TRACE(j);
        const CandidateRecord r = evaluator.evaluate(0, j);
        accepted += r.accepted;
        ASSERT_EQ(r.approachCount(), r.accepted ? 5u : r.approachCount());
        for (const VariantResult& v : r.variants) EXPECT_EQ(v.rest.size(), v.solved ? 3u : v.rest.size());
        expectReadsBack(layout, r);
    }
    EXPECT_GT(accepted, 0);
}

TEST(CandidateRecordJson, FailedVariantsReadBack) {
    const StudyDescription study = everyKindStudy();
    const RecordLayout layout(study);
    CandidateEvaluator evaluator(study);
    const CandidateRecord solved = evaluator.evaluate(0, 0);
    ASSERT_TRUE(solved.accepted) << solved.reject_reason;

    // An approach whose slack lengths did not solve: recorded with where they stopped.
    CandidateRecord at_slack = solved;
    at_slack.variants.resize(1 + 4);
    VariantResult& failed = at_slack.variants.back();
    failed = VariantResult{};
    failed.slack_mm = solved.approach(3).slack_mm;
    reject(at_slack, "ligaments_unbalanced", "2% at the rest", "rest strains: the ligaments cannot be balanced");
    expectReadsBack(layout, at_slack);

    // An approach whose sweep failed after its rest solved.
    CandidateRecord in_sweep = solved;
    in_sweep.variants.resize(1 + 2);
    VariantResult& stopped = in_sweep.variants.back();
    stopped.solved = false;
    stopped.curve = Curve{};
    stopped.error_range.clear();
    reject(in_sweep, "no_convergence", "random #0", "M = -4.8 N*m");
    expectReadsBack(layout, in_sweep);

    // The reference failed: no approach, no rest.
    CandidateRecord reference = solved;
    reference.variants.resize(1);
    reference.reference().solved = false;
    reference.reference().curve = Curve{};
    reference.reference().rest.clear();
    reference.prestrain.clear();
    reference.rest_length_mm.clear();
    reject(reference, "no_convergence", "reference", "rest location");
    expectReadsBack(layout, reference);

    // The geometry was invalid: nothing solved.
    CandidateRecord geometry;
    geometry.model = study.base;
    geometry.reference().slack_mm.assign(study.base.ligaments.size(), 30.0);
    geometry.reject_reason = "invalid_geometry";
    geometry.failed_variant = "geometry";
    geometry.reject_detail = "a radius";
    const std::string line = recordJsonLine(layout, geometry);
    EXPECT_NE(line.find("\"reference\":null"), std::string::npos) << line;
    expectReadsBack(layout, geometry);
}

TEST(CandidateRecordJson, TheErrorsKeysCarryTheResponsesUnit) {
    const StudyDescription study = everyKindStudy();
    CandidateEvaluator evaluator(study);
    const CandidateRecord r = evaluator.evaluate(0, 0);
    ASSERT_TRUE(r.accepted) << r.reject_reason;
    RecordLayout layout(study);
    EXPECT_EQ(layout.errorKey(), "error_deg");
    const std::string degrees = recordJsonLine(layout, r, RecordDetail::Full);
    for (const char* key : {"\"error_deg\":", "\"error_range_deg\":", "\"dtheta_deg\":"})
        EXPECT_NE(degrees.find(key), std::string::npos) << key;

    // A displacement response: the same record under millimetre keys, and back.
    layout.response = ResponseQuantity{"displacement", "mm"};
    EXPECT_EQ(layout.errorKey(), "error_mm");
    const std::string mm = recordJsonLine(layout, r, RecordDetail::Full);
    for (const char* key : {"\"error_mm\":", "\"error_range_mm\":", "\"displacement_mm\":"})
        EXPECT_NE(mm.find(key), std::string::npos) << key;
    for (const char* key : {"error_deg", "dtheta_deg"}) EXPECT_EQ(mm.find(key), std::string::npos) << key;
    expectReadsBack(layout, r);
    // A line in one unit is not a record in the other.
    EXPECT_THROW(RecordReader(layout).readLine(degrees), JsonError);
}

}  // namespace
}  // namespace ankle
