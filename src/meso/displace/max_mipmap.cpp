#include <meso/displace/max_mipmap.h>

#include <meso/core/parallel.h>

#include <algorithm>

namespace meso {

MaxMipmap buildMaxMipmap(const HeightField& field) {
    MaxMipmap mips;
    const int w = field.width(), h = field.height();
    Image base(w, h, 1);
    parallelFor(size_t(h), 16, [&](size_t begin, size_t end) {
        for (int j = int(begin); j < int(end); ++j) {
            for (int i = 0; i < w; ++i) {
                base.at(i, j, 0) = std::max({field.texel(i, j), field.texel(i + 1, j),
                                             field.texel(i, j + 1), field.texel(i + 1, j + 1)});
            }
        }
    });
    mips.levels.push_back(std::move(base));
    while (mips.levels.back().width() > 1 || mips.levels.back().height() > 1) {
        const Image& below = mips.levels.back();
        const int bw = below.width(), bh = below.height();
        Image level((bw + 1) / 2, (bh + 1) / 2, 1);
        parallelFor(size_t(level.height()), 16, [&](size_t begin, size_t end) {
            for (int j = int(begin); j < int(end); ++j) {
                for (int i = 0; i < level.width(); ++i) {
                    float m = below.at(2 * i, 2 * j, 0);
                    if (2 * i + 1 < bw) m = std::max(m, below.at(2 * i + 1, 2 * j, 0));
                    if (2 * j + 1 < bh) m = std::max(m, below.at(2 * i, 2 * j + 1, 0));
                    if (2 * i + 1 < bw && 2 * j + 1 < bh)
                        m = std::max(m, below.at(2 * i + 1, 2 * j + 1, 0));
                    level.at(i, j, 0) = m;
                }
            }
        });
        mips.levels.push_back(std::move(level));
    }
    return mips;
}

} // namespace meso
