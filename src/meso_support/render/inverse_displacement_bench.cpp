#include <meso_support/render/inverse_displacement_bench.h>

#include <meso/displace/ground_truth_mesh.h>
#include <meso/render/bindings.h>
#include <meso/render/offscreen.h>
#include <meso/render/technique_registry.h>
#include <meso/render/techniques/techniques.h>

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace meso::render {

namespace {

// Outside every hit value and colour: marks pixels no surface covers.
const glm::vec3 kBackground{7.0f};

bool covered(const Image& image, int x, int y) { return image.at(x, y, 0) < 2.0f; }

// Shell extrudes above the mesh (the layer's bottom on it), the others look into it.
float baseHeight(const DisplaceVariant& v) {
    return v.technique == DisplaceTechnique::kShell ? 0.0f : 1.0f;
}

LoadedScene makeScene(const Image& height, const DisplacementView& view, int size,
                      float heightScale) {
    LoadedScene scene;
    const int cells = std::max(4, height.width() / 4);
    scene.mesh = view.cylinder ? makeBaseMesh(cylinderSurface(0.6f, 2.2f, 1.0f), cells)
                               : makeBaseMesh(planeSurface(1.0f), cells);
    scene.radius = 0.8f;
    scene.maps[int(MapSlot::kHeight)] = height;
    SceneDescription& d = scene.description;
    d.width = d.height = size;
    d.camera.lookAt = true;
    d.camera.eye = view.eye;
    d.camera.target = glm::vec3(0.0f, 0.0f, view.cylinder ? -0.2f : 0.0f);
    d.camera.up = glm::vec3(0, 1, 0);
    d.background = kBackground;
    d.light.placed = true;
    d.light.positionWorld = glm::vec3(-1.0f, 1.5f, 2.0f);
    d.material.heightScale = heightScale;
    d.material.specular = glm::vec3(0.0f);
    return scene;
}

struct Frame {
    Image image;
    double milliseconds = 0;
    double fetches = 0;
};

// Draws once (or timedFrames times when timing); with a counter buffer, reads back the fetches.
Result<Frame> draw(const LoadedScene& scene, Technique& technique,
                   const std::map<std::string, float>& parameters, int timedFrames,
                   GLuint counter) {
    auto values = techniqueValues(technique.info(), parameters);
    if (!values) return values.error();
    if (counter) {
        const GLuint zero = 0;
        glNamedBufferSubData(counter, 0, sizeof(zero), &zero);
        glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, kCounterFetches, counter);
    }
    // A timed run draws one more frame first and leaves it out: the first draw of a technique
    // also builds its derived textures (gradient, max mipmap).
    OffscreenOptions options;
    options.frames = timedFrames > 0 ? timedFrames + 1 : 1;
    options.timing = timedFrames > 0;
    auto result = renderOffscreen(scene, technique, *values, options);
    if (!result) return result.error();
    Frame frame;
    frame.image = std::move(result->image);
    if (options.timing && result->frameMilliseconds.size() > 1) {
        std::vector<double> ms(result->frameMilliseconds.begin() + 1,
                               result->frameMilliseconds.end());
        std::sort(ms.begin(), ms.end());
        frame.milliseconds = ms[ms.size() / 2];
    }
    if (counter) {
        GLuint count = 0;
        glGetNamedBufferSubData(counter, 0, sizeof(count), &count);
        frame.fetches = double(count);
    }
    return frame;
}

struct Sums {
    double texel = 0, depth = 0, colour = 0, silhouette = 0, fetches = 0, ms = 0;
    int cases = 0, silhouetteCases = 0;
    bool counted = false;
};

// The pixel-wise comparison of one variant's frames against the ground truth's.
void compare(const Frame& colour, const Frame& hit, const Frame& truthColour, const Frame& truthHit,
             int mapWidth, float heightScale, bool silhouetteView, double fetches, Sums& sums) {
    const int w = hit.image.width(), h = hit.image.height();
    double texel = 0, depth = 0, colourSq = 0;
    int both = 0, differing = 0, outline = 0, coveredPixels = 0;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const bool a = covered(hit.image, x, y), b = covered(truthHit.image, x, y);
            differing += a != b;
            coveredPixels += a;
            if (b && x > 0 && !covered(truthHit.image, x - 1, y)) ++outline;
            if (b && x + 1 < w && !covered(truthHit.image, x + 1, y)) ++outline;
            if (!a || !b) continue;
            const float* m = hit.image.pixel(x, y);
            const float* t = truthHit.image.pixel(x, y);
            // Inside the tile only: past the plane's edge the per-pixel methods wrap, the
            // geometry ends.
            if (t[0] < 0.06f || t[0] > 0.94f || t[1] < 0.06f || t[1] > 0.94f) continue;
            const double dx = (m[0] - t[0]) * mapWidth, dy = (m[1] - t[1]) * mapWidth;
            texel += std::sqrt(dx * dx + dy * dy);
            depth += std::abs(m[2] - t[2]) * heightScale;
            for (int k = 0; k < 3; ++k) {
                const double e = colour.image.at(x, y, k) - truthColour.image.at(x, y, k);
                colourSq += e * e / 3.0;
            }
            ++both;
        }
    }
    sums.texel += both ? texel / both : 0;
    sums.depth += both ? depth / both : 0;
    sums.colour += both ? std::sqrt(colourSq / both) : 0;
    if (silhouetteView) {
        sums.silhouette += outline ? double(differing) / outline : 0;
        ++sums.silhouetteCases;
    }
    sums.fetches += coveredPixels ? fetches / coveredPixels : 0;
    sums.ms += colour.milliseconds;
    ++sums.cases;
}

std::string number(double value, int decimals) { return fmt::format("{:.{}f}", value, decimals); }

} // namespace

const std::vector<DisplacementView>& displacementBenchViews() {
    static const std::vector<DisplacementView> views{
        {"frontal", false, {0.0f, 0.0f, 1.5f}},
        {"oblique", false, {0.6f, -0.75f, 1.05f}},
        {"grazing", false, {0.45f, -1.35f, 0.42f}},
        {"silhouette", true, {0.0f, -0.35f, 1.4f}},
    };
    return views;
}

const InverseDisplacementRow* InverseDisplacementReport::find(const std::string& label) const {
    for (const InverseDisplacementRow& row : rows)
        if (row.variant.label() == label) return &row;
    return nullptr;
}

Result<InverseDisplacementReport>
runInverseDisplacementBench(const InverseDisplacementBenchOptions& options) {
    if (options.variants.empty() || options.maps.empty() || options.views.empty())
        return usageError("nothing to measure: no technique, map or view");
    auto context = headlessContext(GlProfile::kCore45);
    if (!context) return context.error();
    InverseDisplacementReport report;
    report.renderer = (*context)->info().renderer;

    GLuint counter = 0;
    glCreateBuffers(1, &counter);
    glNamedBufferStorage(counter, sizeof(GLuint), nullptr, GL_DYNAMIC_STORAGE_BIT);
    struct CounterGuard {
        GLuint id;
        ~CounterGuard() { glDeleteBuffers(1, &id); }
    } guard{counter};

    report.gridRows.push_back("ground-truth");
    for (const DisplaceVariant& v : options.variants) {
        const std::string label = v.label();
        if (options.gridVariants.empty() ||
            std::find(options.gridVariants.begin(), options.gridVariants.end(), label) !=
                options.gridVariants.end())
            report.gridRows.push_back(label);
    }
    const std::string gridMap =
        options.gridMap.empty() ? options.maps.back().name : options.gridMap;
    std::vector<std::vector<Image>> grid(report.gridRows.size());
    auto gridRow = [&report](const std::string& label) -> int {
        for (size_t r = 0; r < report.gridRows.size(); ++r)
            if (report.gridRows[r] == label) return int(r);
        return -1;
    };

    std::vector<Sums> sums(options.variants.size());
    for (const BenchHeightMap& map : options.maps) {
        if (map.heights.empty()) return Error{map.name, "", "empty height map", ErrorKind::kInput};
        for (const DisplacementView& view : options.views) {
            const LoadedScene scene =
                makeScene(map.heights, view, options.size, options.heightScale);
            auto truthTechnique = createTechnique("ground-truth");
            if (!truthTechnique) return truthTechnique.error();
            Frame truth[2][2]; // [base height 0 / 1][colour / hit]
            for (int base = 0; base < 2; ++base) {
                for (int output = 0; output < 2; ++output) {
                    auto frame = draw(
                        scene, **truthTechnique,
                        {{"checker", 1}, {"output", float(output)}, {"base-height", float(base)}},
                        0, 0);
                    if (!frame) return frame.error();
                    truth[base][output] = std::move(*frame);
                }
            }
            if (map.name == gridMap) grid[0].push_back(truth[1][0].image);
            for (size_t i = 0; i < options.variants.size(); ++i) {
                const DisplaceVariant& v = options.variants[i];
                std::map<std::string, float> p{{"checker", 1}, {"base-height", baseHeight(v)}};
                if (v.maxSteps > 0) {
                    p["max-steps"] = float(v.maxSteps);
                    p["min-steps"] = float(v.minSteps());
                }
                auto technique = createTechnique(displaceTechniqueName(v.technique));
                if (!technique) return technique.error();
                auto colour = draw(scene, **technique, p, options.timedFrames, 0);
                if (!colour) return colour.error();
                p["output"] = 1;
                auto hit = draw(scene, **technique, p, 0, 0);
                if (!hit) return hit.error();
                double fetches = 0;
                auto counting = makeFetchCountingTechnique(displaceTechniqueName(v.technique));
                if (counting) {
                    auto counted = draw(scene, *counting, p, 0, counter);
                    if (!counted) return counted.error();
                    fetches = counted->fetches;
                    sums[i].counted = true;
                }
                const int b = int(baseHeight(v));
                compare(*colour, *hit, truth[b][0], truth[b][1], map.heights.width(),
                        options.heightScale, view.cylinder, fetches, sums[i]);
                if (map.name == gridMap)
                    if (int r = gridRow(v.label()); r > 0) grid[size_t(r)].push_back(colour->image);
            }
            if (options.onCase) options.onCase(map.name, view.name);
        }
    }
    for (size_t i = 0; i < options.variants.size(); ++i) {
        const Sums& s = sums[i];
        InverseDisplacementRow row;
        row.variant = options.variants[i];
        const double n = std::max(1, s.cases);
        row.texelError = s.texel / n;
        row.depthError = s.depth / n;
        row.colourRmse = s.colour / n;
        row.silhouetteError = s.silhouetteCases ? s.silhouette / s.silhouetteCases : -1.0;
        row.fetchesPerPixel = s.counted ? s.fetches / n : -1.0;
        row.milliseconds = s.ms / n;
        report.rows.push_back(row);
    }
    report.grid = imageGrid(grid, options.size, options.size);
    return report;
}

TextTable inverseDisplacementTable(const InverseDisplacementReport& report) {
    const InverseDisplacementRow* base = report.find("pom@64");
    const std::string baseName = base ? "pom@64" : report.rows.front().variant.label();
    if (!base) base = &report.rows.front();
    TextTable table;
    table.header = {
        "technique@max steps",   "texel error",   "depth error (mesh units)", "colour RMSE",
        "silhouette error (px)", "fetches/pixel", "fetches / " + baseName,    "ms/frame",
        "time / " + baseName};
    for (const InverseDisplacementRow& r : report.rows) {
        const bool counted = r.fetchesPerPixel >= 0;
        const bool ratio = counted && base->fetchesPerPixel > 0;
        table.rows.push_back({
            r.variant.label(),
            number(r.texelError, 3),
            number(r.depthError, 5),
            number(r.colourRmse, 4),
            r.silhouetteError >= 0 ? number(r.silhouetteError, 2) : "–",
            counted ? number(r.fetchesPerPixel, 1) : "–",
            ratio ? number(r.fetchesPerPixel / base->fetchesPerPixel, 2) : "–",
            number(r.milliseconds, 2),
            base->milliseconds > 0 ? number(r.milliseconds / base->milliseconds, 2) : "–",
        });
    }
    return table;
}

std::string inverseDisplacementGoals(const InverseDisplacementReport& report) {
    std::string goals;
    for (DisplaceTechnique t :
         {DisplaceTechnique::kSteep, DisplaceTechnique::kPom, DisplaceTechnique::kRelief}) {
        std::vector<BudgetError> errors;
        for (const InverseDisplacementRow& r : report.rows)
            if (r.variant.technique == t) errors.push_back({r.variant.maxSteps, r.texelError});
        std::sort(errors.begin(), errors.end(), [](const BudgetError& a, const BudgetError& b) {
            return a.maxSteps < b.maxSteps;
        });
        if (!errors.empty()) goals += budgetReachedLine(t, errors);
    }
    const InverseDisplacementRow* pom = report.find("pom@64");
    const InverseDisplacementRow* maxmip = report.find("maxmip");
    if (pom && maxmip && pom->fetchesPerPixel > 0) {
        goals += maxMipGoalLine(maxmip->texelError, maxmip->fetchesPerPixel, pom->fetchesPerPixel);
        // The shading's own fetches, the same in every technique: parallax's count less its
        // single march fetch.
        if (const InverseDisplacementRow* parallax = report.find("parallax")) {
            const double shading = parallax->fetchesPerPixel - 1.0;
            goals += fmt::format(
                "- Of these, {:.0f} per pixel shade the hit (the height-field "
                "normal), the same in every technique; the marches alone: "
                "`maxmip` {:.2f} of `pom@64`'s.\n",
                shading, (maxmip->fetchesPerPixel - shading) / (pom->fetchesPerPixel - shading));
        }
    }
    if (const InverseDisplacementRow* shell = report.find("shell@64");
        shell && shell->silhouetteError >= 0)
        goals +=
            fmt::format("- `shell@64`: silhouette error {:.2f} px against `ground-truth` "
                        "(goal: within 1 pixel: {}).\n",
                        shell->silhouetteError, shell->silhouetteError <= 1.0 ? "met" : "not met");
    return goals;
}

} // namespace meso::render
