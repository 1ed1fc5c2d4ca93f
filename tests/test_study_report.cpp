// The study report: report.md holds Tables 1–3 with our numbers and the paper's beside
// them (only for runs matching the paper's parameters), the rejections, and links to
// figures that exist and are real images; without gnuplot the report is still written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "app/report/gnuplot.h"
#include "app/report/response_axes.h"
#include "app/report/study_report.h"
#include "app/study/study_types.h"
#include "description/response_quantity.h"
#include "support/temp_dir.h"
#include "xml/default_model.h"
#include "xml/model_reader.h"

namespace ankle {
namespace {

using test::readFile;

namespace fs = std::filesystem;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A response like the base model's: steep near M = 0, flattening towards ±5 N·m.
Curve response(double scale, double plantar_ratio, const Load& load) {
    Curve c;
    for (int k = 0; k < load.steps; ++k) {
        const double M = load.momentAt(k);
        const double d = scale * std::log1p(3 * std::fabs(M));
        c.response.push_back(M >= 0 ? d : -plantar_ratio * d);
    }
    return c;
}

struct Synthetic {
    StudyDescription study;
    std::vector<CandidateRecord> records;
    StudySummary summary;
};

// Three runs: run 1 matches the paper's run 1, run 2 matches none, run 3 matches the paper's
// run 4 but has no accepted model. Four accepted and one rejected in run 1, three accepted
// in run 2, one rejected in run 3.
// Over 80 lines: the whole hand-made study in one place, record by record, as the tests
// below read it.
Synthetic synthetic() {
    Synthetic s;
    StudyDescription& st = s.study;
    st.name = "synthetic report test";
    st.source_file = "synthetic.xml";
    st.base_model_file = "planar_ankle.xml";
    st.base = readModelString(defaultModelXml(), defaultModelName());
    st.runs = {{"1", 0.5, 0.5, 5, 5, 1, 0}, {"2", 1.5, 0.5, 6, 3, 2, 0}, {"3", 1.5, 0.5, 7, 1, 3, 0}};
    const std::vector<std::string> approaches = {"strain-free", "2% shortening", "random #0", "random #1", "random #2"};
    const Load& load = st.base.load;

    auto accepted = [&](int run, int index) {
        CandidateRecord r;
        r.run = run;
        r.index = index;
        r.accepted = true;
        r.model = st.base;
        const double geo = st.runs[run].geo_mod_mm;
        int k = 0;
        for (Ligament& l : r.model.ligaments) {  // a deterministic "perturbation" within ±geo
            const double u = std::sin(1.7 * (index + 1) + 0.9 * k++ + run);
            l.origin.point_mm += Eigen::Vector3d(geo * u, -geo * u * u, 0);
            l.insertion.point_mm += Eigen::Vector3d(-geo * u * u, geo * u, 0);
        }
        for (ContactPair& c : r.model.contacts) {
            c.first.centre_mm.x() += 0.5 * geo * std::cos(index + run);
            c.second.centre_mm.y() += 0.5 * geo * std::sin(index + run);
        }
        r.reference().rest = {0.8 * std::sin(index + 2.0 * run), 0.1 * index, -0.05 * index};
        r.reference().curve = response(7.5 + 0.4 * index + 1.2 * run, 0.65 + 0.03 * index, load);
        r.reference().solved = true;
        for (std::size_t a = 0; a < approaches.size(); ++a) {
            VariantResult& v = r.variants.emplace_back();
            v.curve = response(7.0 + 0.3 * a + 0.2 * index, 0.7, load);
            v.solved = true;
            v.error = 1.0 + 0.35 * a + 0.1 * index + 0.3 * run + 0.05 * ((index * 7 + a * 3) % 5);
        }
        r.prestrain.assign(r.model.ligaments.size(), 0.01);
        return r;
    };
    for (int j = 0; j < 5; ++j) {
        if (j == 2) {
            CandidateRecord r;
            r.run = 0;
            r.index = j;
            r.reject_reason = "no convergence";
            r.failed_variant = "2% shortening";
            r.reject_detail = "load step 37 (M = 2.4 N·m)";
            r.model = st.base;
            s.records.push_back(r);
        } else {
            s.records.push_back(accepted(0, j));
        }
    }
    for (int j = 0; j < 3; ++j) s.records.push_back(accepted(1, j));
    {
        CandidateRecord r;
        r.run = 2;
        r.index = 0;
        r.reject_reason = "invalid geometry";
        r.failed_variant = "geometry";
        r.reject_detail = "contact 'medial': the convex radius must be smaller than the concave radius";
        r.model = st.base;
        s.records.push_back(r);
    }

    // The summary, with numbers chosen so that their rounding is visible in the tables.
    const std::vector<std::string> ligaments = {"ATT", "TC", "PTT", "ATF", "CF", "PTF"};
    for (int run = 0; run < 3; ++run) {
        RunSummary rs;
        rs.id = st.runs[run].id;
        rs.geo_mod_mm = st.runs[run].geo_mod_mm;
        rs.mat_mod_pct = st.runs[run].mat_mod_pct;
        rs.m = st.runs[run].m;
        rs.candidates = run == 0 ? 5 : run == 1 ? 3 : 1;
        rs.accepted = run == 0 ? 4 : run == 1 ? 3 : 0;
        if (rs.accepted > 0) {
            for (std::size_t i = 0; i < ligaments.size(); ++i)
                rs.prestrain.push_back(
                    {ligaments[i], 0.11 * (i + 1) + 0.003 + run, 1.2 * (i + 1) + 0.031 + run, i == 1 ? 0.25 : 0});
            for (std::size_t a = 0; a < approaches.size(); ++a)
                rs.errors.push_back({approaches[a], 1.004 + 0.25 * a + run, 2.346 + 0.5 * a + run});
        }
        if (run == 0) rs.rejections = {{"no convergence (2% shortening)", 1}};
        if (run == 2) rs.rejections = {{"invalid geometry (geometry)", 1}};
        s.summary.runs.push_back(rs);
    }
    s.summary.candidates = 9;
    s.summary.accepted = 7;
    s.summary.success_ratio = 7.0 / 9.0;
    s.summary.base_response = response(8.0, 0.62, load);
    return s;
}

// The figure files the report links, in order.
std::vector<std::string> linkedFigures(const std::string& md) {
    std::vector<std::string> out;
    for (std::size_t at = md.find("](figures/"); at != std::string::npos; at = md.find("](figures/", at + 1)) {
        const std::size_t end = md.find(')', at);
        out.push_back(md.substr(at + 2, end - at - 2));
    }
    return out;
}

bool isPng(const std::string& bytes) { return bytes.rfind("\x89PNG\r\n\x1a\n", 0) == 0; }
bool isSvg(const std::string& bytes) { return has(bytes.substr(0, 512), "<svg") || has(bytes.substr(0, 512), "<?xml"); }

TEST(StudyReport, TablesHoldOurNumbersAndThePapersBeside) {
    test::TempDir tmp{"ankle_report"};
    const Synthetic s = synthetic();
    writeStudyReport(s.study, s.records, s.summary, tmp.path.string());
    const std::string md = readFile(tmp.path / "report.md");
    ASSERT_FALSE(md.empty());

    // Table 1: our runs, the paper's matching run, the totals.
    EXPECT_TRUE(has(md, "## Table 1"));
    EXPECT_TRUE(has(md, "| 1 | 0.5 | 0.5 | 5 | 5 | 4 | 80.0 % | 1 (0.5, 0.5, 5) |")) << md;
    EXPECT_TRUE(has(md, "| 2 | 1.5 | 0.5 | 6 | 3 | 3 | 100.0 % | – |"));
    EXPECT_TRUE(has(md, "| 3 | 1.5 | 0.5 | 7 | 1 | 0 | 0.0 % | 4 (1.5, 0.5, 7) |"));
    EXPECT_TRUE(has(md, "| **all** | | | | 9 | 7 | 77.8 % | paper: 2000 tested, 592 accepted, 29.6 % |"));

    // Table 2: the paper's column order; ours mean/max, slack share, the paper's.
    EXPECT_TRUE(has(md, "## Table 2"));
    EXPECT_TRUE(has(md, "| id | | ATF [%] | ATT [%] | TC [%] | CF [%] | PTT [%] | PTF [%] |"));
    // ATF is our 4th ligament: 0.443/4.831; ATT 0.113/1.231; TC 0.223/2.431 ...
    EXPECT_TRUE(
        has(md, "| 1 | ours mean/max | 0.44/4.83 | 0.11/1.23 | 0.22/2.43 | 0.55/6.03 | 0.33/3.63 | 0.66/7.23 |"))
        << md;
    EXPECT_TRUE(has(md, "| | ours slack | 0 % | 0 % | 25 % | 0 % | 0 % | 0 % |"));
    EXPECT_TRUE(has(md, "| | paper mean/max | 1.5/5.3 | 0.8/4.1 | 1.2/3.1 | 1.3/2.8 | 1.0/5.8 | 1.6/6.7 |"));
    EXPECT_TRUE(has(md, "| 2 | ours mean/max | 1.44/5.83 | 1.11/2.23 |"));
    EXPECT_TRUE(has(md, "| | paper mean/max | – | – | – | – | – | – |"));   // run 2 matches no paper run
    EXPECT_TRUE(has(md, "| 3 | ours mean/max | – | – | – | – | – | – |"));  // run 3 has no accepted model
    EXPECT_TRUE(has(md, "| | paper mean/max | 2.2/6.7 | 1.1/10.2 | 1.6/4.2 | 1.8/4.3 | 1.3/8.5 | 2.6/11.6 |"));

    // Table 3.
    EXPECT_TRUE(has(md, "## Table 3"));
    EXPECT_TRUE(has(md,
                    "| id | | strain-free [deg] | 2% shortening [deg] | random #0 [deg] | random #1 [deg] | "
                    "random #2 [deg] |"));
    EXPECT_TRUE(has(md, "| 1 | ours avg | 1.00 | 1.25 | 1.50 | 1.75 | 2.00 |")) << md;
    EXPECT_TRUE(has(md, "| | ours max | 2.35 | 2.85 | 3.35 | 3.85 | 4.35 |"));
    EXPECT_TRUE(has(md, "| | paper avg | 1.32 | 2.05 | 1.11 | 1.40 | 1.12 |"));
    EXPECT_TRUE(has(md, "| | paper max | 1.55 | 2.97 | 1.87 | 1.64 | 1.86 |"));
    EXPECT_TRUE(has(md, "| 2 | ours avg | 2.00 | 2.25 | 2.50 | 2.75 | 3.00 |"));
    EXPECT_TRUE(has(md, "| | paper avg | – | – | – | – | – |"));
    EXPECT_TRUE(has(md, "| 3 | ours avg | – | – | – | – | – |"));
    EXPECT_TRUE(has(md, "| | paper avg | 1.73 | 2.30 | 1.62 | 1.70 | 1.57 |"));
    EXPECT_TRUE(has(md, "| | paper max | 2.06 | 3.13 | 2.09 | 2.24 | 2.13 |"));
    EXPECT_TRUE(has(md, "project's reconstruction"));

    // Rejections, by reason and variant, per run.
    EXPECT_TRUE(has(md, "| no convergence | 2% shortening | 1 | 0 | 0 | 1 | run 1 #2: load step 37 (M = 2.4 N·m) |"))
        << md;
    EXPECT_TRUE(has(md, "| invalid geometry | geometry | 0 | 0 | 1 | 1 |"));
}

// A figure names the response as the sweep makes it: the knee's varus–valgus moment (about
// x) turns the tibia in inversion, the Lachman force displaces it in mm, the ankle's moment
// flexes it.
TEST(StudyReport, FigureAxesNameTheResponseTheSweepMakes) {
    const auto axesOf = [](const std::string& file) {
        return report::responseAxes(sweepResponse(readModelFile(std::string(ANKLE_SOURCE_DIR) + "/xml/" + file)));
    };
    const report::ResponseAxes varus = axesOf("knee_varus_valgus.xml");
    EXPECT_EQ(varus.unit, "deg");
    EXPECT_TRUE(has(varus.load_label, "inversion moment")) << varus.load_label;
    EXPECT_TRUE(has(varus.response_label, "inversion")) << varus.response_label;
    EXPECT_FALSE(has(varus.load_label + varus.response_label, "flexion"));
    const report::ResponseAxes lachman = axesOf("knee_lachman.xml");
    EXPECT_EQ(lachman.unit, "mm");
    EXPECT_EQ(lachman.load_label, "external force F [N]");
    const report::ResponseAxes ankle = axesOf("planar_ankle.xml");
    EXPECT_EQ(ankle.load_label, "external flexion moment M [N·m]");
    EXPECT_EQ(ankle.symbol, "Δθ");
}

TEST(StudyReport, FiguresAreRealImages) {
    test::TempDir tmp{"ankle_report"};
    const Synthetic s = synthetic();
    writeStudyReport(s.study, s.records, s.summary, tmp.path.string());
    const std::string md = readFile(tmp.path / "report.md");
    ASSERT_FALSE(has(md, "Figures were skipped")) << "gnuplot (gnuplot-nox) must be installed for this test";
    EXPECT_FALSE(has(md, "could not be drawn")) << md;

    const std::vector<std::string> figures = linkedFigures(md);
    // geometry, responses for geo 0.5 and 1.5, errors; then the statistics' intervals, win rates, convergence
    ASSERT_EQ(figures.size(), 7u) << md;
    const std::string ext = fs::path(figures[0]).extension().string();
    EXPECT_EQ(figures[0], "figures/geometry" + ext);
    EXPECT_EQ(figures[1], "figures/responses_geo_0.5mm" + ext);
    EXPECT_EQ(figures[2], "figures/responses_geo_1.5mm" + ext);
    EXPECT_EQ(figures[3], "figures/errors" + ext);
    for (const std::string& f : figures) {
        const std::string bytes = readFile(tmp.path / f);
        EXPECT_TRUE(ext == ".png" ? isPng(bytes) : isSvg(bytes)) << f;
        EXPECT_GT(bytes.size(), 10000u) << f;
    }
    // Nothing temporary is left behind.
    for (const auto& entry : fs::directory_iterator(tmp.path / "figures"))
        EXPECT_NE(entry.path().filename().string()[0], '.') << entry.path();
    for (const auto& entry : fs::directory_iterator(tmp.path))
        EXPECT_FALSE(has(entry.path().filename().string(), ".tmp")) << entry.path();

    // Keep a copy for a person to look at, when asked to.
    if (const char* keep = std::getenv("ANKLE_KEEP_REPORT")) {
        fs::remove_all(keep);
        fs::copy(tmp.path, keep, fs::copy_options::recursive);
    }
}

TEST(StudyReport, FiguresAnEarlierReportDrewAndThisOneDoesNotGo) {
    test::TempDir tmp{"ankle_report"};
    const Synthetic s = synthetic();
    writeStudyReport(s.study, s.records, s.summary, tmp.path.string());
    const std::string md = readFile(tmp.path / "report.md");
    ASSERT_FALSE(has(md, "Figures were skipped")) << "gnuplot (gnuplot-nox) must be installed for this test";
    const std::vector<std::string> figures = linkedFigures(md);
    ASSERT_FALSE(figures.empty());
    const std::string ext = fs::path(figures[0]).extension().string();
    std::string index = readFile(tmp.path / "figures" / "index.txt");
    for (const std::string& f : figures) EXPECT_TRUE(has(index, fs::path(f).filename().string() + "\n")) << f;
    // As if an earlier report had drawn a sensitivity figure since deleted from the study.
    std::ofstream(tmp.path / "figures" / ("sensitivity_run_9" + ext)) << "an old figure";
    std::ofstream(tmp.path / "figures" / "index.txt", std::ios::app) << "sensitivity_run_9" << ext << "\n";
    std::ofstream(tmp.path / "figures" / "mine.png") << "not a report's";
    writeStudyReport(s.study, s.records, s.summary, tmp.path.string());
    EXPECT_FALSE(fs::exists(tmp.path / "figures" / ("sensitivity_run_9" + ext)));
    EXPECT_TRUE(fs::exists(tmp.path / "figures" / "mine.png"));
    for (const std::string& f : figures) EXPECT_TRUE(fs::exists(tmp.path / f)) << f;
    EXPECT_FALSE(has(readFile(tmp.path / "figures" / "index.txt"), "sensitivity_run_9"));
}

TEST(StudyReport, WithoutGnuplotTheReportSaysSoAndStaleFiguresGo) {
    test::TempDir tmp{"ankle_report"};
    const Synthetic s = synthetic();
    fs::create_directories(tmp.path / "figures");
    std::ofstream(tmp.path / "figures" / "errors.png") << "an old figure";

    test::TempDir empty_path{"ankle_report"};  // PATH with no gnuplot in it
    const char* old = std::getenv("PATH");
    const std::string saved = old ? old : "";
    ::setenv("PATH", empty_path.path.c_str(), 1);
    writeStudyReport(s.study, s.records, s.summary, tmp.path.string());
    ::setenv("PATH", saved.c_str(), 1);

    const std::string md = readFile(tmp.path / "report.md");
    EXPECT_TRUE(has(md, "Figures were skipped")) << md;
    EXPECT_TRUE(has(md, "gnuplot was not found on PATH"));
    EXPECT_TRUE(has(md, "gnuplot-nox"));
    EXPECT_TRUE(has(md, "| | paper avg | 1.32 | 2.05 | 1.11 | 1.40 | 1.12 |"));  // the tables are all there
    EXPECT_TRUE(linkedFigures(md).empty());
    EXPECT_FALSE(fs::exists(tmp.path / "figures" / "errors.png"));
}

// A gnuplot that exits at once without reading its script: the write to its pipe fails
// (no SIGPIPE may kill the test) and the report says why the figures are missing.
TEST(StudyReport, ABrokenGnuplotIsReportedNotFatal) {
    test::TempDir tmp{"ankle_report"};
    const Synthetic s = synthetic();
    test::TempDir bin{"ankle_report"};
    {
        std::ofstream fake(bin.path / "gnuplot");
        fake << "#!/bin/sh\necho 'broken on purpose' >&2\nexit 3\n";
    }
    fs::permissions(bin.path / "gnuplot", fs::perms::owner_all);
    const char* old = std::getenv("PATH");
    const std::string saved = old ? old : "";
    ::setenv("PATH", (bin.path.string() + ":" + saved).c_str(), 1);
    writeStudyReport(s.study, s.records, s.summary, tmp.path.string());
    // A script much larger than a pipe's buffer: the write must fail with EPIPE.
    const GnuplotRun big = runGnuplot(std::string(4 << 20, '#'), (tmp.path / "big.log").string());
    ::setenv("PATH", saved.c_str(), 1);
    EXPECT_FALSE(big.ok);
    EXPECT_EQ(big.exit_status, 3);
    EXPECT_TRUE(has(big.output, "broken on purpose"));
    EXPECT_FALSE(fs::exists(tmp.path / "big.log"));

    const std::string md = readFile(tmp.path / "report.md");
    EXPECT_TRUE(has(md, "Figures were skipped")) << md;
    EXPECT_TRUE(has(md, "gnuplot exited with status 3")) << md;
    EXPECT_TRUE(has(md, "| | paper max | 2.06 | 3.13 | 2.09 | 2.24 | 2.13 |"));
}

TEST(StudyReport, NoRecordsStillGivesTheTables) {
    test::TempDir tmp{"ankle_report"};
    Synthetic s = synthetic();
    writeStudyReport(s.study, {}, s.summary, tmp.path.string());
    const std::string md = readFile(tmp.path / "report.md");
    EXPECT_TRUE(has(md, "| 1 | 0.5 | 0.5 | 5 | 5 | 4 | 80.0 % | 1 (0.5, 0.5, 5) |"));
    // The rejections then come from the summary's "reason (variant)" counts.
    EXPECT_TRUE(has(md, "| no convergence (2% shortening) | – | 1 | 0 | 0 | 1 |")) << md;
    EXPECT_FALSE(has(md, "could not be drawn")) << md;
}

}  // namespace
}  // namespace ankle
