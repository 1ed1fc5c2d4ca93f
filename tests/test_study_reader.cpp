// The study description format (xml/README.md, "Study description"): the default study
// is Table 1, and bad input is refused with the file and line.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>

#include "description/approach_kinds.h"
#include "description/input_error.h"
#include "support/replaced.h"
#include "xml/default_model.h"
#include "xml/study_reader.h"

namespace ankle {
namespace {

const std::string kSource = ANKLE_SOURCE_DIR;

// The base model is always the embedded planar ankle, whatever the path says.
const ModelTextLoader kEmbedded = [](const std::string&) { return ModelText{defaultModelXml(), "base.xml"}; };

// Line numbers below refer to this text (line 1 is the declaration).
const std::string kStudy = R"XML(<?xml version="1.0"?>
<ankle_study name="t" version="1">
  <base_model file="base.xml"/>
  <perturb geometry="true" materials="false" radii="true"/>
  <approaches random="2"/>
  <runs>
    <run id="a" geo_mod="0.5" mat_mod="0.5" m="5" candidates="3" seed="1"/>
    <run id="b" geo_mod="1.5" mat_mod="0" m="7" candidates="4" seed="9007199254740992"/>
  </runs>
</ankle_study>
)XML";

using test::replaced;

// Reads `xml` and returns the error message ("study.xml:LINE: ...").
std::string errorOf(const std::string& xml) {
    try {
        readStudyString(xml, "study.xml", kEmbedded);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

TEST(StudyReader, ReadsEveryField) {
    const StudyDescription s = readStudyString(kStudy, "dir/study.xml", kEmbedded);
    EXPECT_EQ(s.name, "t");
    EXPECT_EQ(s.source_file, "dir/study.xml");
    EXPECT_EQ(s.base_model_file, "base.xml");
    EXPECT_EQ(s.base.source_file, "base.xml");
    EXPECT_EQ(s.base.ligaments.size(), 6u);
    EXPECT_TRUE(s.perturb_geometry);
    EXPECT_FALSE(s.perturb_materials);
    EXPECT_TRUE(s.perturb_radii);
    // The old form <approaches random="2"/>: the paper's approaches with two random ones.
    EXPECT_EQ(approachVariantNames(s.approaches),
              (std::vector<std::string>{"strain-free", "2% shortening", "random #0", "random #1"}));
    EXPECT_EQ(s.approaches[2].line, 5);
    ASSERT_EQ(s.runs.size(), 2u);
    EXPECT_EQ(s.runs[1].id, "b");
    EXPECT_EQ(s.runs[1].geo_mod_mm, 1.5);
    EXPECT_EQ(s.runs[1].mat_mod_pct, 0);
    EXPECT_EQ(s.runs[1].m, 7);
    EXPECT_EQ(s.runs[1].candidates, 4);
    EXPECT_EQ(s.runs[1].seed, 9007199254740992ULL);
    EXPECT_EQ(s.runs[1].line, 8);
    EXPECT_EQ(s.study_xml, kStudy);
    EXPECT_EQ(s.base_model_xml, defaultModelXml());
}

TEST(StudyReader, DefaultStudyIsTable1) {
    const StudyDescription s = readDefaultStudy();
    EXPECT_EQ(s.base.source_file, "planar_ankle.xml (embedded)");
    EXPECT_EQ(approachVariantNames(s.approaches),
              (std::vector<std::string>{"strain-free", "2% shortening", "random #0", "random #1", "random #2"}));
    EXPECT_TRUE(s.perturb_geometry);
    EXPECT_TRUE(s.perturb_materials);
    EXPECT_FALSE(s.perturb_radii);
    ASSERT_EQ(s.runs.size(), 4u);
    const double table1[4][3] = {{0.5, 0.5, 5}, {0.5, 0.5, 7}, {1.5, 0.5, 5}, {1.5, 0.5, 7}};
    for (int r = 0; r < 4; ++r) {
        EXPECT_EQ(s.runs[r].id, std::to_string(r + 1));
        EXPECT_EQ(s.runs[r].geo_mod_mm, table1[r][0]);
        EXPECT_EQ(s.runs[r].mat_mod_pct, table1[r][1]);
        EXPECT_EQ(s.runs[r].m, table1[r][2]);
        EXPECT_EQ(s.runs[r].candidates, 500);
    }
}

TEST(StudyReader, TheShippedFileResolvesItsModelNextToIt) {
    const StudyDescription s = readStudyFile(kSource + "/xml/study_table1.xml");
    EXPECT_EQ(s.base.source_file, kSource + "/xml/planar_ankle.xml");
    EXPECT_EQ(s.runs.size(), 4u);
    // The embedded copy is the same study.
    EXPECT_EQ(s.study_xml, readDefaultStudy().study_xml);
}

TEST(StudyReader, StructureErrorsNameTheLine) {
    EXPECT_EQ(errorOf(replaced(kStudy, "seed=\"1\"", "seed=\"1\" sed=\"2\"")),
              "study.xml:7: unknown attribute 'sed' on <run> (known: id, geo_mod, mat_mod, m, candidates, seed)");
    EXPECT_EQ(errorOf(replaced(kStudy, " m=\"5\"", "")), "study.xml:7: missing attribute 'm' on <run>");
    EXPECT_EQ(errorOf(replaced(kStudy, "geo_mod=\"0.5\"", "geo_mod=\"0.5mm\"")),
              "study.xml:7: attribute 'geo_mod' of <run> is not a number: '0.5mm'");
    EXPECT_EQ(errorOf(replaced(kStudy, "candidates=\"3\"", "candidates=\"3.0\"")),
              "study.xml:7: attribute 'candidates' of <run> is not an integer: '3.0'");
    EXPECT_NE(errorOf(replaced(kStudy, "<approaches random=\"2\"/>", "<approach random=\"2\"/>"))
                  .find("study.xml:5: unknown element <approach> in <ankle_study>"),
              std::string::npos);
    EXPECT_EQ(errorOf(replaced(kStudy, "<ankle_study name", "<ankle_model name")).substr(0, 12), "study.xml:2:");
    EXPECT_EQ(errorOf(replaced(kStudy, "radii=\"true\"", "radii=\"yes\"")),
              "study.xml:4: attribute 'radii' of <perturb> must be 'true' or 'false', not 'yes'");
}

TEST(StudyReader, ValueErrorsNameTheLine) {
    EXPECT_EQ(errorOf(replaced(kStudy, "id=\"b\"", "id=\"a\"")), "study.xml:8: duplicate run id 'a'");
    EXPECT_EQ(errorOf(replaced(kStudy, "m=\"7\"", "m=\"200\"")),
              "study.xml:8: run 'b': m must lie in (0, 200) (got 200)");
    EXPECT_EQ(errorOf(replaced(kStudy, "mat_mod=\"0\"", "mat_mod=\"100\"")),
              "study.xml:8: run 'b': mat_mod [%] must lie in [0, 100) (got 100)");
    EXPECT_EQ(errorOf(replaced(kStudy, "geo_mod=\"1.5\"", "geo_mod=\"-1\"")),
              "study.xml:8: run 'b': geo_mod [mm] must be >= 0 (got -1)");
    EXPECT_EQ(errorOf(replaced(kStudy, "candidates=\"4\"", "candidates=\"0\"")),
              "study.xml:8: run 'b': candidates must be at least 1 (got 0)");
    EXPECT_EQ(errorOf(replaced(kStudy, "seed=\"1\"", "seed=\"-1\"")),
              "study.xml:7: attribute 'seed' of <run> is not a non-negative integer: '-1'");
    EXPECT_EQ(errorOf(replaced(kStudy, "9007199254740992", "9007199254740993")),
              "study.xml:8: attribute 'seed' of <run> is out of range (0 to 2^53): '9007199254740993'");
    EXPECT_EQ(errorOf(replaced(kStudy, "random=\"2\"", "random=\"101\"")),
              "study.xml:5: the number of random approaches must lie in [0, 100] (got 101)");
    const std::string no_runs = replaced(
        replaced(kStudy, "    <run id=\"a\" geo_mod=\"0.5\" mat_mod=\"0.5\" m=\"5\" candidates=\"3\" seed=\"1\"/>\n",
                 ""),
        "    <run id=\"b\" geo_mod=\"1.5\" mat_mod=\"0\" m=\"7\" candidates=\"4\" seed=\"9007199254740992\"/>\n", "");
    EXPECT_EQ(errorOf(no_runs), "study.xml:6: a study needs at least one <run>");
}

TEST(StudyReader, BaseModelProblems) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("ankle_study_reader_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string study = (dir / "study.xml").string();
    std::ofstream(study) << kStudy;

    // Missing: the study's <base_model> line says which file it looked for.
    try {
        readStudyFile(study);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), study + ":3: cannot read the base model 'base.xml' (" +
                                             (dir / "base.xml").string() +
                                             "): cannot read the file: it does not exist");
    }

    // Broken: the error names the model's own file and line.
    std::ofstream((dir / "base.xml").string())
        << "<?xml version=\"1.0\"?>\n<ankle_model>\n  <units/>\n</ankle_model>\n";
    try {
        readStudyFile(study);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), (dir / "base.xml").string());
        EXPECT_EQ(e.line(), 3);
    }

    // Good: resolved next to the study.
    fs::copy_file(kSource + "/xml/planar_ankle.xml", dir / "base.xml", fs::copy_options::overwrite_existing);
    EXPECT_EQ(readStudyFile(study).base.ligaments.size(), 6u);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace ankle
