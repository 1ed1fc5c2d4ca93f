// Approaches declared in the study: the Table 1 study that declares the
// paper's five approaches gives the bytes of tests/data/table1_models2 (see its README), and
// so does the short <approaches random="3"/> form; the declared approaches reach the records, the
// summary and the report by name; bad declarations are refused at their line; and
// xml/README.md documents exactly the registered kinds.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "app/report/study_report.h"
#include "app/study/candidate_generator.h"
#include "app/study/study_runner.h"
#include "description/approach_kinds.h"
#include "description/input_error.h"
#include "support/replaced.h"
#include "support/temp_dir.h"
#include "xml/default_model.h"
#include "xml/default_study.h"
#include "xml/study_reader.h"

namespace ankle {
namespace {

using test::readFile;

namespace fs = std::filesystem;
const fs::path kSource = ANKLE_SOURCE_DIR;

using test::replaced;

StudyRunResult runInto(const StudyDescription& study, const fs::path& dir, int models, bool report,
                       RecordDetail records = RecordDetail::Compact) {
    StudyRunOptions o;
    o.records = records;
    o.out_dir = dir.string();
    o.models = models;
    o.threads = 2;
    o.progress = false;
    if (report) o.report = writeStudyReport;
    return runStudy(study, o);
}

const ModelTextLoader kEmbedded = [](const std::string&) { return ModelText{defaultModelXml(), defaultModelName()}; };

// --- The same bytes as the approaches written into the code gave ----------------------

const fs::path kBefore = kSource / "tests/data/table1_models2";  // see its README.md
// Its records are full ones (version 1 of the records, which --records full writes
// byte for byte); the summary is the same for either detail.

TEST(DeclaredApproaches, Table1GivesTheBytesOfBefore) {
    const StudyDescription study = readDefaultStudy();
    EXPECT_NE(study.study_xml.find("<approach name=\"random\" random=\"eq2\" count=\"3\"/>"), std::string::npos)
        << "the embedded study_table1.xml should declare its approaches";
    test::TempDir tmp{"ankle_approaches"};
    runInto(study, tmp.path, 2, false, RecordDetail::Full);
    EXPECT_TRUE(readFile(tmp.path / "candidates.jsonl") == readFile(kBefore / "candidates.jsonl"));
    EXPECT_TRUE(readFile(tmp.path / "summary.json") == readFile(kBefore / "summary.json"));
}

TEST(DeclaredApproaches, TheOldFormReadsAsThePapersFive) {
    const StudyDescription declared = readDefaultStudy();
    const std::string block = declared.study_xml.substr(
        declared.study_xml.find("  <approaches>"),
        declared.study_xml.find("</approaches>") + 14 - declared.study_xml.find("  <approaches>"));
    const std::string old_xml = replaced(declared.study_xml, block, "  <approaches random=\"3\"/>\n");
    const StudyDescription old = readStudyString(old_xml, "study_table1.xml (embedded)", kEmbedded);
    EXPECT_EQ(approachVariantNames(old.approaches), approachVariantNames(declared.approaches));
    EXPECT_EQ(approachVariantNames(old.approaches),
              (std::vector<std::string>{"strain-free", "2% shortening", "random #0", "random #1", "random #2"}));
    // No <approaches> at all means the same five.
    const StudyDescription none =
        readStudyString(replaced(declared.study_xml, block, ""), "study_table1.xml (embedded)", kEmbedded);
    const std::vector<double> l0 = {10, 20, 30, 40, 50, 60};
    EXPECT_EQ(approachSlackLengths(none, 2, 7, l0), approachSlackLengths(declared, 2, 7, l0));
    test::TempDir tmp{"ankle_approaches"};
    runInto(old, tmp.path, 2, false, RecordDetail::Full);
    EXPECT_TRUE(readFile(tmp.path / "candidates.jsonl") == readFile(kBefore / "candidates.jsonl"));
    EXPECT_TRUE(readFile(tmp.path / "summary.json") == readFile(kBefore / "summary.json"));
}

// --- The study with more approaches -----------------------------------------------

TEST(DeclaredApproaches, TheExtraApproachStudyRunsAndReportsEveryApproach) {
    const StudyDescription study = readStudyFile((kSource / "xml/study_approaches.xml").string());
    const std::vector<std::string> names = approachVariantNames(study.approaches);
    EXPECT_EQ(names, (std::vector<std::string>{"strain-free", "2% shortening", "3% shortening", "Table 2 strains",
                                               "random #0", "random #1", "random #2"}));
    test::TempDir tmp{"ankle_approaches"};
    const StudyRunResult r = runInto(study, tmp.path, 1, true);
    ASSERT_TRUE(r.summarized);
    const std::string summary = readFile(tmp.path / "summary.json");
    const std::string records = readFile(tmp.path / "candidates.jsonl");
    const std::string report = readFile(tmp.path / "report.md");
    const std::string table3 = report.substr(report.find("## Table 3"));
    for (const std::string& n : names) {
        EXPECT_NE(summary.find("\"" + n + "\": {"), std::string::npos) << n;  // error_deg, keyed by name
        EXPECT_NE(records.find("{\"name\":\"" + n + "\""), std::string::npos) << n;
        EXPECT_NE(table3.find("| " + n + " [deg] |"), std::string::npos) << n;
    }
    for (const ApproachDescription& a : study.approaches)
        EXPECT_NE(report.find(a.name + " (" + approachSummary(a) + ")"), std::string::npos) << a.name;
    EXPECT_NE(report.find("Table 2 strains (reference_strain = 0.02, ATF 0.015, ATT 0.008"), std::string::npos);
    EXPECT_NE(summary.find("\"random_approaches\": 3"), std::string::npos);
}

TEST(DeclaredApproaches, SlackLengthsFollowTheDeclarationsInOrder) {
    const StudyDescription study = readStudyFile((kSource / "xml/study_approaches.xml").string());
    const std::vector<double> l0 = {10, 20, 30, 40, 50, 60};
    const auto s = approachSlackLengths(study, 1, 3, l0);
    ASSERT_EQ(s.size(), 7u);
    EXPECT_EQ(s[0], l0);
    for (size_t i = 0; i < l0.size(); ++i) {
        EXPECT_EQ(s[1][i], 0.98 * l0[i]);
        EXPECT_EQ(s[2][i], 0.97 * l0[i]);
    }
    // "Table 2 strains": the ligaments in file order are ATT TC PTT ATF CF PTF.
    const std::vector<double> strain = {0.008, 0.012, 0.010, 0.015, 0.013, 0.016};
    for (size_t i = 0; i < l0.size(); ++i) EXPECT_EQ(s[3][i], l0[i] / (1 + strain[i])) << i;
    // The random approaches draw as the paper's three of the Table 1 study do.
    const StudyDescription table1 = readDefaultStudy();
    StudyDescription same_run = table1;
    same_run.runs = study.runs;
    const auto t = approachSlackLengths(same_run, 1, 3, l0);
    EXPECT_EQ(std::vector<std::vector<double>>(s.begin() + 4, s.end()),
              std::vector<std::vector<double>>(t.begin() + 2, t.end()));
}

TEST(DeclaredApproaches, AChangedApproachIsNotTheStudyOfItsText) {
    // Resume and merge rebuild the study from its text: the approaches must be those of it.
    StudyDescription study = readDefaultStudy();
    study.approaches[1].parameters.set("slack_factor", 0.97);
    test::TempDir tmp{"ankle_approaches"};
    EXPECT_THROW(runInto(study, tmp.path, 1, false), std::invalid_argument);
}

// --- Bad declarations -------------------------------------------------------------

// Line numbers below: line 1 is the declaration, <approaches> is line 4, its first child line 5.
std::string study(const std::string& approaches) {
    return "<?xml version=\"1.0\"?>\n<ankle_study version=\"1\">\n  <base_model file=\"b.xml\"/>\n"
           "  <approaches" +
           approaches +
           "</approaches>\n"
           "  <runs><run id=\"1\" geo_mod=\"0.5\" mat_mod=\"0.5\" m=\"5\" candidates=\"2\" seed=\"1\"/></runs>\n"
           "</ankle_study>\n";
}

std::string errorOf(const std::string& approaches) {
    try {
        readStudyString(study(approaches), "s.xml", kEmbedded);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

TEST(DeclaredApproaches, BadDeclarationsAreRefusedAtTheirLine) {
    const std::string ok = ">\n    <approach name=\"a\" slack_factor=\"1\"/>\n  ";
    EXPECT_EQ(errorOf(ok), "no error");
    const std::vector<std::pair<std::string, std::string>> cases = {
        {">\n    <approach name=\"a\" slack_factor=\"1\"/>\n    <approach name=\"a\" slack_factor=\"0.98\"/>\n  ",
         "s.xml:6: duplicate approach name 'a'"},
        {">\n    <approach name=\"lit\" reference_strain=\"0\">\n      <strain ligament=\"ACL\" value=\"0.02\"/>\n"
         "    </approach>\n  ",
         "s.xml:6: approach 'lit': unknown ligament 'ACL' (the base model has ATT, TC, PTT, ATF, CF, PTF)"},
        {">\n    <approach name=\"lit\" reference_strain=\"0\">\n      <strain ligament=\"CF\" value=\"0.02\"/>\n"
         "      <strain ligament=\"CF\" value=\"0.03\"/>\n    </approach>\n  ",
         "s.xml:7: approach 'lit': ligament 'CF' is given twice"},
        {">\n    <approach name=\"lit\" reference_strain=\"0\">\n      <strain ligament=\"CF\" value=\"-1\"/>\n"
         "    </approach>\n  ",
         "s.xml:6: approach 'lit': strain of 'CF' must be > -1 (got -1)"},
        {">\n    <approach name=\"a\"/>\n  ",
         "s.xml:5: approach 'a' has no kind: give one of slack_factor, reference_strain, random, rest_strain, "
         "calibrated"},
        {">\n    <approach name=\"a\" slack_factor=\"1\" random=\"eq2\"/>\n  ",
         "s.xml:5: approach 'a' has two kinds, slack_factor and random: give exactly one"},
        {">\n    <approach name=\"a\" slack_factor=\"0\"/>\n  ",
         "s.xml:5: approach 'a': slack_factor must be > 0 (got 0)"},
        {">\n    <approach name=\"a\" slack_factor=\"-0.98\"/>\n  ",
         "s.xml:5: approach 'a': slack_factor must be > 0 (got -0.98)"},
        {">\n    <approach name=\"a\" reference_strain=\"-1\"/>\n  ",
         "s.xml:5: approach 'a': reference_strain must be > -1 (got -1)"},
        {">\n    <approach name=\"a\" random=\"uniform\" count=\"3\"/>\n  ",
         "s.xml:5: approach 'a': unknown random generator 'uniform' (known: eq2)"},
        {">\n    <approach name=\"a\" random=\"eq2\" count=\"0\"/>\n  ",
         "s.xml:5: approach 'a': count must be in [1, 100] (got 0)"},
        {">\n    <approach name=\"a\" random=\"eq2\" count=\"2.5\"/>\n  ",
         "s.xml:5: approach 'a': count must be a whole number (got 2.5)"},
        {">\n    <approach name=\"a\" slack_factor=\"1\" count=\"2\"/>\n  ",
         "s.xml:5: approach 'a': count belongs to a random approach, not to a slack_factor one"},
        {">\n    <approach name=\"a\" slack_factor=\"1\" factor=\"2\"/>\n  ",
         "s.xml:5: unknown attribute 'factor' on <approach> (known for slack_factor: name, slack_factor)"},
        {">\n    <approach name=\"a\" slack_factor=\"1\">\n      <strain ligament=\"CF\" value=\"0\"/>\n"
         "    </approach>\n  ",
         "s.xml:6: unknown element <strain> in <approach> (it takes no child elements)"},
        {">\n    <approach name=\"reference\" slack_factor=\"1\"/>\n  ",
         "s.xml:5: the approach name 'reference' is reserved (it names another variant in the records)"},
        {">\n    <approach name=\"random #1\" slack_factor=\"1\"/>\n    <approach name=\"random\" random=\"eq2\" "
         "count=\"2\"/>\n  ",
         "s.xml:6: approach 'random': its variant name 'random #1' is already taken by another approach"},
        {">\n    <approach slack_factor=\"1\"/>\n  ", "s.xml:5: missing attribute 'name' on <approach>"},
        {">\n  ", "s.xml:4: <approaches> declares no <approach> (xml/README.md lists the kinds)"},
        {" random=\"2\">\n    <approach name=\"a\" slack_factor=\"1\"/>\n  ",
         "s.xml:4: <approaches random=\"N\"> is the old form; declare the random approaches as <approach "
         "name=\"random\" random=\"eq2\" count=\"N\"/> beside the others"},
        {" random=\"101\">", "s.xml:4: the number of random approaches must lie in [0, 100] (got 101)"},
    };
    for (const auto& [xml, message] : cases) EXPECT_EQ(errorOf(xml), message) << xml;
}

// --- The format's documentation follows from the registry ------------------------------

TEST(DeclaredApproaches, TheReadmeDocumentsExactlyTheRegisteredKinds) {
    const std::string readme = readFile(kSource / "xml/README.md");
    const std::string generated = approachKindsMarkdown();
    EXPECT_NE(readme.find(generated), std::string::npos)
        << "xml/README.md should hold, under <approach>, exactly this text:\n"
        << generated;
    // And nothing documented as a kind that is not registered.
    const size_t from = readme.find("### `<approaches>`");
    ASSERT_NE(from, std::string::npos);
    const size_t to = readme.find("\n### ", from + 1);
    const std::string section = readme.substr(from, to - from);
    std::set<std::string> documented, registered;
    const std::regex heading("\n#### `([a-z_0-9]+)`\n");
    for (auto it = std::sregex_iterator(section.begin(), section.end(), heading); it != std::sregex_iterator(); ++it)
        documented.insert((*it)[1]);
    for (const ApproachKind* k : approachKinds()) registered.insert(k->spec().tag);
    EXPECT_EQ(documented, registered);
}

}  // namespace
}  // namespace ankle
