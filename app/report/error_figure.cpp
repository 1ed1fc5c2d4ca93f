#include "app/report/error_figure.h"
#include "app/report/response_axes.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/report/fan_statistics.h"
#include "app/report/figure_style.h"
#include "app/report/paper_values.h"
#include "app/report/report_format.h"

namespace ankle::report {
namespace {

// At most this many outliers are drawn per box, the farthest from it.
constexpr std::size_t kDrawnOutliers = 60;

// The axes and the approaches' tics and colours, common to every panel.
std::string axesLines(const std::string& title, const PanelGrid& grid, const std::vector<std::string>& approaches,
                      const ResponseAxes& axes) {
    const int k_count = static_cast<int>(approaches.size());
    std::ostringstream s;
    s << grid.multiplot(title + " (mean |" + axes.symbol + " − " + axes.symbol + "_ref| over the load steps)", 14)
      << "set boxwidth 0.5\nset pointsize 0.5\n"
      << "set xrange [0.4:" << num(k_count + 0.6) << "]\nset yrange [0:*]\n"
      << "set ylabel 'error [" << axes.unit << " per load step]'\nset key outside bottom center horizontal samplen 1\n"
      << "set offsets 0, 0, graph 0.04, 0\n"
      // More than the paper's five approaches would overlap their names: slant them.
      << "set xtics nomirror " << (k_count > 5 ? "rotate by 25 right " : "") << "(";
    for (int k = 0; k < k_count; ++k) s << (k ? ", " : "") << gnuplotQuote(ticLabel(approaches[k])) << " " << k + 1;
    s << ")\nset grid noxtics ytics\n";
    // Linetype k + 1 is approach k's colour, picked by `lc variable` from the x column.
    for (int k = 0; k < k_count; ++k) s << "set linetype " << k + 1 << " lc rgb '" << colour(k) << "'\n";
    return s.str();
}

// One run's panel: per approach its box (x, q1, whisker low, whisker high, q3, median) and
// its outliers, our mean and the paper's avg and max.
std::string runPanel(FigureWriter& w, const RunRow& row, int r, const std::vector<std::string>& approaches,
                     const std::vector<const CandidateRecord*>& sorted) {
    const int k_count = static_cast<int>(approaches.size());
    std::ostringstream s;
    s << "set title "
      << gnuplotQuote(row.label() + ": " + row.params() + " (" + std::to_string(row.accepted) + " models)") << "\n";
    std::vector<std::vector<double>> storage;
    const std::vector<std::vector<double>>& errors =
        runErrors(row, sorted, r, static_cast<std::size_t>(k_count), storage);
    if ((k_count > 0 ? errors[0].size() : 0) == 0) {
        s << "set label 1 'no accepted models' at graph 0.5,0.5 center\nset yrange [0:1]\nset key off\n"
             "plot NaN notitle\nunset label 1\nset yrange [0:*]\nset key on\n";
        return s.str();
    }
    std::ostringstream boxes, dots, marks;
    for (int k = 0; k < k_count; ++k) appendBox(boxes, dots, k + 1, errors[k], kDrawnOutliers);
    for (int k = 0; k < k_count; ++k) {
        const ApproachError* e = findError(row, approaches[k]);
        const int pa = paper::approachIndex(approaches[k]);
        const bool has_paper = row.paper >= 0 && pa >= 0;
        marks << k + 1 << ' ' << num(e ? e->avg : NAN) << ' ' << num(has_paper ? paper::kErrorAvg[row.paper][pa] : NAN)
              << ' ' << num(has_paper ? paper::kErrorMax[row.paper][pa] : NAN) << '\n';
    }
    const std::string box_file = gnuplotQuote(w.data(boxes.str().empty() ? "0 NaN NaN NaN NaN NaN\n" : boxes.str()));
    const std::string dot_file = gnuplotQuote(w.data(dots.str().empty() ? "0 NaN\n" : dots.str()));
    const std::string mark_file = gnuplotQuote(w.data(marks.str()));
    // One colour per approach: the box file's first column picks it.
    s << "plot " << box_file << " using 1:2:3:4:5:(int($1)) with candlesticks whiskerbars lc variable "
      << "fs solid 0.35 notitle, \\\n     " << box_file
      << " using 1:6:6:6:6:(int($1)) with candlesticks lw 2 lc variable notitle, \\\n     " << dot_file
      << " using 1:2:(int($1)) with points pt 7 lc variable notitle, \\\n     " << mark_file
      << " using 1:2 with points pt 7 ps 1.3 lc rgb 'black' title 'our mean'";
    if (row.paper >= 0)
        s << ", \\\n     " << mark_file << " using 1:3 with points pt 2 ps 1.8 lw 2 lc rgb '#c00000' title 'paper avg'"
          << ", \\\n     " << mark_file << " using 1:4 with points pt 8 ps 1.5 lw 2 lc rgb '#c00000' title 'paper max'";
    s << "\n";
    return s.str();
}

}  // namespace

FigurePlan errorFigure(const std::vector<RunRow>& rows, const std::vector<std::string>& approaches,
                       const std::vector<const CandidateRecord*>& sorted) {
    FigurePlan plan;
    plan.stem = "errors";
    plan.title = "The distribution of each approach's error";
    const ResponseAxes axes = responseAxes(rows);
    plan.caption =
        "Per run, the distribution over the accepted models of each approach's error (the mean over the load steps "
        "of |" +
        axes.symbol + "_approach − " + axes.symbol + "_reference|, in " + axes.unit_word +
        "): box = quartiles with the median, whiskers = the most extreme "
        "values within 1.5 × IQR of the box, dots = outliers (at most " +
        std::to_string(kDrawnOutliers) +
        " per box, the farthest; with fewer than 4 models the values themselves); the black disc is our mean "
        "(Table 3's avg), the red marks the paper's avg and max where the run matches one of the paper's.";
    const PanelGrid grid(rows.size());
    plan.width = grid.width(760);
    plan.height = grid.height(500);
    plan.script = [rows, approaches, grid, axes, title = plan.title, &sorted](FigureWriter& w) {
        std::string s = axesLines(title, grid, approaches, axes);
        for (std::size_t r = 0; r < rows.size(); ++r)
            s += runPanel(w, rows[r], static_cast<int>(r), approaches, sorted);
        return s + "unset multiplot\n";
    };
    return plan;
}

}  // namespace ankle::report
