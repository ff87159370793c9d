// meso bench SUITE [options]: the measurement suites that write the tables and images of
// docs/PERFORMANCE.md. Each suite is one file (bench_<suite>.cpp) that adds itself as a
// subcommand of `bench`; this file only lists them and runs the one that was named.
#include "bench_suites.h"

#include <map>

namespace meso::cli {

namespace {

constexpr AddCommand kBenchSuites[] = {
    addBenchInverseDisplacementSuite,
    addBenchNormalFilteringSuite,
};

} // namespace

RunCommand addBenchCommand(CLI::App& parent, const GlobalOptions& global) {
    CLI::App* bench = parent.add_subcommand(
        "bench", "measure meso's techniques against their ground truth and baselines");
    bench->require_subcommand(1);
    auto runs = std::make_shared<std::map<CLI::App*, RunCommand>>(
        addCommands(*bench, kBenchSuites, global));
    return [runs]() {
        for (auto& [suite, run] : *runs)
            if (suite->parsed()) return run();
        return int(ErrorKind::kUsage);
    };
}

} // namespace meso::cli
