// meso: the command line. Subcommands live one per file; this file holds their table, the
// global options (--threads, --quiet, --version) and the mapping of errors to exit codes.
#include "command.h"

#include <meso/core/text.h>

#include <meso/core/parallel.h>
#include <meso/core/progress.h>

#include <cstdio>
#include <map>

namespace meso::cli {

namespace {

// One row per subcommand, in the order --help lists them.
constexpr AddCommand kCommands[] = {
    addInfoCommand,    addTangentsCommand, addHeight2NormalCommand, addNormal2HeightCommand,
    addConvertCommand, addBakeCommand,     addMipsCommand,          addBatchCommand,
    addRenderCommand,  addViewCommand,     addBenchCommand,
};

bool gQuiet = false;

} // namespace

std::map<CLI::App*, RunCommand> addCommands(CLI::App& parent, std::span<const AddCommand> commands,
                                            const GlobalOptions& global) {
    std::map<CLI::App*, RunCommand> runs;
    const auto all = [](CLI::App*) { return true; };
    for (AddCommand add : commands) {
        const size_t before = parent.get_subcommands(all).size();
        RunCommand run = add(parent, global);
        const auto subs = parent.get_subcommands(all);
        if (subs.size() > before) runs[subs.back()] = std::move(run);
    }
    return runs;
}

int reportError(const Error& error) {
    std::fprintf(stderr, "error: %s\n", error.message().c_str());
    return int(error.kind);
}

void warn(const std::string& message) {
    if (!gQuiet) std::fprintf(stderr, "warning: %s\n", message.c_str());
}

CLI::Validator choiceValidator(const std::vector<std::string>& choices,
                               const std::vector<std::string>& alsoAccepted) {
    std::string list;
    for (const std::string& c : choices) list += (list.empty() ? "" : "|") + c;
    return CLI::Validator(
        [choices, list, alsoAccepted](std::string& input) -> std::string {
            for (const std::string& c : alsoAccepted)
                if (c == input) return {};
            std::string best;
            size_t bestDistance = 1000;
            for (const std::string& c : choices) {
                if (c == input) return {};
                const size_t d = editDistance(c, input);
                if (d < bestDistance) bestDistance = d, best = c;
            }
            std::string message = "'" + input + "' is not one of " + list;
            if (bestDistance <= 3) message += "; did you mean '" + best + "'?";
            return message;
        },
        "{" + list + "}");
}

CLI::Option* addChoice(CLI::App& app, const std::string& name, std::string& value,
                       const std::vector<std::string>& choices, const std::string& description,
                       const std::vector<std::string>& alsoAccepted) {
    return app.add_option(name, value, description)
        ->check(choiceValidator(choices, alsoAccepted))
        ->capture_default_str();
}

} // namespace meso::cli

int main(int argc, char** argv) {
    using namespace meso::cli;
    CLI::App app{"meso: surface mesostructure toolkit — bake, convert, filter and render normal, "
                 "bump and displacement maps"};
    app.set_version_flag("--version", std::string("meso ") + MESO_VERSION);
    app.require_subcommand(1);
    GlobalOptions global;
    app.add_option("--threads", global.threads, "worker threads (0: all cores)")
        ->check(CLI::NonNegativeNumber);
    app.add_flag("-q,--quiet", global.quiet, "no progress bars or warnings");
    std::map<CLI::App*, RunCommand> runs = addCommands(app, kCommands, global);
    // Subcommands take --threads and --quiet too, after their name.
    // So do the suites of `meso bench`, one level further down.
    const auto addShared = [&global](CLI::App* sub) {
        sub->add_option("--threads", global.threads, "worker threads (0: all cores)")
            ->check(CLI::NonNegativeNumber);
        sub->add_flag("-q,--quiet", global.quiet, "no progress bars or warnings");
    };
    for (auto& [sub, run] : runs) {
        addShared(sub);
        for (CLI::App* nested : sub->get_subcommands([](CLI::App*) { return true; }))
            addShared(nested);
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);
        std::fprintf(stderr, "error: %s\n", e.what());
        return int(meso::ErrorKind::kUsage);
    }
    meso::Progress::setQuiet(global.quiet);
    gQuiet = global.quiet;
    meso::ThreadLimit limit(global.threads);
    for (auto& [sub, run] : runs)
        if (sub->parsed()) return run();
    return int(meso::ErrorKind::kUsage);
}
