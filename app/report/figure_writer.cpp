#include "app/report/figure_writer.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "app/common/output_files.h"
#include "app/report/report_format.h"

namespace ankle::report {
namespace {

std::string commonStyle() {
    return "set grid lc rgb '#e0e0e0' lt 1\n"
           "set border lc rgb '#404040'\n"
           "set datafile missing 'NaN'\n";
}

}  // namespace

std::string FigureWriter::data(const std::string& content) {
    // The figure's stem in the name: figures are drawn concurrently, each with its writer.
    const std::string path =
        dir_ + "/.data." + std::to_string(::getpid()) + "." + stem_ + "." + std::to_string(counter_++) + ".dat";
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << content;
    out.close();
    if (!out) data_error_ = path + ": cannot write";
    pending_.push_back(path);
    return path;
}

FigureOutcome FigureWriter::draw(const FigurePlan& plan) {
    FigureOutcome outcome{"figures/" + plan.stem + term_.extension, plan.title, plan.caption, false, {}, {}};
    const std::string final_path = dir_ + "/" + plan.stem + term_.extension;
    // gnuplot writes a scratch image; only a complete one is copied into place.
    const std::string scratch_path =
        dir_ + "/.gnuplot." + plan.stem + "." + std::to_string(::getpid()) + term_.extension;
    data_error_.clear();
    stem_ = plan.stem;
    std::string script;
    try {
        script = gnuplotTerminalLines(term_, plan.width, plan.height, scratch_path) + commonStyle() +
                 plan.script(*this) + "unset output\n";
    } catch (const std::exception& e) {
        data_error_ = e.what();
    }
    if (data_error_.empty()) {
        const GnuplotRun run =
            runGnuplot(script, dir_ + "/.gnuplot." + plan.stem + "." + std::to_string(::getpid()) + ".log");
        std::ifstream in(scratch_path, std::ios::binary);
        const std::string image((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (!run.ok) {
            outcome.why_not = run.error;
            outcome.details = lastLines(run.output, 12);
        } else if (image.empty()) {
            outcome.why_not = "gnuplot wrote no image";
        } else {
            try {
                writeFileAtomically(final_path, image);
                outcome.drawn = true;
            } catch (const std::exception& e) {
                outcome.why_not = e.what();
            }
        }
    } else {
        outcome.why_not = data_error_;
    }
    for (const std::string& p : pending_) ::unlink(p.c_str());
    pending_.clear();
    ::unlink(scratch_path.c_str());
    if (!outcome.drawn) ::unlink(final_path.c_str());  // no stale figure from an earlier report
    return outcome;
}

}  // namespace ankle::report
