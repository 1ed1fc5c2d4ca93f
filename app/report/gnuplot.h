// Running gnuplot (Debian's gnuplot-nox) as a subprocess: the script is piped into its
// standard input, its output and messages go to a log file. No shell is involved.
#pragma once

#include <string>

namespace ankle {

// The bitmap or vector terminal the figures are drawn with.
struct GnuplotTerminal {
    bool available = false;
    std::string name;       // "pngcairo", "png" or "svg"
    std::string extension;  // ".png" or ".svg"
    std::string version;    // GPVAL_VERSION.GPVAL_PATCHLEVEL, e.g. "5.4.4"
    std::string why_not;    // when not available: what went wrong, for the report
};

struct GnuplotRun {
    bool ok = false;       // started, exited with status 0 within the time limit
    int exit_status = -1;  // the exit status, or -1 if it did not exit normally
    std::string output;    // what it wrote on stdout and stderr (the last few kB)
    std::string error;     // when !ok: a one-line explanation (the details are in `output`)
};

// Runs `gnuplot` from PATH with `script` on its standard input; its stdout and stderr
// are collected in `log_path` (removed afterwards). A run longer than `timeout_s` is killed.
GnuplotRun runGnuplot(const std::string& script, const std::string& log_path, double timeout_s = 120);

// Starts gnuplot once to see whether it is there and which terminal to use:
// pngcairo if present, else png, else svg. `scratch_dir` holds the log of the probe.
GnuplotTerminal probeGnuplot(const std::string& scratch_dir);

// `s` as a single-quoted gnuplot string (a quote inside is doubled; no escapes apply).
std::string gnuplotQuote(const std::string& s);

// The `set terminal ...; set output ...` lines for a figure of `width`×`height` pixels.
std::string gnuplotTerminalLines(const GnuplotTerminal& term, int width, int height, const std::string& output);

}  // namespace ankle
