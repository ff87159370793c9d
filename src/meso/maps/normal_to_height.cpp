// Normal → height: Frankot–Chellappa (PAMI 1988) with the discrete Laplacian, and the DCT
// Poisson solver with Neumann boundaries of Simchony, Chellappa & Shao (PAMI 1990).
#include <meso/maps/normal_to_height.h>

#include <meso/core/parallel.h>

#include <fftw3.h>

#include <cmath>
#include <mutex>
#include <numbers>
#include <vector>

namespace meso {

namespace {

// FFTW's planner is not thread-safe; executing plans is.
std::mutex gPlannerMutex;

struct FloatBuffer {
    explicit FloatBuffer(size_t n) : data(fftwf_alloc_real(n)), size(n) {}
    ~FloatBuffer() { fftwf_free(data); }
    FloatBuffer(const FloatBuffer&) = delete;
    FloatBuffer& operator=(const FloatBuffer&) = delete;
    float* data;
    size_t size;
};

struct Gradient {
    std::vector<float> x, y; // ∂h/∂x and ∂h/∂y_row, per texel
};

Gradient gradientOf(const Image& normals, GreenConvention green, double maxSlope) {
    const int w = normals.width(), h = normals.height(), channels = normals.channels();
    Gradient g{std::vector<float>(normals.pixelCount()), std::vector<float>(normals.pixelCount())};
    const float greenSign = green == GreenConvention::kDirectX ? -1.0f : 1.0f;
    const float limit = float(maxSlope);
    parallelFor(size_t(h), 16, [&](size_t begin, size_t end) {
        for (size_t y = begin; y < end; ++y) {
            const float* n = normals.row(int(y)).data();
            for (int x = 0; x < w; ++x, n += channels) {
                const float nz = std::max(n[2], 1e-6f);
                const size_t i = y * size_t(w) + size_t(x);
                g.x[i] = std::clamp(-n[0] / nz, -limit, limit);
                g.y[i] = std::clamp(greenSign * n[1] / nz, -limit, limit);
            }
        }
    });
    return g;
}

// Divergence of the face-averaged gradient: f = (g_x[x+1] − g_x[x−1])/2 + (same in y) inside;
// at the border, periodic wrap or zero flux (Neumann).
void divergence(const Gradient& g, int w, int h, bool periodic, float* f) {
    parallelFor(size_t(h), 16, [&](size_t begin, size_t end) {
        for (size_t yy = begin; yy < end; ++yy) {
            const int y = int(yy);
            for (int x = 0; x < w; ++x) {
                const size_t i = size_t(y) * size_t(w) + size_t(x);
                const auto at = [&](const std::vector<float>& v, int xi, int yi) {
                    return v[size_t(yi) * size_t(w) + size_t(xi)];
                };
                float east, west, south, north;
                if (periodic) {
                    east = 0.5f * (g.x[i] + at(g.x, (x + 1) % w, y));
                    west = 0.5f * (g.x[i] + at(g.x, (x + w - 1) % w, y));
                    south = 0.5f * (g.y[i] + at(g.y, x, (y + 1) % h));
                    north = 0.5f * (g.y[i] + at(g.y, x, (y + h - 1) % h));
                } else {
                    east = x + 1 < w ? 0.5f * (g.x[i] + at(g.x, x + 1, y)) : 0.0f;
                    west = x > 0 ? 0.5f * (g.x[i] + at(g.x, x - 1, y)) : 0.0f;
                    south = y + 1 < h ? 0.5f * (g.y[i] + at(g.y, x, y + 1)) : 0.0f;
                    north = y > 0 ? 0.5f * (g.y[i] + at(g.y, x, y - 1)) : 0.0f;
                }
                f[i] = (east - west) + (south - north);
            }
        }
    });
}

void solvePeriodic(int w, int h, float* f) {
    const int halfW = w / 2 + 1;
    std::vector<fftwf_complex> spectrum(size_t(h) * size_t(halfW));
    fftwf_plan forward, backward;
    {
        std::lock_guard lock(gPlannerMutex);
        forward = fftwf_plan_dft_r2c_2d(h, w, f, spectrum.data(), FFTW_ESTIMATE);
        backward = fftwf_plan_dft_c2r_2d(h, w, spectrum.data(), f, FFTW_ESTIMATE);
    }
    fftwf_execute(forward);
    const double twoPi = 2.0 * std::numbers::pi;
    const float norm = 1.0f / (float(w) * float(h));
    std::vector<float> lambdaX(static_cast<size_t>(halfW));
    for (int k = 0; k < halfW; ++k) lambdaX[size_t(k)] = float(2.0 * std::cos(twoPi * k / w) - 2.0);
    parallelFor(size_t(h), 32, [&](size_t begin, size_t end) {
        for (size_t l = begin; l < end; ++l) {
            const float lambdaY = float(2.0 * std::cos(twoPi * double(l) / h) - 2.0);
            for (int k = 0; k < halfW; ++k) {
                fftwf_complex& c = spectrum[l * size_t(halfW) + size_t(k)];
                const float lambda = lambdaX[size_t(k)] + lambdaY;
                const float scale = lambda < 0.0f ? norm / lambda : 0.0f; // DC: zero mean
                c[0] *= scale, c[1] *= scale;
            }
        }
    });
    fftwf_execute(backward);
    std::lock_guard lock(gPlannerMutex);
    fftwf_destroy_plan(forward);
    fftwf_destroy_plan(backward);
}

void solveNeumann(int w, int h, float* f) {
    FloatBuffer coefficients(size_t(w) * size_t(h));
    fftwf_plan forward, backward;
    {
        std::lock_guard lock(gPlannerMutex);
        forward = fftwf_plan_r2r_2d(h, w, f, coefficients.data, FFTW_REDFT10, FFTW_REDFT10,
                                    FFTW_ESTIMATE);
        backward = fftwf_plan_r2r_2d(h, w, coefficients.data, f, FFTW_REDFT01, FFTW_REDFT01,
                                     FFTW_ESTIMATE);
    }
    fftwf_execute(forward);
    const double pi = std::numbers::pi;
    const float norm = 1.0f / (4.0f * float(w) * float(h));
    std::vector<float> lambdaX(static_cast<size_t>(w));
    for (int k = 0; k < w; ++k) lambdaX[size_t(k)] = float(2.0 * std::cos(pi * k / w) - 2.0);
    parallelFor(size_t(h), 32, [&](size_t begin, size_t end) {
        for (size_t l = begin; l < end; ++l) {
            const float lambdaY = float(2.0 * std::cos(pi * double(l) / h) - 2.0);
            float* row = coefficients.data + l * size_t(w);
            for (int k = 0; k < w; ++k) {
                const float lambda = lambdaX[size_t(k)] + lambdaY;
                row[k] = lambda < 0.0f ? row[k] * norm / lambda : 0.0f;
            }
        }
    });
    fftwf_execute(backward);
    std::lock_guard lock(gPlannerMutex);
    fftwf_destroy_plan(forward);
    fftwf_destroy_plan(backward);
}

// Per-row-chunk sums, combined in order (deterministic at any thread count).
template <class RowSum>
std::vector<double> sumRows(int h, int terms, RowSum rowSum) {
    const size_t grain = 16;
    std::vector<std::vector<double>> partial(chunkCount(size_t(h), grain),
                                             std::vector<double>(size_t(terms), 0.0));
    parallelFor(size_t(h), grain, [&](size_t begin, size_t end) {
        std::vector<double>& p = partial[begin / grain];
        for (size_t y = begin; y < end; ++y) rowSum(int(y), p);
    });
    std::vector<double> total(size_t(terms), 0.0);
    for (const auto& p : partial)
        for (int t = 0; t < terms; ++t) total[size_t(t)] += p[size_t(t)];
    return total;
}

struct CurlStats {
    double gradientRms = 0, curlRms = 0;
};

CurlStats curlOf(const Gradient& g, int w, int h, bool periodic) {
    const auto sums = sumRows(h, 4, [&](int y, std::vector<double>& s) {
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y) * size_t(w) + size_t(x);
            s[0] += double(g.x[i]) * g.x[i] + double(g.y[i]) * g.y[i];
            s[1] += 1;
            const bool inside = x > 0 && x + 1 < w && y > 0 && y + 1 < h;
            if (!periodic && !inside) continue;
            if (w < 3 || h < 3) continue;
            const int xe = (x + 1) % w, xw = (x + w - 1) % w;
            const int ys = (y + 1) % h, yn = (y + h - 1) % h;
            const double curl = 0.5 * (double(g.y[size_t(y) * size_t(w) + size_t(xe)]) -
                                       g.y[size_t(y) * size_t(w) + size_t(xw)]) -
                                0.5 * (double(g.x[size_t(ys) * size_t(w) + size_t(x)]) -
                                       g.x[size_t(yn) * size_t(w) + size_t(x)]);
            s[2] += curl * curl;
            s[3] += 1;
        }
    });
    CurlStats stats;
    stats.gradientRms = sums[1] > 0 ? std::sqrt(sums[0] / sums[1]) : 0.0;
    stats.curlRms = sums[3] > 0 ? std::sqrt(sums[2] / sums[3]) : 0.0;
    return stats;
}

double fitResidual(const Gradient& g, const Image& height, bool periodic) {
    const int w = height.width(), h = height.height();
    const float* z = height.data();
    const auto sums = sumRows(h, 2, [&](int y, std::vector<double>& s) {
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y) * size_t(w) + size_t(x);
            if (periodic || x + 1 < w) {
                const size_t e = size_t(y) * size_t(w) + size_t((x + 1) % w);
                const double r = double(z[e]) - z[i] - 0.5 * (double(g.x[i]) + g.x[e]);
                s[0] += r * r, s[1] += 1;
            }
            if (periodic || y + 1 < h) {
                const size_t sIndex = size_t((y + 1) % h) * size_t(w) + size_t(x);
                const double r = double(z[sIndex]) - z[i] - 0.5 * (double(g.y[i]) + g.y[sIndex]);
                s[0] += r * r, s[1] += 1;
            }
        }
    });
    return sums[1] > 0 ? std::sqrt(sums[0] / sums[1]) : 0.0;
}

} // namespace

IntegratedHeight integrateNormals(const Image& normals, const NormalToHeightSettings& settings) {
    const int w = normals.width(), h = normals.height();
    const bool periodic = settings.method == Integration::kFourier;
    const Gradient g = gradientOf(normals, settings.green, settings.maxSlope);
    IntegratedHeight result;
    result.heightTexels = Image(w, h, 1);
    const CurlStats curl = curlOf(g, w, h, periodic);
    result.gradientRms = curl.gradientRms;
    result.curlRms = curl.curlRms;
    result.integrability = curl.gradientRms > 0 ? curl.curlRms / curl.gradientRms : 0.0;
    if (w * h <= 1) return result;
    FloatBuffer f(size_t(w) * size_t(h));
    divergence(g, w, h, periodic, f.data);
    if (periodic)
        solvePeriodic(w, h, f.data);
    else
        solveNeumann(w, h, f.data);
    std::copy(f.data, f.data + f.size, result.heightTexels.data());
    result.fitResidualRms = fitResidual(g, result.heightTexels, periodic);
    return result;
}

double integrabilityResidual(const Image& normals, GreenConvention green, bool periodic) {
    const Gradient g = gradientOf(normals, green, 16.0);
    const CurlStats curl = curlOf(g, normals.width(), normals.height(), periodic);
    return curl.gradientRms > 0 ? curl.curlRms / curl.gradientRms : 0.0;
}

std::optional<Integration> parseIntegration(std::string_view name) {
    if (name == "fourier") return Integration::kFourier;
    if (name == "poisson") return Integration::kPoisson;
    return std::nullopt;
}

const char* toString(Integration method) {
    return method == Integration::kPoisson ? "poisson" : "fourier";
}

} // namespace meso
