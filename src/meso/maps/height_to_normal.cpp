// Height → normal by finite differences. Sobel: I. Sobel, G. Feldman, "A 3×3 isotropic gradient
// operator for image processing" (1968); Scharr: H. Scharr, "Optimale Operatoren in der
// digitalen Bildverarbeitung", PhD thesis, Heidelberg 2000 (the [3 10 3] smoothing).
#include <meso/maps/height_to_normal.h>

#include <meso/core/parallel.h>

#include <cmath>
#include <vector>

namespace meso {

namespace {

struct Kernel {
    float side;   // weight of the neighbouring rows/columns in the smoothing
    float centre; // weight of the centre row/column
    float scale;  // 1 / (2 · (2·side + centre)): exact slope on a ramp
};

Kernel kernelOf(DerivativeFilter filter) {
    switch (filter) {
    case DerivativeFilter::kSobel: return {1.0f, 2.0f, 1.0f / 8.0f};
    case DerivativeFilter::kScharr: return {3.0f, 10.0f, 1.0f / 32.0f};
    case DerivativeFilter::kCentral: break;
    }
    return {0.0f, 1.0f, 0.5f};
}

int edgeIndex(int i, int n, EdgeWrap wrap) {
    if (wrap == EdgeWrap::kRepeat) return ((i % n) + n) % n;
    return i < 0 ? 0 : (i >= n ? n - 1 : i);
}

// Per-row derivative producer: for row y, fills dx[x] = ∂h/∂x and dy[x] = ∂h/∂y_row (in
// texels of height per texel, scale applied) for every x. Rows are read through padded copies
// so the inner loop has no edge cases.
class RowDerivatives {
public:
    RowDerivatives(const Image& height, const HeightToNormalSettings& settings)
        : mHeight(height), mSettings(settings), mKernel(kernelOf(settings.filter)),
          mWidth(height.width()), mSmooth(size_t(mWidth) + 2), mDiff(size_t(mWidth) + 2) {}

    void compute(int y, float* dx, float* dy) {
        const int h = mHeight.height(), w = mWidth, channels = mHeight.channels();
        const float* up = mHeight.row(edgeIndex(y - 1, h, mSettings.wrap)).data();
        const float* mid = mHeight.row(y).data();
        const float* down = mHeight.row(edgeIndex(y + 1, h, mSettings.wrap)).data();
        const float side = mKernel.side, centre = mKernel.centre;
        // Column-wise smoothing (for ∂x) and difference (for ∂y), padded by one on each side.
        const auto column = [&](int i, size_t x) {
            mSmooth[size_t(i + 1)] = side * (up[x] + down[x]) + centre * mid[x];
            mDiff[size_t(i + 1)] = down[x] - up[x];
        };
        if (channels == 1) {
            for (int i = 0; i < w; ++i) column(i, size_t(i));
        } else {
            for (int i = 0; i < w; ++i) column(i, size_t(i) * size_t(channels));
        }
        column(-1, size_t(edgeIndex(-1, w, mSettings.wrap)) * size_t(channels));
        column(w, size_t(edgeIndex(w, w, mSettings.wrap)) * size_t(channels));
        const float scale = float(mSettings.heightScaleTexels) * mKernel.scale;
        const float* s = mSmooth.data() + 1;
        const float* d = mDiff.data() + 1;
        for (int x = 0; x < w; ++x) {
            dx[x] = (s[x + 1] - s[x - 1]) * scale;
            dy[x] = (side * (d[x - 1] + d[x + 1]) + centre * d[x]) * scale;
        }
    }

private:
    const Image& mHeight;
    const HeightToNormalSettings& mSettings;
    Kernel mKernel;
    int mWidth;
    std::vector<float> mSmooth, mDiff;
};

// Normals of one row from its derivatives (see the header for the green convention).
void normalsFromDerivatives(const float* dx, const float* dy, int count, float greenSign,
                            float* normals) {
    for (int x = 0; x < count; ++x) {
        const float nx = -dx[x], ny = greenSign * dy[x];
        const float inv = 1.0f / std::sqrt(nx * nx + ny * ny + 1.0f);
        normals[3 * x] = nx * inv, normals[3 * x + 1] = ny * inv, normals[3 * x + 2] = inv;
    }
}

float greenSignOf(GreenConvention green) {
    return green == GreenConvention::kDirectX ? -1.0f : 1.0f;
}

constexpr size_t kRowGrain = 8;

} // namespace

Image heightToNormals(const Image& height, const HeightToNormalSettings& settings) {
    const int w = height.width();
    Image normals(w, height.height(), 3);
    const float greenSign = greenSignOf(settings.green);
    parallelFor(size_t(height.height()), kRowGrain, [&](size_t begin, size_t end) {
        RowDerivatives rows(height, settings);
        std::vector<float> dx(static_cast<size_t>(w)), dy(static_cast<size_t>(w));
        for (size_t y = begin; y < end; ++y) {
            rows.compute(int(y), dx.data(), dy.data());
            normalsFromDerivatives(dx.data(), dy.data(), w, greenSign, normals.row(int(y)).data());
        }
    });
    return normals;
}

void heightToEncodedNormals(const Image& height, const HeightToNormalSettings& settings,
                            Encoding encoding, Dither dither, Image& codes) {
    const int w = height.width();
    const int channels = encodingInfo(encoding).fileChannels;
    if (codes.width() != w || codes.height() != height.height() || codes.channels() != channels)
        codes = Image(w, height.height(), channels);
    const float greenSign = greenSignOf(settings.green);
    parallelFor(size_t(height.height()), kRowGrain, [&](size_t begin, size_t end) {
        RowDerivatives rows(height, settings);
        std::vector<float> dx(static_cast<size_t>(w)), dy(static_cast<size_t>(w)),
            normals(size_t(w) * 3);
        for (size_t y = begin; y < end; ++y) {
            rows.compute(int(y), dx.data(), dy.data());
            normalsFromDerivatives(dx.data(), dy.data(), w, greenSign, normals.data());
            encodeNormalRow(normals.data(), w, 0, int(y), encoding, dither,
                            codes.row(int(y)).data());
        }
    });
}

Image heightToEncodedNormals(const Image& height, const HeightToNormalSettings& settings,
                             Encoding encoding, Dither dither) {
    Image codes;
    heightToEncodedNormals(height, settings, encoding, dither, codes);
    return codes;
}

Image heightToDerivatives(const Image& height, const HeightToNormalSettings& settings) {
    const int w = height.width();
    Image out(w, height.height(), 3);
    parallelFor(size_t(height.height()), kRowGrain, [&](size_t begin, size_t end) {
        RowDerivatives rows(height, settings);
        std::vector<float> dx(static_cast<size_t>(w)), dy(static_cast<size_t>(w));
        for (size_t y = begin; y < end; ++y) {
            rows.compute(int(y), dx.data(), dy.data());
            float* o = out.row(int(y)).data();
            // t runs up the image: ∂h/∂t = −∂h/∂y_row.
            for (int x = 0; x < w; ++x) o[3 * x] = dx[x], o[3 * x + 1] = -dy[x], o[3 * x + 2] = 0;
        }
    });
    return out;
}

std::optional<DerivativeFilter> parseDerivativeFilter(std::string_view name) {
    if (name == "central") return DerivativeFilter::kCentral;
    if (name == "sobel") return DerivativeFilter::kSobel;
    if (name == "scharr") return DerivativeFilter::kScharr;
    return std::nullopt;
}

const char* toString(DerivativeFilter filter) {
    switch (filter) {
    case DerivativeFilter::kSobel: return "sobel";
    case DerivativeFilter::kScharr: return "scharr";
    case DerivativeFilter::kCentral: break;
    }
    return "central";
}

Image heightFromImage(const Image& image) {
    const int channels = image.channels();
    Image height(image.width(), image.height(), 1);
    const float* src = image.data();
    float* dst = height.data();
    for (size_t i = 0, n = image.pixelCount(); i < n; ++i, src += channels)
        dst[i] = channels >= 3 ? 0.2126f * src[0] + 0.7152f * src[1] + 0.0722f * src[2] : src[0];
    return height;
}

bool hasColour(const Image& image) {
    const int channels = image.channels();
    if (channels < 3) return false;
    const float* p = image.data();
    for (size_t i = 0, n = image.pixelCount(); i < n; ++i, p += channels)
        if (p[0] != p[1] || p[1] != p[2]) return true;
    return false;
}

} // namespace meso
