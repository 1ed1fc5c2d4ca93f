#include "app/report/statistics_figures.h"
#include "app/report/response_axes.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/report/figure_style.h"

namespace ankle::report {
namespace {

std::vector<std::string> namesOf(const RunRow& r) {
    std::vector<std::string> out;
    if (r.summary)
        for (const ApproachError& e : r.summary->errors) out.push_back(e.approach);
    return out;
}

// The approaches over all runs, first seen first (runs may in principle differ).
std::vector<std::string> allNames(const std::vector<RunRow>& rows) {
    std::vector<std::string> out;
    for (const RunRow& r : rows)
        for (const std::string& n : namesOf(r))
            if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
    return out;
}

std::string xtics(const std::vector<std::string>& labels, int first) {
    std::ostringstream s;
    s << "(";
    for (std::size_t k = 0; k < labels.size(); ++k)
        s << (k ? ", " : "") << gnuplotQuote(ticLabel(labels[k])) << " " << static_cast<int>(k) + first;
    s << ")";
    return s.str();
}

FigurePlan meanIntervalFigure(const std::vector<RunRow>& rows) {
    FigurePlan plan;
    plan.stem = "mean_error_intervals";
    plan.title = "Each approach's mean error with its 95 % interval, per run";
    plan.caption =
        "Per run, each approach's mean error over the accepted models (Table 3's avg) with its 95 % bootstrap "
        "percentile interval (10,000 resamples of the models).";
    plan.width = 1000;
    plan.height = 600;
    const std::vector<std::string> names = allNames(rows);
    plan.script = [rows, names, title = plan.title](FigureWriter& w) {
        std::ostringstream s;
        const int k_count = static_cast<int>(names.size());
        const double width = 0.8 / std::max(1, k_count);
        s << "set title " << gnuplotQuote(title) << "\nset ylabel 'mean error [" << responseAxes(rows).unit
          << " per load step]'\n"
          << "set xrange [0.4:" << num(rows.size() + 0.6) << "]\nset yrange [0:*]\nset grid ytics\n"
          << "set key outside bottom center horizontal\nset pointsize 1.2\n";
        std::vector<std::string> labels;
        for (const RunRow& r : rows) labels.push_back(r.label());
        s << "set xtics nomirror " << xtics(labels, 1) << "\n";
        std::vector<std::string> files;
        int points = 0;
        for (int k = 0; k < k_count; ++k) {
            std::ostringstream d;
            for (std::size_t r = 0; r < rows.size(); ++r) {
                const ApproachError* e = findError(rows[r], names[k]);
                if (!e || !std::isfinite(e->avg)) continue;
                ++points;
                d << num(r + 1 - 0.4 + width * (k + 0.5)) << ' ' << num(e->avg) << ' ' << num(e->ci95_lo) << ' '
                  << num(e->ci95_hi) << '\n';
            }
            files.push_back(w.data(d.str()));
        }
        if (points == 0) {  // no accepted model in any run: an empty figure needs a fixed range
            s << "set yrange [0:1]\nset label 1 'no accepted models' at graph 0.5,0.5 center\nplot NaN notitle\n";
            return s.str();
        }
        s << "plot ";
        for (int k = 0; k < k_count; ++k)
            s << (k ? ", \\\n     " : "") << gnuplotQuote(files[k])
              << " using 1:2:3:4 with yerrorbars pt 7 lw 2 lc rgb '" << colour(k) << "' title "
              << gnuplotQuote(names[k]);
        if (k_count == 0) s << "NaN notitle";
        s << "\n";
        return s.str();
    };
    return plan;
}

FigurePlan winRateFigure(const std::vector<RunRow>& rows) {
    FigurePlan plan;
    plan.stem = "win_rates";
    plan.title = "Win rates: how often the row's approach is closer than the column's";
    plan.caption =
        "Per run, the share of accepted models on which the approach of the row has a smaller error than the "
        "approach of the column (summary.json's a_better_share); a row and its column need not add up to 100 % "
        "where errors tie.";
    const PanelGrid grid(rows.size());
    plan.width = grid.width(620);
    plan.height = grid.height(560);
    plan.script = [rows, grid, title = plan.title](FigureWriter& w) {
        std::ostringstream s;
        s << grid.multiplot(title, 13)
          << "set cbrange [0:100]\nset cblabel 'row closer [%]'\nset palette defined (0 '#2166ac', 50 '#f7f7f7', "
             "100 '#b2182b')\nset size ratio -1\nunset key\nset tics nomirror\n";
        for (const RunRow& r : rows) {
            const std::vector<std::string> names = namesOf(r);
            const int k = static_cast<int>(names.size());
            std::vector<std::vector<double>> m(k, std::vector<double>(k, NAN));
            if (r.summary)
                for (const PairComparison& c : r.summary->comparisons) {
                    const auto ia = std::find(names.begin(), names.end(), c.a) - names.begin();
                    const auto ib = std::find(names.begin(), names.end(), c.b) - names.begin();
                    if (ia >= k || ib >= k) continue;
                    m[ia][ib] = 100 * c.a_better_share;
                    m[ib][ia] = 100 * c.b_better_share;
                }
            std::ostringstream d;
            for (int i = 0; i < k; ++i)
                for (int j = 0; j < k; ++j)  // the diagonal neutral and unlabelled (a NaN breaks the image grid)
                    d << j << ' ' << i << ' ' << num(i == j || !std::isfinite(m[i][j]) ? 50.0 : m[i][j]) << ' '
                      << (i == j || !std::isfinite(m[i][j]) ? std::string("\"\"") : "\"" + fixed(m[i][j], 0) + "\"")
                      << '\n';
            s << "set title " << gnuplotQuote(r.label() + ": " + r.params()) << "\n";
            if (k < 2) {  // gnuplot needs fixed ranges to draw an empty panel
                s << "set xrange [0:1]\nset yrange [0:1]\nset xtics ()\nset ytics ()\n"
                  << "set label 1 'nothing to compare' at graph 0.5,0.5 center\nplot NaN notitle\nunset label 1\n";
                continue;
            }
            s << "set xrange [-0.5:" << num(k - 0.5) << "]\nset yrange [" << num(k - 0.5) << ":-0.5]\n"
              << "set xtics rotate by 30 right " << xtics(names, 0) << "\nset ytics " << xtics(names, 0) << "\n";
            const std::string f = gnuplotQuote(w.data(d.str()));
            s << "plot " << f << " using 1:2:3 with image, " << f << " using 1:2:4 with labels font ',11'\n";
            // One colour scale is enough (every cell is labelled), and cairo's colour box
            // costs gnuplot more than the panel.
            s << "unset colorbox\n";
        }
        s << "unset multiplot\n";
        return s.str();
    };
    return plan;
}

FigurePlan convergenceFigure(const std::vector<RunRow>& rows, const std::vector<const CandidateRecord*>& sorted) {
    FigurePlan plan;
    plan.stem = "convergence";
    plan.title = "Convergence: running mean errors with their 95 % intervals";
    plan.caption =
        "Per run, each approach's mean error over the first n accepted models (in candidate order) against n, with "
        "the normal-theory 95 % interval mean ± 1.96 s/√n as a band (the final intervals of Table 3 are the "
        "bootstrap ones; at these n the two agree closely).";
    const PanelGrid grid(rows.size());
    plan.width = grid.width(760);
    plan.height = grid.height(480);
    plan.script = [rows, grid, title = plan.title, &sorted](FigureWriter& w) {
        std::ostringstream s;
        s << grid.multiplot(title, 13) << "set xlabel 'accepted models n'\nset ylabel 'mean error ["
          << responseAxes(rows).unit << " per load step]'\nset grid\n"
          << "set key outside bottom center horizontal samplen 2\nset style fill transparent solid 0.2 noborder\n"
          << "set yrange [0:*]\n";
        for (std::size_t r = 0; r < rows.size(); ++r) {
            const std::vector<std::string> names = namesOf(rows[r]);
            s << "set title " << gnuplotQuote(rows[r].label() + ": " + rows[r].params()) << "\n";
            std::vector<std::string> files;
            // Every accepted model's errors (the summary's: the records may be a sample).
            std::vector<std::vector<double>> storage;
            const std::vector<std::vector<double>>& errors =
                runErrors(rows[r], sorted, static_cast<int>(r), names.size(), storage);
            for (std::size_t k = 0; k < names.size(); ++k) {
                std::ostringstream d;
                double sum = 0, sum2 = 0;
                int count = 0;
                const std::size_t models = errors[k].size();
                // About 200 points a curve: the figure's look, at a fraction of gnuplot's time.
                const int step = std::max<int>(1, static_cast<int>(models) / 200);
                for (const double e : errors[k]) {
                    if (std::isnan(e)) continue;  // a record without this approach's error
                    sum += e;
                    sum2 += e * e;
                    ++count;
                    const double mean = sum / count;
                    const double var = count > 1 ? std::max(0.0, (sum2 - count * mean * mean) / (count - 1)) : 0.0;
                    const double half = count > 1 ? 1.96 * std::sqrt(var / count) : 0.0;
                    if (count % step == 0 || count == static_cast<int>(models))
                        d << count << ' ' << num(mean) << ' ' << num(mean - half) << ' ' << num(mean + half) << '\n';
                }
                files.push_back(count > 0 ? w.data(d.str()) : "");
            }
            const bool empty = std::all_of(files.begin(), files.end(), [](const std::string& f) { return f.empty(); });
            s << (empty
                      ? "set xrange [0:1]\nset yrange [0:1]\nset label 1 'no accepted models' at graph 0.5,0.5 center\n"
                      : "set xrange [*:*]\nset yrange [0:*]\nunset label 1\n");
            s << "plot ";
            bool first = true;
            for (std::size_t k = 0; k < names.size(); ++k) {
                if (files[k].empty()) continue;
                const std::string f = gnuplotQuote(files[k]);
                s << (first ? "" : ", \\\n     ") << f << " using 1:3:4 with filledcurves lc rgb '"
                  << colour(static_cast<int>(k)) << "' notitle, \\\n     " << f << " using 1:2 with lines lw 2 lc rgb '"
                  << colour(static_cast<int>(k)) << "' title " << gnuplotQuote(names[k]);
                first = false;
            }
            if (first) s << "NaN notitle";
            s << "\n";
        }
        s << "unset multiplot\n";
        return s.str();
    };
    return plan;
}

}  // namespace

std::vector<FigurePlan> statisticsFigurePlans(const std::vector<RunRow>& rows,
                                              const std::vector<const CandidateRecord*>& sorted) {
    return {meanIntervalFigure(rows), winRateFigure(rows), convergenceFigure(rows, sorted)};
}

}  // namespace ankle::report
