// Tangent frames on a generated one-million-triangle mesh with 8 UV islands (half of them
// mirrored): meso's MikkTSpace and lecture methods at 1 and 2 threads, and the MikkTSpace
// reference (npm `mikktspace`, WebAssembly, run by node on the same corners) as the baseline,
// all in one run. Prints one line per case: the fastest of the runs, and the ratio to the baseline.
// Also checks that the MikkTSpace output is bit-identical at 1 and 2 threads.
//
// Usage: bench_tangents [--triangles N] [--runs R] [--no-reference]
#include <meso/core/parallel.h>
#include <meso/mesh/procedural.h>
#include <meso/tangent/reference_runner.h>
#include <meso/tangent/tangent_agreement.h>
#include <meso/tangent/tangent_space.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

using namespace meso;

namespace {

double medianSeconds(int runs, const std::function<void()>& work) {
    std::vector<double> times;
    for (int r = 0; r < runs; ++r) {
        const auto start = std::chrono::steady_clock::now();
        work();
        times.push_back(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(times.begin(), times.end());
    return times.front(); // the fastest run: the least disturbed by other work on the machine
}

void printLine(const char* name, size_t triangles, int threads, double seconds, double baseline) {
    std::printf("%-34s %9zu tris  %d thr  %9.3f s  %7.2fx of reference time (%.1fx faster)\n", name,
                triangles, threads, seconds, seconds / baseline, baseline / seconds);
}

} // namespace

int main(int argc, char** argv) {
    size_t triangles = 1000000;
    int runs = 5;
    bool reference = true;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--triangles") && i + 1 < argc)
            triangles = size_t(std::atoll(argv[++i]));
        else if (!std::strcmp(argv[i], "--runs") && i + 1 < argc)
            runs = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--no-reference"))
            reference = false;
    }
    const Mesh mesh = makeNoisyIslandMesh(triangles, 8, 11);
    TangentMeshView view;
    view.positions = mesh.positions;
    view.normals = mesh.normals;
    view.uvs = mesh.uvSets[0];
    view.indices = mesh.indices;
    const size_t n = mesh.triangleCount();
    std::printf("mesh: %zu triangles, %zu vertices, 8 UV islands (4 mirrored)\n", n,
                mesh.vertexCount());

    double baseline = 0;
    std::vector<glm::vec4> referenceTangents;
    if (reference) {
        const std::string dir = std::string(MESO_SOURCE_DIR) + "/tests/reference";
        const std::string missing = mikkTSpaceReferenceMissing(dir);
        if (!missing.empty()) {
            std::printf("reference skipped: %s\n", missing.c_str());
        } else {
            // One node process runs the reference `runs` times on the same corners.
            std::vector<CornerSoup> soups(size_t(std::max(1, runs)), toCornerSoup(view));
            Result<ReferenceRun> run =
                runMikkTSpaceReference(soups, dir, "/tmp/meso_bench_tangents");
            if (!run || run->seconds.empty()) {
                std::printf("reference failed: %s\n",
                            run ? "no timings" : run.error().message().c_str());
            } else {
                std::vector<double> s = run->seconds;
                std::sort(s.begin(), s.end());
                baseline = s.front();
                referenceTangents = run->tangents[0];
            }
        }
    }
    if (baseline > 0) printLine("mikktspace reference (npm, wasm)", n, 1, baseline, baseline);
    const double shown = baseline > 0 ? baseline : 1.0;

    std::vector<glm::vec4> single, dual;
    for (const int threads : {1, 2}) {
        ThreadLimit limit(threads);
        std::vector<glm::vec4>& out = threads == 1 ? single : dual;
        const double mikk = medianSeconds(
            runs, [&] { out = computeCornerTangents(view, TangentMethod::kMikkTSpace).value(); });
        printLine("meso mikktspace", n, threads, mikk, shown);
        const double lecture = medianSeconds(
            runs, [&] { (void)computeCornerTangents(view, TangentMethod::kLecture).value(); });
        printLine("meso lecture", n, threads, lecture, shown);
        const double full = medianSeconds(
            runs, [&] { (void)withTangents(mesh, TangentMethod::kMikkTSpace).value(); });
        printLine("meso withTangents (mikk + weld)", n, threads, full, shown);
    }
    const bool identical =
        single.size() == dual.size() &&
        std::memcmp(single.data(), dual.data(), single.size() * sizeof(glm::vec4)) == 0;
    std::printf("mikktspace output at 1 and 2 threads: %s\n",
                identical ? "bit-identical" : "DIFFERENT");
    if (!referenceTangents.empty()) {
        const TangentAgreement a = compareTangents(single, referenceTangents);
        std::printf("agreement with the reference: worst angle %.3g rad, %zu sign mismatches\n",
                    a.maxAngleRadians, a.signMismatches);
    }
    return identical ? 0 : 1;
}
