#include <meso/maps/green_flip.h>

#include <meso/core/check.h>

#include <cmath>

namespace meso {

void flipGreen(Image& normals) {
    MESO_CHECK(normals.channels() >= 2, "flipGreen needs decoded normals");
    const size_t channels = size_t(normals.channels());
    float* p = normals.data();
    for (size_t i = 0, n = normals.pixelCount(); i < n; ++i)
        p[i * channels + 1] = -p[i * channels + 1];
}

void flipGreenCodes(Image& codes, Encoding encoding) {
    MESO_CHECK(codes.channels() >= 2, "flipGreenCodes needs encoded codes");
    const EncodingInfo& info = encodingInfo(encoding);
    const size_t channels = size_t(codes.channels());
    float* p = codes.data();
    const float top = info.codeBits >= 31 ? 1.0f : float((1 << info.codeBits) - 1);
    const float mirror = info.octahedral ? float(2 * ((1 << (info.codeBits - 1)) - 1)) : top;
    for (size_t i = 0, n = codes.pixelCount(); i < n; ++i) {
        float& g = p[i * channels + 1];
        if (encoding == Encoding::kFloat32)
            g = -g;
        else
            g = (mirror - std::round(g * top)) / top;
    }
}

void flipGreenCodes(CodeImage8& codes) {
    MESO_CHECK(codes.channels() >= 2, "flipGreenCodes needs encoded codes");
    uint8_t* p = codes.data();
    const size_t channels = size_t(codes.channels());
    for (size_t i = 0, n = codes.pixelCount(); i < n; ++i)
        p[i * channels + 1] = uint8_t(255 - p[i * channels + 1]);
}

} // namespace meso
