// ankle: ligament prestrain in multibody joint models.
#include <cstdio>
#include <exception>

#include "app/commands.h"
#include "app/study/study_runner.h"
#include "description/input_error.h"

int main(int argc, char** argv) {
    CLI::App app{"ankle: static response and prestrain studies of multibody joint models (Simbody)"};
    app.require_subcommand(1);
    ankle::CommandResult result;
    ankle::addSolveCommand(app, result);
    ankle::addStudyCommand(app, result);
    ankle::addMergeCommand(app, result);
    ankle::addBenchStudyCommand(app, result);
    ankle::addSensitivityCommand(app, result);
    ankle::addCalibrateCommand(app, result);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help
        // A bad command line is bad input: one line, exit 2, like a bad file.
        std::fprintf(stderr, "ankle: %s (see --help)\n", e.what());
        return 2;
    } catch (const ankle::DirectoryInUse& e) {
        std::fprintf(stderr, "ankle: %s\n", e.what());
        return 2;
    } catch (const ankle::InputError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
    return result.exit_code;
}
