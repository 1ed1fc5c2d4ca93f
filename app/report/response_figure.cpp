#include "app/report/response_figure.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/report/drawn_sample.h"
#include "app/report/fan_statistics.h"
#include "app/report/figure_style.h"
#include "app/report/report_format.h"
#include "app/report/response_axes.h"
#include "description/response_quantity.h"

namespace ankle::report {
namespace {

// The ranges of every panel's curves.
struct Range {
    double y0 = 1e300, y1 = -1e300, x0 = 1e300, x1 = -1e300;
    void extend(double x, double y) {
        if (!std::isfinite(x) || !std::isfinite(y)) return;
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
};

// One run's accepted models with a reference curve, their bands and the load steps' moments.
struct Panel {
    std::vector<const CandidateRecord*> models;
    CurveBands bands;
    std::vector<double> x;
};

Panel panelOf(int run, const std::vector<const CandidateRecord*>& sorted, const StudyDescription& study,
              const StudySummary& summary, Range& range) {
    Panel p;
    std::vector<const std::vector<double>*> curves;
    std::size_t steps = 0;
    for (const CandidateRecord* rec : acceptedOf(sorted, {run}))
        if (!rec->reference().curve.response.empty()) {
            p.models.push_back(rec);
            curves.push_back(&rec->reference().curve.response);
            steps = std::max(steps, rec->reference().curve.response.size());
        }
    p.bands = curveBands(curves, steps);
    p.x = momentsFor(study.base.load, summary, steps);
    for (std::size_t i = 0; i < steps; ++i)
        range.extend(p.x[i], p.bands.at[i][0]), range.extend(p.x[i], p.bands.at[i][4]);
    for (std::size_t j : evenSample(p.models.size(), kDrawnSample)) {
        const std::vector<double>& y = p.models[j]->reference().curve.response;
        for (std::size_t i = 0; i < y.size(); ++i) range.extend(p.x[i], y[i]);
    }
    return p;
}

// The bands, the sample and the median of a panel's models, in colour `c`.
std::vector<std::string> modelClauses(FigureWriter& w, const Panel& p, const std::string& c, std::size_t accepted) {
    std::ostringstream bands, sample;
    for (std::size_t i = 0; i < p.bands.at.size(); ++i) {
        bands << num(p.x[i]);
        for (double q : p.bands.at[i]) bands << ' ' << num(q);
        bands << '\n';
    }
    const std::vector<std::size_t> drawn = evenSample(p.models.size(), kDrawnSample);
    for (std::size_t j : drawn) {
        const std::vector<double>& y = p.models[j]->reference().curve.response;
        for (std::size_t i = 0; i < y.size(); ++i) sample << num(p.x[i]) << ' ' << num(y[i]) << '\n';
        sample << '\n';
    }
    const std::string b = gnuplotQuote(w.data(bands.str()));
    return {b + " using 1:2:6 with filledcurves fc rgb '" + c +
                "' fs transparent solid 0.18 noborder title '90 % of the models'",
            b + " using 1:3:5 with filledcurves fc rgb '" + c +
                "' fs transparent solid 0.35 noborder title '50 % of the models'",
            gnuplotQuote(w.data(sample.str())) + " with lines lc rgb '" + translucent(c, 0.35) + "' lw 0.7 title " +
                gnuplotQuote("models (" + sampleNote(drawn.size(), accepted) + ")"),
            b + " using 1:4 with lines lc rgb '" + c + "' lw 3 title 'median'"};
}

// The axes' settings over every panel's curves and the base model's.
std::string axesLines(const std::string& title, int panels, const Range& range, const ResponseAxes& axes) {
    std::ostringstream s;
    s << "set multiplot layout 1," << panels << " title " << gnuplotQuote(title) << " font ',14'\n"
      << "set xlabel " << gnuplotQuote(axes.load_label) << "\nset ylabel " << gnuplotQuote(axes.response_label) << "\n"
      << "set xzeroaxis lt 1 lc rgb '#a0a0a0'\nset yzeroaxis lt 1 lc rgb '#a0a0a0'\n"
      << "set key top left box opaque samplen 2 font ',10'\n";
    if (range.x0 <= range.x1) {
        const double pad = 0.04 * (range.y1 - range.y0) + 0.1;
        s << "set xrange [" << num(range.x0) << ":" << num(range.x1) << "]\nset yrange [" << num(range.y0 - pad) << ":"
          << num(range.y1 + pad) << "]\n";
    } else {
        s << "set xrange [-1:1]\nset yrange [-1:1]\n";
    }
    return s.str();
}

std::string responseScript(FigureWriter& w, const std::string& title, int panels, const GeoGroup& group,
                           const std::vector<RunRow>& rows, const std::vector<const CandidateRecord*>& sorted,
                           const StudyDescription& study, const StudySummary& summary) {
    Range range;
    const std::vector<double>& base = summary.base_response.response;
    const std::vector<double> base_x = momentsFor(study.base.load, summary, base.size());
    for (std::size_t i = 0; i < base.size(); ++i) range.extend(base_x[i], base[i]);
    std::vector<Panel> per_run;
    for (int r : group.runs) per_run.push_back(panelOf(r, sorted, study, summary, range));
    std::ostringstream s;
    s << axesLines(title, panels, range, responseAxes(sweepResponse(study.base)));
    std::string base_clause;
    if (!base.empty()) {
        std::ostringstream d;
        for (std::size_t i = 0; i < base.size(); ++i) d << num(base_x[i]) << ' ' << num(base[i]) << '\n';
        base_clause =
            gnuplotQuote(w.data(d.str())) + " with linespoints lc rgb 'black' lw 2.5 pt 7 ps 0.5 title 'base model'";
    }
    for (std::size_t k = 0; k < group.runs.size(); ++k) {
        const int r = group.runs[k];
        const Panel& p = per_run[k];
        const std::size_t accepted = acceptedCount(rows, {r}, p.models.size());
        s << "set title "
          << gnuplotQuote(rows[r].label() + ": mat ±" + param(rows[r].mat) + " %, m = " + param(rows[r].m) + " (" +
                          std::to_string(accepted) + " models)")
          << "\n";
        std::vector<std::string> clauses;
        if (!p.models.empty()) clauses = modelClauses(w, p, colour(static_cast<int>(k)), accepted);
        else s << "set label 1 'no accepted models' at graph 0.5,0.5 center\n";
        if (!base_clause.empty()) clauses.push_back(base_clause);
        if (clauses.empty()) clauses.push_back("NaN notitle");
        s << "plot ";
        for (std::size_t i = 0; i < clauses.size(); ++i) s << (i ? ", \\\n     " : "") << clauses[i];
        s << "\n";
        if (p.models.empty()) s << "unset label 1\n";
    }
    s << "unset multiplot\n";
    return s.str();
}

}  // namespace

// Figs. 3–4 analogues: the 90 % and 50 % bands and the median over all of a run's models,
// an even sample drawn, and the base model on top.
FigurePlan responseFigure(const GeoGroup& group, const std::vector<RunRow>& rows,
                          const std::vector<const CandidateRecord*>& sorted, const StudyDescription& study,
                          const StudySummary& summary) {
    FigurePlan plan;
    plan.stem = "responses_geo_" + fileSafe(param(group.geo)) + "mm";
    const ResponseAxes axes = responseAxes(sweepResponse(study.base));
    plan.title = "Figs. 3–4 analogue: reference " + axes.responses + ", geo_mod ±" + param(group.geo) + " mm";
    plan.caption = "The reference " + axes.responses + " " + axes.symbol + "(" + axes.load_symbol +
                   ") of the accepted models of " + group.runList(rows) +
                   ", each from its own rest location, one panel per run: the shaded bands hold 90 % and 50 % of "
                   "the models at each load step (5–95 % and 25–75 % quantiles), the thick line is their median, "
                   "thin lines are an evenly spread sample of at most " +
                   std::to_string(kDrawnSample) + " models, and the base model's response is in black.";
    plan.caption += sampledNote(rows, sorted);
    if (summary.base_response.response.empty()) plan.caption += " The base model's response was not available.";
    const int panels = std::max<int>(1, static_cast<int>(group.runs.size()));
    plan.width = 100 + 620 * panels;
    plan.height = 640;
    plan.script = [group, panels, title = plan.title, &rows, &sorted, &study, &summary](FigureWriter& w) {
        return responseScript(w, title, panels, group, rows, sorted, study, summary);
    };
    return plan;
}

}  // namespace ankle::report
