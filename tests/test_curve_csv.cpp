// The measured-curve reader (app/curve_csv.h): what it reads (moments off the load steps,
// weights, a free joint's angles, quoted headers, a BOM, denormals) and every misread it
// refuses at its line (a decimal comma, ';' separators, a column twice, Δθ ≠ 0 at M = 0).
#include <gtest/gtest.h>

#include "app/curve_csv.h"
#include "description/input_error.h"
#include "support/reference_model.h"

namespace ankle {
namespace {

CalibrationData read(const std::string& text, const ModelDescription& model, bool free_offset = false) {
    CalibrationData data;
    CurveFileOptions o;
    o.free_offset = free_offset;
    readCurveString(text, "c.csv", model, o, data);
    return data;
}

// The refusal's line and message, or line −1 when the text is read.
std::pair<int, std::string> refusal(const std::string& text, const ModelDescription& model, bool free_offset = false) {
    try {
        read(text, model, free_offset);
    } catch (const InputError& e) {
        return {e.line(), e.message()};
    }
    return {-1, ""};
}

void expectRefused(const std::string& text, int line, const std::string& fragment, bool free_offset = false) {
    const auto [at, message] = refusal(text, test::referenceModel(), free_offset);
    EXPECT_EQ(at, line) << text;
    EXPECT_NE(message.find(fragment), std::string::npos) << message;
}

TEST(CurveCsv, ReadsMomentsOffTheLoadStepsAndSnapsThoseOnThem) {
    const CalibrationData d =
        read("moment_Nm,dtheta_deg\n0,0\n0.3,4.5\n1.0000004,9\n-2.15,-7\n", test::referenceModel());
    ASSERT_EQ(d.curves.size(), 1u);
    ASSERT_EQ(d.observations.size(), 4u);
    EXPECT_EQ(d.observations[1].moment_Nm, 0.3);
    EXPECT_EQ(d.observations[2].moment_Nm, 1.0);  // within 1e-6 N*m of a step: the step's value
    EXPECT_EQ(d.observations[3].line, 5);
    EXPECT_EQ(d.curves[0].weights, CurveWeights::None);
}

TEST(CurveCsv, StandardDeviationsAreWeights) {
    const CalibrationData d = read("moment_Nm,dtheta_deg,sd_deg\n1,9,0.5\n2,12,0.25\n", test::referenceModel());
    EXPECT_EQ(d.curves[0].weights, CurveWeights::StandardDeviation);
    EXPECT_DOUBLE_EQ(d.observations[0].weight, 4.0);
    EXPECT_DOUBLE_EQ(d.observations[1].weight, 16.0);
    expectRefused("moment_Nm,dtheta_deg,sd_deg\n1,9,-0.5\n", 2, "sd_deg must be > 0 (got -0.5)");
    expectRefused("moment_Nm,dtheta_deg,sd_deg,weight\n1,9,1,1\n", 1, "both sd_deg and weight");
}

TEST(CurveCsv, AFreeJointsAnglesAreReadAndAPlanarJointsIgnored) {
    const std::string text = "moment_Nm,dtheta_deg,inversion_deg,internal_rotation_deg\n1,9,0.5,-0.25\n";
    EXPECT_EQ(read(text, test::referenceModel("ankle_3d.xml")).observations.size(), 3u);
    EXPECT_EQ(read(text, test::referenceModel()).observations.size(), 1u);
    EXPECT_EQ(read("moment_Nm,inversion_deg\n1,2\n", test::referenceModel("ankle_3d.xml")).curves[0].angles,
              std::vector<CurveAngle>{CurveAngle::Inversion});
}

TEST(CurveCsv, ByteOrderMarkAndQuotedHeaderRead) {
    EXPECT_EQ(read("\xEF\xBB\xBFmoment_Nm,dtheta_deg\n1,9\n", test::referenceModel()).observations.size(), 1u);
    EXPECT_EQ(read("\"moment_Nm\",\"a, b_force_N\",dtheta_deg\n1,3,9\n", test::referenceModel()).observations.size(),
              1u);
}

TEST(CurveCsv, ADenormalIsAFiniteNumber) {
    const CalibrationData d = read("moment_Nm,dtheta_deg\n1,1e-310\n", test::referenceModel());
    EXPECT_EQ(d.observations[0].value, 1e-310);
    expectRefused("moment_Nm,dtheta_deg\n1,1e999\n", 2, "not a finite number");
    expectRefused("moment_Nm,dtheta_deg\n1,nan\n", 2, "not a finite number");
    expectRefused("moment_Nm,dtheta_deg\n1,inf\n", 2, "not a finite number");
    expectRefused("moment_Nm,dtheta_deg\n1,0x10\n", 2, "not a finite number");
}

TEST(CurveCsv, ADecimalCommaIsARowWithMoreFieldsThanTheHeader) {
    expectRefused("moment_Nm,dtheta_deg\n1,9\n-3,-13,5938\n", 3,
                  "the line has 3 fields, the header 2 (decimal commas?");
    expectRefused("moment_Nm,dtheta_deg\n1,9,\n", 2, "the line has 3 fields");
}

TEST(CurveCsv, SemicolonsNamed) {
    expectRefused("moment_Nm;dtheta_deg\n1;9\n", 1, "the file separates fields with ';'");
    expectRefused("moment_Nm\tdtheta_deg\n1\t9\n", 1, "the file separates fields with '\\t'");
}

TEST(CurveCsv, AColumnTwiceRefused) {
    expectRefused("moment_Nm,dtheta_deg,dtheta_deg\n1,9,10\n", 1,
                  "column 'dtheta_deg' is given twice (fields 2 and 3)");
}

TEST(CurveCsv, NonZeroDthetaAtTheRestNeedsAFreeOffset) {
    expectRefused("moment_Nm,dtheta_deg\n1,9\n0,0.4\n", 3, "dtheta_deg is 0.4 at M = 0");
    EXPECT_EQ(read("moment_Nm,dtheta_deg\n1,9\n0,0.4\n", test::referenceModel(), true).observations.size(), 2u);
}

TEST(CurveCsv, AFreeOffsetNeedsAPointNearTheZero) {
    expectRefused("moment_Nm,dtheta_deg\n2,9\n3,12\n", 0, "--free-offset: the curve has no point near M = 0", true);
    EXPECT_EQ(read("moment_Nm,dtheta_deg\n0.15,1\n3,12\n", test::referenceModel(), true).observations.size(), 2u);
}

TEST(CurveCsv, OutsideTheRangeAndTwiceRefused) {
    expectRefused("moment_Nm,dtheta_deg\n6,9\n", 2, "moment 6 N*m is outside the model's range [-5, 5] N*m");
    expectRefused("moment_Nm,dtheta_deg\n1,9\n1,9\n", 3, "moment 1 N*m is given twice (first at line 2)");
}

}  // namespace
}  // namespace ankle
