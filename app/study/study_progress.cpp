#include "app/study/study_progress.h"

#include <unistd.h>

namespace ankle {

ProgressMeter::ProgressMeter(int total, int already_done, bool enabled, std::FILE* out)
    : total_(total),
      already_done_(already_done),
      done_(already_done),
      enabled_(enabled),
      terminal_(::isatty(::fileno(out)) != 0),
      out_(out),
      start_(Clock::now()),
      last_print_(start_) {}

void ProgressMeter::update(int done, int accepted) {
    done_ = done;
    accepted_ = accepted;
    if (!enabled_) return;
    const auto interval = terminal_ ? std::chrono::milliseconds(250) : std::chrono::milliseconds(10000);
    if (Clock::now() - last_print_ >= interval) print(false);
}

void ProgressMeter::finish(int done, int accepted) {
    done_ = done;
    accepted_ = accepted;
    if (enabled_) print(true);
}

void ProgressMeter::print(bool final) {
    last_print_ = Clock::now();
    const double elapsed_s = std::chrono::duration<double>(last_print_ - start_).count();
    const int computed = done_ - already_done_;
    const double rate = elapsed_s > 0 ? computed / elapsed_s : 0;
    const double pct = done_ > 0 ? 100.0 * accepted_ / done_ : 0;
    char left[64] = "?";
    if (final && computed <= 0) {
        std::fprintf(out_, "%s%d/%d candidates, %d accepted (%.1f %%), all from earlier records%s\n",
                     terminal_ ? "\r" : "", done_, total_, accepted_, pct, terminal_ ? "\033[K" : "");
        std::fflush(out_);
        return;
    }
    if (final) std::snprintf(left, sizeof left, "done in %.1f s", elapsed_s);
    else if (rate > 0) std::snprintf(left, sizeof left, "%.0f s left", (total_ - done_) / rate);
    // On a terminal the line is redrawn in place (\r, then erase to the end of the line).
    std::fprintf(out_, "%s%d/%d candidates, %d accepted (%.1f %%), %.1f/s, %s%s%s", terminal_ ? "\r" : "", done_,
                 total_, accepted_, pct, rate, left, terminal_ ? "\033[K" : "", final || !terminal_ ? "\n" : "");
    std::fflush(out_);
}

}  // namespace ankle
