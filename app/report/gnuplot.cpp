#include "app/report/gnuplot.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>

extern char** environ;

namespace ankle {
namespace {

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The end of `s` (where gnuplot's error is), at most `limit` characters.
std::string tail(std::string s, std::size_t limit) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
    if (s.size() > limit) s = "[...]" + s.substr(s.size() - limit);
    return s;
}

// Writes all of `data` to `fd`. SIGPIPE is blocked in this thread meanwhile, so a gnuplot
// that exits early makes write() fail with EPIPE instead of killing the process; a SIGPIPE
// raised here is consumed before the mask is restored.
bool writeAllNoSigpipe(int fd, const std::string& data) {
    sigset_t pipe_set, old_set;
    sigemptyset(&pipe_set);
    sigaddset(&pipe_set, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
    sigset_t pending_before;
    sigpending(&pending_before);
    const bool was_pending = sigismember(&pending_before, SIGPIPE) == 1;

    bool ok = true;
    std::size_t done = 0;
    while (done < data.size()) {
        const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            ok = false;
            break;
        }
        done += static_cast<std::size_t>(n);
    }

    if (!was_pending) {
        sigset_t pending;
        sigpending(&pending);
        if (sigismember(&pending, SIGPIPE) == 1) {
            const timespec zero{0, 0};
            sigtimedwait(&pipe_set, nullptr, &zero);
        }
    }
    pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
    return ok;
}

}  // namespace

std::string gnuplotQuote(const std::string& s) {
    std::string out = "'";
    for (char c : s) {
        if (c == '\'') out += "''";
        else if (c == '\n' || c == '\r') out += ' ';
        else out += c;
    }
    return out + "'";
}

GnuplotRun runGnuplot(const std::string& script, const std::string& log_path, double timeout_s) {
    GnuplotRun run;
    int in[2];
    if (::pipe2(in, O_CLOEXEC) != 0) {
        run.error = std::string("cannot create a pipe: ") + std::strerror(errno);
        return run;
    }
    const int log_fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log_fd < 0) {
        run.error = log_path + ": cannot write: " + std::strerror(errno);
        ::close(in[0]);
        ::close(in[1]);
        return run;
    }

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
    posix_spawn_file_actions_adddup2(&actions, log_fd, STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, log_fd, STDERR_FILENO);
    char arg0[] = "gnuplot";
    char* argv[] = {arg0, nullptr};
    pid_t pid = -1;
    const int spawn_error = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(in[0]);
    ::close(log_fd);
    if (spawn_error != 0) {
        ::close(in[1]);
        ::unlink(log_path.c_str());
        run.error = spawn_error == ENOENT ? "gnuplot was not found on PATH"
                                          : std::string("cannot start gnuplot: ") + std::strerror(spawn_error);
        return run;
    }

    const bool written = writeAllNoSigpipe(in[1], script);
    ::close(in[1]);

    int status = 0;
    bool exited = false, timed_out = false;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
        const pid_t r = ::waitpid(pid, &status, WNOHANG);
        if (r == pid) {
            exited = true;
            break;
        }
        if (r < 0 && errno != EINTR) break;
        if (std::chrono::steady_clock::now() > deadline) {
            ::kill(pid, SIGKILL);  // our own child, by its id
            while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
            }
            timed_out = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }

    run.output = tail(readAll(log_path), 4000);
    ::unlink(log_path.c_str());
    if (timed_out) {
        run.error = "gnuplot did not finish within " + std::to_string(static_cast<int>(timeout_s)) + " s";
        return run;
    }
    if (!exited) {
        run.error = "lost track of the gnuplot process";
        return run;
    }
    if (WIFEXITED(status)) run.exit_status = WEXITSTATUS(status);
    if (!WIFEXITED(status)) {
        run.error = "gnuplot was killed by signal " + std::to_string(WTERMSIG(status));
    } else if (run.exit_status != 0) {
        run.error = "gnuplot exited with status " + std::to_string(run.exit_status);
    } else if (!written) {
        run.error = "gnuplot stopped reading its script";
    } else {
        run.ok = true;
    }
    return run;
}

GnuplotTerminal probeGnuplot(const std::string& scratch_dir) {
    GnuplotTerminal term;
    const std::string log = scratch_dir + "/.gnuplot-probe." + std::to_string(::getpid()) + ".log";
    const GnuplotRun run = runGnuplot(
        "set print '-'\n"
        "print sprintf('ANKLE_VERSION %.1f.%s', GPVAL_VERSION, GPVAL_PATCHLEVEL)\n"
        "print 'ANKLE_TERMINALS '.GPVAL_TERMINALS\n",
        log, 30);
    if (!run.ok) {
        term.why_not = run.error;
        return term;
    }
    std::string terminals;
    std::istringstream lines(run.output);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("ANKLE_VERSION ", 0) == 0) term.version = line.substr(14);
        if (line.rfind("ANKLE_TERMINALS ", 0) == 0) terminals = " " + line.substr(16) + " ";
    }
    if (terminals.empty()) {
        term.why_not = "gnuplot did not report its terminals (is it gnuplot 5?)";
        return term;
    }
    for (const char* name : {"pngcairo", "png", "svg"}) {
        if (terminals.find(std::string(" ") + name + " ") != std::string::npos) {
            term.available = true;
            term.name = name;
            term.extension = term.name == "svg" ? ".svg" : ".png";
            return term;
        }
    }
    term.why_not = "this gnuplot has none of the terminals pngcairo, png, svg";
    return term;
}

std::string gnuplotTerminalLines(const GnuplotTerminal& term, int width, int height, const std::string& output) {
    std::ostringstream s;
    s << "reset session\n";  // nothing from a user's ~/.gnuplot
    const std::string size = std::to_string(width) + "," + std::to_string(height);
    if (term.name == "pngcairo") {
        s << "set terminal pngcairo size " << size << " noenhanced font 'Sans,11' background '#ffffff'\n";
    } else if (term.name == "png") {
        s << "set terminal png size " << size << " truecolor noenhanced background '#ffffff'\n";
    } else {
        s << "set terminal svg size " << size << " noenhanced font 'Sans,11' background '#ffffff'\n";
    }
    s << "set encoding utf8\n";
    s << "set output " << gnuplotQuote(output) << "\n";
    return s.str();
}

}  // namespace ankle
