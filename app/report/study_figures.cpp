#include "app/report/study_figures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "app/report/figure_style.h"
#include "app/report/paper_values.h"

namespace ankle::report {
namespace {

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
          // More than the paper's five approaches would overlap their names: slant them.
          << "set xtics nomirror " << (k_count > 5 ? "rotate by 25 right " : "") << "(";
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

}  // namespace

std::vector<FigurePlan> studyFigurePlans(const StudyDescription& study, const StudySummary& summary,
                                         const std::vector<RunRow>& rows,
                                         const std::vector<const CandidateRecord*>& sorted) {
    const std::vector<GeoGroup> groups = geoGroups(rows);
    std::vector<FigurePlan> plans;
    plans.push_back(geometryFigure(groups, rows, sorted, study));
    for (const GeoGroup& group : groups) plans.push_back(responseFigure(group, rows, sorted, study, summary));
    plans.push_back(errorFigure(rows, approachList(study, summary), sorted));
    return plans;
}

}  // namespace ankle::report
