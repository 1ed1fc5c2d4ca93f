// The reference ankle with Blankevoort ligaments and reference strains
// (xml/planar_ankle_blankevoort.xml), and a model that mixes laws: both solve at every
// load step, and every ligament's force is its law, evaluated here again from the length
// the program reports and a slack length computed here from the file's points.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "model/ankle_system.h"
#include "model/load_sweep.h"
#include "support/replaced.h"
#include "xml/model_reader.h"

namespace ankle {
namespace {

std::string source(const std::string& relative) {
    std::ifstream in(std::string(ANKLE_SOURCE_DIR) + "/" + relative, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

using test::replaced;

// The laws written out again, from their definitions.
double blankevoortForce(double k, double et, double strain) {
    if (strain <= 0) return 0;
    return strain <= et ? k * strain * strain / (2 * et) : k * (strain - et / 2);
}
double exponentialForce(double A, double B, double strain) { return strain <= 0 ? 0 : A * (std::exp(B * strain) - 1); }

// The slack length from the file's own numbers: the planar joint measures l_ref in x–y.
double slackOf(const Ligament& l) {
    const double l_ref =
        std::hypot(l.insertion.point_mm.x() - l.origin.point_mm.x(), l.insertion.point_mm.y() - l.origin.point_mm.y());
    switch (l.slack_kind) {
        case SlackKind::ReferenceStrain: return l_ref / (1 + l.slack_value);
        case SlackKind::Length: return l.slack_value;
        case SlackKind::Factor: break;
        case SlackKind::RestStrain: ADD_FAILURE() << "these models set no rest strain"; break;
    }
    return l.slack_value * l_ref;
}

// Solves the sweep; checks every step's residual and every ligament's force.
void checkSolvesWithItsLaws(const ModelDescription& model, int* taut_blankevoort) {
    AnkleSystem system(model);
    const SweepResult sweep = solveSweep(system, model.load, model.solver);
    ASSERT_TRUE(sweep.complete());
    std::vector<Equilibrium> all = {sweep.rest};
    for (const SweepPoint& p : sweep.points) all.push_back(p.equilibrium);
    ASSERT_EQ(all.size(), static_cast<size_t>(model.load.steps + 1));
    for (const Equilibrium& e : all) {
        ASSERT_TRUE(e.solved);
        EXPECT_LT(e.residual, model.solver.tolerance);
        system.setPose(e.pose);
        const std::vector<ElementReport> reports = system.reports();
        for (size_t i = 0; i < model.ligaments.size(); ++i) {
            const Ligament& l = model.ligaments[i];
            const double strain = reports[i].length_mm / slackOf(l) - 1;
            const double expected =
                l.law == "blankevoort"
                    ? blankevoortForce(l.parameters.at("stiffness"), l.parameters.at("transition_strain"), strain)
                    : exponentialForce(l.parameters.at("A"), l.parameters.at("B"), strain);
            EXPECT_NEAR(reports[i].force_N, expected, 1e-9 * (1 + expected)) << l.name;
            EXPECT_NEAR(reports[i].strain, strain, 1e-12) << l.name;
            if (l.law == "blankevoort" && strain > 0) ++*taut_blankevoort;
        }
    }
}

TEST(BlankevoortModel, SolvesAtEveryStepWithTheLawsForces) {
    const ModelDescription model = readModelString(source("xml/planar_ankle_blankevoort.xml"), "blankevoort.xml");
    ASSERT_EQ(model.ligaments.size(), 6u);
    for (const Ligament& l : model.ligaments) {
        EXPECT_EQ(l.law, "blankevoort");
        EXPECT_EQ(l.slack_kind, SlackKind::ReferenceStrain);
    }
    int taut = 0;
    checkSolvesWithItsLaws(model, &taut);
    EXPECT_GT(taut, 0);  // the check saw the law at work, not only slack ligaments
}

TEST(BlankevoortModel, LawsMayBeMixedInOneModel) {
    // The reference ankle with its lateral ligaments made Blankevoort ones, one of them
    // slackened by a negative reference strain, one with a slack length in mm.
    std::string xml = source("xml/planar_ankle.xml");
    xml = replaced(xml, "<ligament name=\"ATF\" A=\"10\" B=\"40\" slack_factor=\"1\">",
                   "<ligament name=\"ATF\" law=\"blankevoort\" stiffness=\"4409\" reference_strain=\"0.03\">");
    xml = replaced(xml, "<ligament name=\"CF\" A=\"13\" B=\"40\" slack_factor=\"1\">",
                   "<ligament name=\"CF\" law=\"blankevoort\" stiffness=\"5732\" transition_strain=\"0.04\" "
                   "reference_strain=\"-0.01\">");
    xml = replaced(xml, "<ligament name=\"PTF\" A=\"10\" B=\"40\" slack_factor=\"1\">",
                   "<ligament name=\"PTF\" stiffness=\"4409\" law=\"blankevoort\" slack_length=\"21\">");
    const ModelDescription model = readModelString(xml, "mixed.xml");
    EXPECT_EQ(model.ligaments[0].law, "exponential");
    EXPECT_EQ(model.ligaments[3].law, "blankevoort");
    EXPECT_EQ(model.ligaments[3].parameters.at("transition_strain"), 0.06);  // the default
    EXPECT_EQ(model.ligaments[4].parameters.at("transition_strain"), 0.04);
    int taut = 0;
    checkSolvesWithItsLaws(model, &taut);
    EXPECT_GT(taut, 0);
}

}  // namespace
}  // namespace ankle
