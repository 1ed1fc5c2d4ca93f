#include "app/study/study_report.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "app/common/json_writer.h"
#include "app/common/output_files.h"
#include "app/study/gnuplot.h"
#include "app/study/paper_values.h"

namespace ankle {
namespace {

const char* const kDash = "–";

// ---- formatting ----------------------------------------------------------------------

std::string fixed(double v, int digits) {
    if (!std::isfinite(v)) return kDash;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    std::string s = buf;
    if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);  // no "-0.00"
    return s;
}

std::string param(double v) {
    const std::string s = formatNumber(v);
    return s.empty() ? kDash : s;
}

std::string cell(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '|') out += "\\|";
        else if (c == '\n' || c == '\r') out += ' ';
        else out += c;
    }
    return out.empty() ? kDash : out;
}

std::string numberList(const std::vector<std::string>& ids) {
    std::string s;
    for (std::size_t i = 0; i < ids.size(); ++i) s += (i ? ", " : "") + ids[i];
    return s;
}

std::string fileSafe(const std::string& s) {
    std::string out;
    for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
    return out;
}

std::string lastLines(const std::string& s, int n) {
    std::size_t at = s.size();
    for (int k = 0; k < n && at != std::string::npos && at > 0; ++k) at = s.rfind('\n', at - 1);
    std::string out = at == std::string::npos ? s : s.substr(at + 1);
    std::size_t fence;
    while ((fence = out.find("```")) != std::string::npos) out.replace(fence, 3, "'''");
    return out;
}

// A tic label is a format: a literal % is written %%.
std::string ticLabel(const std::string& s) {
    std::string out;
    for (char c : s) out += c == '%' ? std::string("%%") : std::string(1, c);
    return out;
}

std::string num(double v) {  // for data files
    if (!std::isfinite(v)) return "NaN";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.7g", v);
    return buf;
}

// ---- the runs and their groups -------------------------------------------------------

struct RunRow {
    std::string id;
    double geo = 0, mat = 0, m = 0;
    int candidates = 0, accepted = 0;
    const RunSummary* summary = nullptr;
    int paper = -1;  // row of the paper's tables, or -1
    std::string label() const { return "run " + id; }
    std::string params() const {
        return "geo ±" + param(geo) + " mm, mat ±" + param(mat) + " %, m = " + param(m);
    }
};

std::vector<RunRow> runRows(const StudyDescription& study, const StudySummary& summary) {
    std::vector<RunRow> rows;
    const std::size_t n = std::max(study.runs.size(), summary.runs.size());
    for (std::size_t i = 0; i < n; ++i) {
        RunRow row;
        if (i < summary.runs.size()) {
            const RunSummary& s = summary.runs[i];
            row.id = s.id;
            row.geo = s.geo_mod_mm;
            row.mat = s.mat_mod_pct;
            row.m = s.m;
            row.candidates = s.candidates;
            row.accepted = s.accepted;
            row.summary = &s;
        } else {
            const StudyRun& r = study.runs[i];
            row.id = r.id;
            row.geo = r.geo_mod_mm;
            row.mat = r.mat_mod_pct;
            row.m = r.m;
        }
        if (row.id.empty()) row.id = std::to_string(i + 1);
        row.paper = paper::runIndex(row.geo, row.mat, row.m);
        rows.push_back(row);
    }
    return rows;
}

// Runs sharing a geo_mod: one panel of Fig. 2, one figure of the responses.
struct GeoGroup {
    double geo = 0;
    std::vector<int> runs;
    std::string runList(const std::vector<RunRow>& rows) const {
        std::vector<std::string> ids;
        for (int r : runs) ids.push_back(rows[r].id);
        return (runs.size() == 1 ? "run " : "runs ") + numberList(ids);
    }
};

std::vector<GeoGroup> geoGroups(const std::vector<RunRow>& rows) {
    std::vector<GeoGroup> groups;
    for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
        auto it = std::find_if(groups.begin(), groups.end(), [&](const GeoGroup& g) {
            return std::fabs(g.geo - rows[r].geo) <= 1e-12 * (1 + std::fabs(g.geo));
        });
        if (it == groups.end()) {
            groups.push_back({rows[r].geo, {}});
            it = groups.end() - 1;
        }
        it->runs.push_back(r);
    }
    return groups;
}

std::vector<std::string> approachList(const StudyDescription& study, const StudySummary& summary) {
    std::vector<std::string> names;
    for (const RunSummary& r : summary.runs) {
        if (r.error_deg.empty()) continue;
        for (const ApproachError& e : r.error_deg) names.push_back(e.approach);
        return names;
    }
    names = {"strain-free", "2% shortening"};  // the order of approachNames()
    for (int k = 0; k < study.random_approaches; ++k) names.push_back("random #" + std::to_string(k));
    return names;
}

// The ligaments in the paper's column order first, then any others in the model's order.
std::vector<std::string> ligamentList(const StudyDescription& study, const StudySummary& summary) {
    std::vector<std::string> ours;
    for (const Ligament& l : study.base.ligaments) ours.push_back(l.name);
    if (ours.empty())
        for (const RunSummary& r : summary.runs)
            if (!r.prestrain.empty()) {
                for (const LigamentPrestrain& p : r.prestrain) ours.push_back(p.ligament);
                break;
            }
    std::vector<std::string> ordered;
    for (const char* name : paper::kLigamentNames)
        if (std::find(ours.begin(), ours.end(), name) != ours.end()) ordered.push_back(name);
    for (const std::string& name : ours)
        if (std::find(ordered.begin(), ordered.end(), name) == ordered.end()) ordered.push_back(name);
    return ordered;
}

const LigamentPrestrain* findPrestrain(const RunRow& row, const std::string& ligament) {
    if (!row.summary) return nullptr;
    for (const LigamentPrestrain& p : row.summary->prestrain)
        if (p.ligament == ligament) return &p;
    return nullptr;
}

const ApproachError* findError(const RunRow& row, const std::string& approach) {
    if (!row.summary) return nullptr;
    for (const ApproachError& e : row.summary->error_deg)
        if (e.approach == approach) return &e;
    return nullptr;
}

std::vector<const CandidateRecord*> acceptedOf(const std::vector<const CandidateRecord*>& sorted,
                                               const std::vector<int>& runs) {
    std::vector<const CandidateRecord*> out;
    for (const CandidateRecord* r : sorted)
        if (r->accepted && std::find(runs.begin(), runs.end(), r->run) != runs.end()) out.push_back(r);
    return out;
}

// ---- the model in the sagittal plane -------------------------------------------------

struct Sketch {
    std::vector<std::array<double, 4>> ligaments;  // x1 y1 x2 y2, per ligament
    std::vector<std::array<double, 3>> circles;    // x y r, per contact sphere
};

std::string movingBody(const ModelDescription& m) {
    if (!m.joint.child.empty()) return m.joint.child;
    for (const Body& b : m.bodies)
        if (!b.fixed) return b.name;
    return {};
}

// The model at its reference rest location, in the fixed segment's x–y plane.
Sketch sketchOf(const CandidateRecord& rec) {
    const ModelDescription& m = rec.model;
    const std::string moving = movingBody(m);
    const double th = rec.rest_theta_deg * M_PI / 180.0, c = std::cos(th), s = std::sin(th);
    auto place = [&](const std::string& body, const Eigen::Vector3d& p) -> std::array<double, 2> {
        if (body != moving) return {p.x(), p.y()};
        return {c * p.x() - s * p.y() + rec.rest_x_mm, s * p.x() + c * p.y() + rec.rest_y_mm};
    };
    Sketch sk;
    for (const Ligament& l : m.ligaments) {
        const auto a = place(l.origin.body, l.origin.point_mm);
        const auto b = place(l.insertion.body, l.insertion.point_mm);
        sk.ligaments.push_back({a[0], a[1], b[0], b[1]});
    }
    for (const ContactPair& pair : m.contacts)
        for (const Sphere* sp : {&pair.first, &pair.second}) {
            const auto p = place(sp->body, sp->centre_mm);
            sk.circles.push_back({p[0], p[1], sp->radius_mm});
        }
    return sk;
}

// ---- colours -------------------------------------------------------------------------

const char* const kPalette[] = {"1f77b4", "d62728", "2ca02c", "ff7f0e", "9467bd", "8c564b", "e377c2", "17becf"};
constexpr int kPaletteSize = sizeof kPalette / sizeof kPalette[0];

std::string colour(int k) { return std::string("#") + kPalette[((k % kPaletteSize) + kPaletteSize) % kPaletteSize]; }

// A colour with an opacity in [0, 1], as gnuplot's #AARRGGBB (AA = transparency).
std::string translucent(const std::string& rgb_hash, double opacity) {
    const int aa = std::clamp(static_cast<int>(std::lround((1 - opacity) * 255)), 0, 255);
    char buf[4];
    std::snprintf(buf, sizeof buf, "%02x", aa);
    return std::string("#") + buf + rgb_hash.substr(1);
}

// Thin lines fade with their number, so that hundreds of models still show their spread.
double opacityFor(std::size_t lines) {
    return std::clamp(2.0 / std::sqrt(std::max<std::size_t>(lines, 1)), 0.08, 0.7);
}

// ---- drawing -------------------------------------------------------------------------

struct FigureOutcome {
    std::string file;  // relative to the report: figures/NAME.png
    std::string title;
    std::string caption;
    bool drawn = false;
    std::string why_not;
    std::string details;  // the end of gnuplot's messages, when it failed
};

struct FigurePlan {
    std::string stem;  // file name without extension
    std::string title;
    std::string caption;
    int width = 900, height = 650;
    std::function<std::string(class FigureWriter&)> script;  // the body after the terminal lines
};

bool syncFile(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return false;
    ::fsync(fd);
    ::close(fd);
    return true;
}

class FigureWriter {
public:
    FigureWriter(std::string fig_dir, GnuplotTerminal term) : dir_(std::move(fig_dir)), term_(std::move(term)) {}

    // A temporary data file for the figure being drawn; removed when it is done.
    std::string data(const std::string& content) {
        const std::string path =
            dir_ + "/.data." + std::to_string(::getpid()) + "." + std::to_string(counter_++) + ".dat";
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out << content;
        out.close();
        if (!out) data_error_ = path + ": cannot write";
        pending_.push_back(path);
        return path;
    }

    FigureOutcome draw(const FigurePlan& plan) {
        FigureOutcome outcome{"figures/" + plan.stem + term_.extension, plan.title, plan.caption, false, {}, {}};
        const std::string final_path = dir_ + "/" + plan.stem + term_.extension;
        const std::string tmp_path = dir_ + "/." + plan.stem + ".tmp." + std::to_string(::getpid()) + term_.extension;
        data_error_.clear();
        std::string script;
        try {
            script = gnuplotTerminalLines(term_, plan.width, plan.height, tmp_path) + commonStyle() +
                     plan.script(*this) + "unset output\n";
        } catch (const std::exception& e) {
            data_error_ = e.what();
        }
        if (data_error_.empty()) {
            const GnuplotRun run =
                runGnuplot(script, dir_ + "/.gnuplot." + std::to_string(::getpid()) + ".log");
            std::error_code ec;
            const auto size = std::filesystem::file_size(tmp_path, ec);
            if (!run.ok) {
                outcome.why_not = run.error;
                outcome.details = lastLines(run.output, 12);
            }
            else if (ec || size == 0) outcome.why_not = "gnuplot wrote no image";
            else if (!syncFile(tmp_path) || ::rename(tmp_path.c_str(), final_path.c_str()) != 0)
                outcome.why_not = "cannot rename " + tmp_path + " into place";
            else outcome.drawn = true;
        } else {
            outcome.why_not = data_error_;
        }
        for (const std::string& p : pending_) ::unlink(p.c_str());
        pending_.clear();
        ::unlink(tmp_path.c_str());
        if (!outcome.drawn) ::unlink(final_path.c_str());  // no stale figure from an earlier report
        return outcome;
    }

private:
    static std::string commonStyle() {
        return "set grid lc rgb '#e0e0e0' lt 1\n"
               "set border lc rgb '#404040'\n"
               "set datafile missing 'NaN'\n";
    }
    std::string dir_;
    GnuplotTerminal term_;
    std::vector<std::string> pending_;
    std::string data_error_;
    int counter_ = 0;
};

// Fig. 2 analogue: the accepted models overlaid in the sagittal plane, one panel per geo_mod.
FigurePlan geometryFigure(const std::vector<GeoGroup>& groups, const std::vector<RunRow>& rows,
                          const std::vector<const CandidateRecord*>& sorted, const StudyDescription& study) {
    FigurePlan plan;
    plan.stem = "geometry";
    plan.title = "Fig. 2 analogue: the accepted models in the sagittal plane";
    plan.caption =
        "The accepted models at their reference rest location, projected on the sagittal (x–y) plane of the fixed "
        "segment: each ligament as a line from origin to insertion (medial and lateral ligaments alike), each "
        "contact sphere as a circle. One panel per geo_mod; the first accepted model of the panel is drawn in solid "
        "black.";
    const int panels = std::max<int>(1, static_cast<int>(groups.size()));
    plan.width = 620 * panels + 40;
    plan.height = 720;
    plan.script = [groups, panels, title = plan.title, &rows, &sorted, &study](FigureWriter& w) {
        // Common ranges over every panel, so that the spreads compare.
        double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
        auto extend = [&](double x, double y, double r) {
            x0 = std::min(x0, x - r), x1 = std::max(x1, x + r), y0 = std::min(y0, y - r), y1 = std::max(y1, y + r);
        };
        std::vector<std::vector<Sketch>> sketches(groups.size());
        for (std::size_t g = 0; g < groups.size(); ++g)
            for (const CandidateRecord* rec : acceptedOf(sorted, groups[g].runs)) {
                sketches[g].push_back(sketchOf(*rec));
                for (const auto& l : sketches[g].back().ligaments) extend(l[0], l[1], 0), extend(l[2], l[3], 0);
                for (const auto& c : sketches[g].back().circles) extend(c[0], c[1], c[2]);
            }
        if (x0 > x1) x0 = -40, x1 = 40, y0 = -40, y1 = 40;
        const double pad = 0.05 * std::max(x1 - x0, y1 - y0) + 1;
        std::vector<std::string> names;
        for (const Ligament& l : study.base.ligaments) names.push_back(l.name);

        std::ostringstream s;
        s << "set multiplot layout 1," << panels << " title " << gnuplotQuote(title) << " font ',14'\n"
          << "set size ratio -1\n"
          << "set xrange [" << num(x0 - pad) << ":" << num(x1 + pad) << "]\n"
          << "set yrange [" << num(y0 - pad) << ":" << num(y1 + pad) << "]\n"
          << "set xlabel 'x (anterior) [mm]'\nset ylabel 'y (superior) [mm]'\n"
          << "set key outside bottom center horizontal maxrows 2 samplen 2\n";
        for (std::size_t g = 0; g < groups.size(); ++g) {
            const std::vector<const CandidateRecord*> models = acceptedOf(sorted, groups[g].runs);
            s << "set title " << gnuplotQuote("geo_mod ±" + param(groups[g].geo) + " mm (" + groups[g].runList(rows) +
                                              "): " + std::to_string(models.size()) + " accepted models")
              << "\n";
            if (models.empty()) {
                s << "set label 1 'no accepted models' at graph 0.5,0.5 center\nset key off\nplot NaN notitle\n"
                     "unset label 1\nset key on\n";
                continue;
            }
            const std::size_t n_lig = sketches[g].front().ligaments.size();
            std::vector<std::ostringstream> lig(n_lig);
            std::ostringstream circ;
            for (const Sketch& sk : sketches[g]) {
                for (std::size_t i = 0; i < std::min(n_lig, sk.ligaments.size()); ++i) {
                    const auto& l = sk.ligaments[i];
                    lig[i] << num(l[0]) << ' ' << num(l[1]) << '\n' << num(l[2]) << ' ' << num(l[3]) << "\n\n";
                }
                for (const auto& c : sk.circles) circ << num(c[0]) << ' ' << num(c[1]) << ' ' << num(c[2]) << '\n';
            }
            std::ostringstream hl_lig, hl_circ;
            for (const auto& l : sketches[g].front().ligaments)
                hl_lig << num(l[0]) << ' ' << num(l[1]) << '\n' << num(l[2]) << ' ' << num(l[3]) << "\n\n";
            for (const auto& c : sketches[g].front().circles)
                hl_circ << num(c[0]) << ' ' << num(c[1]) << ' ' << num(c[2]) << '\n';

            const double op = opacityFor(models.size());
            // The circles of all models overlap into a band: fainter than the ligaments.
            const double circle_op = std::clamp(0.35 / std::sqrt(static_cast<double>(models.size())), 0.012, 0.6);
            s << "plot ";
            for (std::size_t i = 0; i < n_lig; ++i)
                s << gnuplotQuote(w.data(lig[i].str())) << " with lines lc rgb '"
                  << translucent(colour(static_cast<int>(i)), op) << "' lw 1 notitle, \\\n     ";
            s << gnuplotQuote(w.data(circ.str())) << " using 1:2:3 with circles lc rgb '"
              << translucent("#9a9a9a", circle_op) << "' lw 1 fs empty notitle, \\\n     "
              << gnuplotQuote(w.data(hl_lig.str())) << " with lines lc rgb 'black' lw 2.5 notitle, \\\n     "
              << gnuplotQuote(w.data(hl_circ.str()))
              << " using 1:2:3 with circles lc rgb 'black' lw 1.5 fs empty notitle";
            for (std::size_t i = 0; i < n_lig; ++i) {
                const std::string name =
                    i < models.front()->model.ligaments.size() ? models.front()->model.ligaments[i].name
                    : i < names.size()                          ? names[i]
                                                                : "ligament " + std::to_string(i + 1);
                s << ", \\\n     keyentry with lines lc rgb '" << colour(static_cast<int>(i)) << "' lw 2 title "
                  << gnuplotQuote(name);
            }
            const CandidateRecord& h = *models.front();
            s << ", \\\n     keyentry with lines lc rgb '#9a9a9a' lw 1.5 title 'contact spheres'"
              << ", \\\n     keyentry with lines lc rgb 'black' lw 2.5 title "
              << gnuplotQuote("highlighted: run " + rows[h.run].id + " #" + std::to_string(h.index)) << "\n";
        }
        s << "unset multiplot\n";
        return s.str();
    };
    return plan;
}

std::vector<double> momentsFor(const Load& load, const StudySummary& summary, std::size_t n) {
    if (summary.moments_Nm.size() == n) return summary.moments_Nm;
    std::vector<double> m(n);
    if (load.steps == static_cast<int>(n))
        for (std::size_t k = 0; k < n; ++k) m[k] = load.momentAt(static_cast<int>(k));
    else
        for (std::size_t k = 0; k < n; ++k) m[k] = static_cast<double>(k);  // should not happen
    return m;
}

// Figs. 3–4 analogues: the reference responses of one geo_mod's accepted models.
FigurePlan responseFigure(const GeoGroup& group, const std::vector<RunRow>& rows,
                          const std::vector<const CandidateRecord*>& sorted, const StudyDescription& study,
                          const StudySummary& summary) {
    FigurePlan plan;
    plan.stem = "responses_geo_" + fileSafe(param(group.geo)) + "mm";
    plan.title = "Figs. 3–4 analogue: reference angular responses, geo_mod ±" +
                 param(group.geo) + " mm";
    plan.caption = "The reference angular responses Δθ(M) of the accepted models of " + group.runList(rows) +
                   " (each from its own rest location; thin lines, one colour per run), with the base model's "
                   "response in black.";
    if (summary.base_response.dtheta_deg.empty()) plan.caption += " The base model's response was not available.";
    plan.width = 960;
    plan.height = 680;
    plan.script = [group, title = plan.title, &rows, &sorted, &study, &summary](FigureWriter& w) {
        std::ostringstream s;
        s << "set title " << gnuplotQuote(title) << " font ',13'\n"
          << "set xlabel 'external flexion moment M [N·m]'\nset ylabel 'angular displacement Δθ [deg]'\n"
          << "set xzeroaxis lt 1 lc rgb '#a0a0a0'\nset yzeroaxis lt 1 lc rgb '#a0a0a0'\n"
          << "set key top left box opaque samplen 2\n";
        std::vector<std::string> clauses, keys;
        std::size_t total = 0;
        for (int r : group.runs) total += acceptedOf(sorted, {r}).size();
        const double op = opacityFor(total);
        for (std::size_t k = 0; k < group.runs.size(); ++k) {
            const int r = group.runs[k];
            const std::vector<const CandidateRecord*> models = acceptedOf(sorted, {r});
            std::ostringstream d;
            int curves = 0;
            for (const CandidateRecord* rec : models) {
                const std::vector<double>& y = rec->reference.dtheta_deg;
                if (y.empty()) continue;
                const std::vector<double> x = momentsFor(rec->model.load, summary, y.size());
                for (std::size_t i = 0; i < y.size(); ++i) d << num(x[i]) << ' ' << num(y[i]) << '\n';
                d << '\n';
                ++curves;
            }
            const std::string c = colour(static_cast<int>(k));
            if (curves > 0)
                clauses.push_back(gnuplotQuote(w.data(d.str())) + " with lines lc rgb '" + translucent(c, op) +
                                  "' lw 1 notitle");
            keys.push_back("keyentry with lines lc rgb '" + c + "' lw 2 title " +
                           gnuplotQuote(rows[r].label() + " (mat ±" + param(rows[r].mat) + " %, m = " +
                                        param(rows[r].m) + "): " + std::to_string(curves) + " models"));
        }
        const std::vector<double>& base = summary.base_response.dtheta_deg;
        if (!base.empty()) {
            const std::vector<double> x = momentsFor(study.base.load, summary, base.size());
            std::ostringstream d;
            for (std::size_t i = 0; i < base.size(); ++i) d << num(x[i]) << ' ' << num(base[i]) << '\n';
            clauses.push_back(gnuplotQuote(w.data(d.str())) +
                              " with linespoints lc rgb 'black' lw 3 pt 7 ps 0.6 title 'base model'");
        }
        if (clauses.empty()) {
            s << "set label 1 'no accepted models' at graph 0.5,0.5 center\nset xrange [-1:1]\nset yrange [-1:1]\n";
            clauses.push_back("NaN notitle");
        }
        s << "plot ";
        bool first = true;
        for (const auto* list : {&clauses, &keys})
            for (const std::string& c : *list) {
                s << (first ? "" : ", \\\n     ") << c;
                first = false;
            }
        s << "\n";
        return s.str();
    };
    return plan;
}

// The distribution of each approach's error, one panel per run, with the paper's values.
FigurePlan errorFigure(const std::vector<RunRow>& rows, const std::vector<std::string>& approaches,
                       const std::vector<const CandidateRecord*>& sorted) {
    FigurePlan plan;
    plan.stem = "errors";
    plan.title = "The distribution of each approach's error";
    plan.caption =
        "Per run, the distribution over the accepted models of each approach's error (the mean over the load steps "
        "of |Δθ_approach − Δθ_reference|, in degrees): box = quartiles, whiskers = 1.5 × IQR, dots = outliers (with fewer "
        "than 4 models gnuplot shows the values themselves); the black disc is our mean (Table 3's avg), the red marks the paper's avg and max where the run matches one "
        "of the paper's.";
    const int n = std::max<int>(1, static_cast<int>(rows.size()));
    const int cols = std::min(n, 2), lines = (n + cols - 1) / cols;
    plan.width = 760 * cols + 40;
    plan.height = 500 * lines + 60;
    plan.script = [rows, approaches, lines, cols, title = plan.title, &sorted](FigureWriter& w) {
        const int k_count = static_cast<int>(approaches.size());
        std::ostringstream s;
        s << "set multiplot layout " << lines << "," << cols << " title "
          << gnuplotQuote(title + " (mean |Δθ − Δθ_ref| over the load steps)") << " font ',14'\n"
          << "set style boxplot outliers pointtype 7\nset style data boxplot\nset boxwidth 0.5\n"
          << "set pointsize 0.5\n"
          << "set xrange [0.4:" << num(k_count + 0.6) << "]\nset yrange [0:*]\n"
          << "set ylabel 'error [deg per load step]'\nset key outside bottom center horizontal samplen 1\n"
          << "set offsets 0, 0, graph 0.04, 0\n"
          << "set xtics nomirror (";
        for (int k = 0; k < k_count; ++k) s << (k ? ", " : "") << gnuplotQuote(ticLabel(approaches[k])) << " " << k + 1;
        s << ")\nset grid noxtics ytics\n";
        for (std::size_t r = 0; r < rows.size(); ++r) {
            const RunRow& row = rows[r];
            const std::vector<const CandidateRecord*> models = acceptedOf(sorted, {static_cast<int>(r)});
            s << "set title " << gnuplotQuote(row.label() + ": " + row.params() + " (" +
                                              std::to_string(models.size()) + " models)")
              << "\n";
            std::ostringstream d;
            int with_errors = 0;
            for (const CandidateRecord* rec : models) {
                if (rec->error_deg.empty()) continue;
                for (int k = 0; k < k_count; ++k)
                    d << (k ? " " : "")
                      << num(k < static_cast<int>(rec->error_deg.size()) ? rec->error_deg[k] : NAN);
                d << '\n';
                ++with_errors;
            }
            if (with_errors == 0) {
                s << "set label 1 'no accepted models' at graph 0.5,0.5 center\nset yrange [0:1]\nset key off\n"
                     "plot NaN notitle\nunset label 1\nset yrange [0:*]\nset key on\n";
                continue;
            }
            std::ostringstream marks;
            for (int k = 0; k < k_count; ++k) {
                const ApproachError* e = findError(row, approaches[k]);
                const int pa = paper::approachIndex(approaches[k]);
                const bool has_paper = row.paper >= 0 && pa >= 0;
                marks << k + 1 << ' ' << num(e ? e->avg_deg : NAN) << ' '
                      << num(has_paper ? paper::kErrorAvg[row.paper][pa] : NAN) << ' '
                      << num(has_paper ? paper::kErrorMax[row.paper][pa] : NAN) << '\n';
            }
            const std::string data = gnuplotQuote(w.data(d.str()));
            const std::string mark_file = gnuplotQuote(w.data(marks.str()));
            s << "plot ";
            for (int k = 0; k < k_count; ++k)
                s << data << " using (" << k + 1 << "):" << k + 1 << " with boxplot lc rgb '" << colour(k)
                  << "' fs solid 0.35 border lc rgb '" << colour(k) << "' notitle, \\\n     ";
            s << mark_file << " using 1:2 with points pt 7 ps 1.3 lc rgb 'black' title 'our mean'";
            if (row.paper >= 0)
                s << ", \\\n     " << mark_file
                  << " using 1:3 with points pt 2 ps 1.8 lw 2 lc rgb '#c00000' title 'paper avg'"
                  << ", \\\n     " << mark_file
                  << " using 1:4 with points pt 8 ps 1.5 lw 2 lc rgb '#c00000' title 'paper max'";
            s << "\n";
        }
        s << "unset multiplot\n";
        return s.str();
    };
    return plan;
}

// ---- the report's text ---------------------------------------------------------------

struct Rejection {
    std::string reason, variant;
    std::map<int, int> per_run;
    int total = 0;
    std::string example;
};

std::vector<Rejection> rejections(const std::vector<const CandidateRecord*>& sorted, const std::vector<RunRow>& rows) {
    std::vector<Rejection> out;
    auto add = [&](const std::string& reason, const std::string& variant, int run, int count,
                   const std::string& example) {
        auto it = std::find_if(out.begin(), out.end(),
                               [&](const Rejection& r) { return r.reason == reason && r.variant == variant; });
        if (it == out.end()) {
            out.push_back({reason, variant, {}, 0, example});
            it = out.end() - 1;
        }
        it->per_run[run] += count;
        it->total += count;
    };
    bool any = false;
    for (const CandidateRecord* r : sorted)
        if (!r->accepted) {
            any = true;
            std::string example;
            if (r->run >= 0 && r->run < static_cast<int>(rows.size()))
                example = "run " + rows[r->run].id + " #" + std::to_string(r->index);
            if (!r->reject_detail.empty()) example += (example.empty() ? "" : ": ") + r->reject_detail;
            if (example.size() > 120) example = example.substr(0, 117) + "...";
            add(r->reject_reason.empty() ? "(no reason given)" : r->reject_reason,
                r->failed_variant.empty() ? kDash : r->failed_variant, r->run, 1, example);
        }
    if (!any)  // no records given: the summary's "reason (variant)" counts
        for (std::size_t run = 0; run < rows.size(); ++run)
            if (rows[run].summary)
                for (const auto& [what, count] : rows[run].summary->rejections)
                    add(what, kDash, static_cast<int>(run), count, "");
    // Grouped by reason (the most frequent first), then by variant (the most frequent first).
    std::map<std::string, int> by_reason;
    for (const Rejection& r : out) by_reason[r.reason] += r.total;
    std::stable_sort(out.begin(), out.end(), [&](const Rejection& a, const Rejection& b) {
        const int ra = by_reason[a.reason], rb = by_reason[b.reason];
        if (ra != rb) return ra > rb;
        if (a.reason != b.reason) return a.reason < b.reason;
        return a.total > b.total;
    });
    return out;
}

std::string successCell(int accepted, int candidates) {
    if (candidates <= 0) return kDash;
    return fixed(100.0 * accepted / candidates, 1) + " %";
}

std::string markdown(const StudyDescription& study, const StudySummary& summary, const std::vector<RunRow>& rows,
                     const std::vector<const CandidateRecord*>& sorted, const std::vector<FigureOutcome>& figures,
                     const GnuplotTerminal& term) {
    std::ostringstream md;
    const std::vector<std::string> ligaments = ligamentList(study, summary);
    const std::vector<std::string> approaches = approachList(study, summary);

    md << "# Prestrain study" << (study.name.empty() ? "" : ": " + study.name) << "\n\n";
    if (!study.source_file.empty()) md << "Study description: `" << study.source_file << "`  \n";
    md << "Base model: " << (study.base.name.empty() ? "(unnamed)" : study.base.name);
    if (!study.base_model_file.empty()) md << " (`" << study.base_model_file << "`)";
    md << ", " << study.base.ligaments.size() << " ligaments, " << study.base.contacts.size()
       << " contact pairs, load " << param(study.base.load.moment_min_Nm) << " to "
       << param(study.base.load.moment_max_Nm) << " N·m in " << study.base.load.steps << " steps  \n";
    std::vector<std::string> perturbed;
    if (study.perturb_geometry) perturbed.push_back("attachments and sphere centres (±geo_mod)");
    if (study.perturb_radii) perturbed.push_back("sphere radii");
    if (study.perturb_materials) perturbed.push_back("A, B and E (±mat_mod)");
    md << "Perturbed: " << (perturbed.empty() ? "nothing" : numberList(perturbed)) << "; "
       << study.random_approaches << " random approaches.\n\n";
    md << "The paper's values are those of Ciszkiwicz, *Analyzing ligament prestrain in a multibody model of an "
          "ankle joint with random sampling* (Tables 1–3, section 3.1). They are shown beside ours only for runs "
          "whose (geo_mod, mat_mod, m) match a run of the paper's Table 1, else “–”. **Our base model is the "
          "project's reconstruction** of the paper's ankle (its published parameters are not available), so our "
          "values are expected to differ from the paper's in magnitude: compare the trends (how prestrain grows with "
          "m and geo_mod, which approach comes closest), not the numbers.\n\n";

    // Table 1.
    md << "## Table 1: runs\n\n"
       << "| id | geo_mod [mm] | mat_mod [%] | m | candidates | accepted | success | paper run |\n"
       << "|---|---|---|---|---|---|---|---|\n";
    for (const RunRow& r : rows) {
        md << "| " << cell(r.id) << " | " << param(r.geo) << " | " << param(r.mat) << " | " << param(r.m) << " | "
           << r.candidates << " | " << r.accepted << " | " << successCell(r.accepted, r.candidates) << " | ";
        if (r.paper >= 0) {
            const paper::Run& p = paper::kRunTable[r.paper];
            md << p.id << " (" << param(p.geo_mod_mm) << ", " << param(p.mat_mod_pct) << ", " << param(p.m) << ")";
        } else {
            md << kDash;
        }
        md << " |\n";
    }
    md << "| **all** | | | | " << summary.candidates << " | " << summary.accepted << " | "
       << successCell(summary.accepted, summary.candidates) << " | paper: " << paper::kTested << " tested, "
       << paper::kAccepted << " accepted, " << successCell(paper::kAccepted, paper::kTested) << " |\n\n"
       << "The paper publishes the candidates and acceptances only in total (2000 tested, 592 accepted, “nearly "
          "30 %”), not per run. A candidate is accepted when its reference and every approach solve at every load "
          "step.\n\n";

    // Table 2.
    md << "## Table 2: prestrain at the rest location [%]\n\n"
       << "Average/maximal prestrain of each ligament over the accepted models of each run (a slack ligament counts "
          "as 0 % in the average); *slack* is the share of the accepted models in which the ligament is slack at "
          "its rest location.\n\n";
    md << "| id | |";
    for (const std::string& l : ligaments) md << " " << cell(l) << " [%] |";
    md << "\n|---|---|";
    for (std::size_t i = 0; i < ligaments.size(); ++i) md << "---|";
    md << "\n";
    for (const RunRow& r : rows) {
        md << "| " << cell(r.id) << " | ours mean/max |";
        for (const std::string& l : ligaments) {
            const LigamentPrestrain* p = r.accepted > 0 ? findPrestrain(r, l) : nullptr;
            md << " " << (p ? fixed(p->mean_pct, 2) + "/" + fixed(p->max_pct, 2) : kDash) << " |";
        }
        md << "\n| | ours slack |";
        for (const std::string& l : ligaments) {
            const LigamentPrestrain* p = r.accepted > 0 ? findPrestrain(r, l) : nullptr;
            md << " " << (p ? fixed(100 * p->slack_share, 0) + " %" : kDash) << " |";
        }
        md << "\n| | paper mean/max |";
        for (const std::string& l : ligaments) {
            const int pl = paper::ligamentIndex(l);
            md << " "
               << (r.paper >= 0 && pl >= 0 ? fixed(paper::kPrestrainMean[r.paper][pl], 1) + "/" +
                                                 fixed(paper::kPrestrainMax[r.paper][pl], 1)
                                           : kDash)
               << " |";
        }
        md << "\n";
    }
    md << "\n";

    // Table 3.
    md << "## Table 3: error of the prestrain approaches [deg]\n\n"
       << "Each approach's error on a model is the mean over the load steps of |Δθ_approach − Δθ_reference|, each "
          "Δθ from the variant's own rest location; *avg*/*max* are over the accepted models of the run.\n\n";
    md << "| id | |";
    for (const std::string& a : approaches) md << " " << cell(a) << " [deg] |";
    md << "\n|---|---|";
    for (std::size_t i = 0; i < approaches.size(); ++i) md << "---|";
    md << "\n";
    for (const RunRow& r : rows) {
        for (int which = 0; which < 4; ++which) {
            static const char* const kLabels[] = {"ours avg", "ours max", "paper avg", "paper max"};
            md << (which == 0 ? "| " + cell(r.id) + " | " : std::string("| | ")) << kLabels[which] << " |";
            for (const std::string& a : approaches) {
                std::string v = kDash;
                if (which < 2) {
                    const ApproachError* e = r.accepted > 0 ? findError(r, a) : nullptr;
                    if (e) v = fixed(which == 0 ? e->avg_deg : e->max_deg, 2);
                } else {
                    const int pa = paper::approachIndex(a);
                    if (r.paper >= 0 && pa >= 0)
                        v = fixed(which == 2 ? paper::kErrorAvg[r.paper][pa] : paper::kErrorMax[r.paper][pa], 2);
                }
                md << " " << v << " |";
            }
            md << "\n";
        }
    }
    md << "\n";

    // The paper's findings, checked on ours: which approach comes closest and which is worst.
    std::ostringstream findings;
    for (const RunRow& r : rows) {
        if (r.accepted <= 0) continue;
        const ApproachError *best = nullptr, *worst = nullptr;
        for (const std::string& a : approaches)
            if (const ApproachError* e = findError(r, a); e && std::isfinite(e->avg_deg)) {
                if (!best || e->avg_deg < best->avg_deg) best = e;
                if (!worst || e->avg_deg > worst->avg_deg) worst = e;
            }
        if (!best) continue;
        findings << "- run " << r.id << ": closest on average *" << best->approach << "* (" << fixed(best->avg_deg, 2)
                 << "°), farthest *" << worst->approach << "* (" << fixed(worst->avg_deg, 2) << "°)";
        if (r.paper >= 0) {
            int pb = 0, pw = 0;
            for (int k = 1; k < paper::kApproaches; ++k) {
                if (paper::kErrorAvg[r.paper][k] < paper::kErrorAvg[r.paper][pb]) pb = k;
                if (paper::kErrorAvg[r.paper][k] > paper::kErrorAvg[r.paper][pw]) pw = k;
            }
            findings << "; paper: closest *" << paper::kApproachNames[pb] << "* ("
                     << fixed(paper::kErrorAvg[r.paper][pb], 2) << "°), farthest *" << paper::kApproachNames[pw]
                     << "* (" << fixed(paper::kErrorAvg[r.paper][pw], 2) << "°)";
        }
        findings << "\n";
    }
    if (!findings.str().empty())
        md << "The paper finds 2 % shortening the worst approach in every run and the random approaches roughly "
              "comparable to strain-free. Here:\n\n"
           << findings.str() << "\n";

    // Rejections.
    md << "## Rejections\n\n";
    const std::vector<Rejection> rej = rejections(sorted, rows);
    if (rej.empty()) {
        md << "No candidate was rejected.\n\n";
    } else {
        md << "Candidates rejected, by reason and by the variant that failed first (*reference* = the candidate's "
              "own slack lengths; *geometry* = an invalid perturbed model).\n\n"
           << "| reason | variant |";
        for (const RunRow& r : rows) md << " run " << cell(r.id) << " |";
        md << " all | example |\n|---|---|";
        for (std::size_t i = 0; i < rows.size(); ++i) md << "---|";
        md << "---|---|\n";
        for (const Rejection& x : rej) {
            md << "| " << cell(x.reason) << " | " << cell(x.variant) << " |";
            for (std::size_t i = 0; i < rows.size(); ++i) {
                const auto it = x.per_run.find(static_cast<int>(i));
                md << " " << (it == x.per_run.end() ? 0 : it->second) << " |";
            }
            md << " " << x.total << " | " << cell(x.example) << " |\n";
        }
        md << "\n";
    }

    // Figures.
    md << "## Figures\n\n";
    if (!term.available) {
        md << "> **Figures were skipped:** " << term.why_not
           << ". They are drawn with gnuplot (Debian package `gnuplot-nox`, installed by `./install-deps.sh`); "
              "install it and write the report again to get them. The tables above are complete.\n\n";
    } else {
        for (const FigureOutcome& f : figures) {
            md << "### " << f.title << "\n\n";
            if (f.drawn) md << "![" << f.title << "](" << f.file << ")\n\n" << f.caption << "\n\n";
            else {
                md << "> **This figure could not be drawn:** " << cell(f.why_not) << "\n\n";
                if (!f.details.empty()) md << "```\n" << f.details << "\n```\n\n";
            }
        }
        md << "Drawn with gnuplot " << term.version << " (terminal " << term.name << ").\n";
    }
    return md.str();
}

}  // namespace

void writeStudyReport(const StudyDescription& study, const std::vector<CandidateRecord>& records,
                      const StudySummary& summary, const std::string& dir) {
    makeDirectories(dir);
    const std::string fig_dir = dir + "/figures";
    makeDirectories(fig_dir);

    const std::vector<RunRow> rows = runRows(study, summary);
    std::vector<const CandidateRecord*> sorted;
    for (const CandidateRecord& r : records)
        if (r.run >= 0 && r.run < static_cast<int>(rows.size())) sorted.push_back(&r);
    std::stable_sort(sorted.begin(), sorted.end(), [](const CandidateRecord* a, const CandidateRecord* b) {
        return a->run != b->run ? a->run < b->run : a->index < b->index;
    });
    const std::vector<GeoGroup> groups = geoGroups(rows);
    const std::vector<std::string> approaches = approachList(study, summary);

    std::vector<FigurePlan> plans;
    plans.push_back(geometryFigure(groups, rows, sorted, study));
    for (std::size_t g = 0; g < groups.size(); ++g)
        plans.push_back(responseFigure(groups[g], rows, sorted, study, summary));
    plans.push_back(errorFigure(rows, approaches, sorted));

    const GnuplotTerminal term = probeGnuplot(fig_dir);
    std::vector<FigureOutcome> figures;
    if (term.available) {
        FigureWriter writer(fig_dir, term);
        for (const FigurePlan& plan : plans) {
            figures.push_back(writer.draw(plan));
            // A figure of the other format left by an earlier report would now be stale.
            const std::string other = fig_dir + "/" + plan.stem + (term.extension == ".png" ? ".svg" : ".png");
            ::unlink(other.c_str());
        }
    } else {
        for (const FigurePlan& plan : plans)
            for (const char* ext : {".png", ".svg"}) ::unlink((fig_dir + "/" + plan.stem + ext).c_str());
    }

    writeFileAtomically(dir + "/report.md", markdown(study, summary, rows, sorted, figures, term));
}

}  // namespace ankle
