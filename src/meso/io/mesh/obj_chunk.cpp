#include <meso/io/mesh/obj_chunk.h>

#include <meso/io/text_scan.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace meso {

namespace {

// Parses the lines of one chunk with a pointer that never leaves it: numbers end at the first
// character that is not part of them, so lines need not be found first.
class ObjChunkParser {
public:
    ObjChunkParser(std::span<const char> text, ObjChunk& chunk)
        : mPos(text.data()), mEnd(text.data() + text.size()), mChunk(chunk) {
        // Upper bounds from the shortest line of each kind ("v 1 2 3\n" is 8 bytes, a corner
        // "1 " 2): reserving them costs address space only.
        const size_t n = text.size();
        mChunk.positions.reserve(n / 7 + 1);
        mChunk.normals.reserve(n / 8 + 1);
        mChunk.uvs.reserve(n / 4 + 1);
        mChunk.cornerPositions.reserve(n / 2 + 1);
        mChunk.faceSides.reserve(n / 3 + 1);
    }

    void run() {
        while (mPos < mEnd) {
            if (!parseLine()) {
                mChunk.errorLine = mChunk.lines + 1;
                break;
            }
            skipToLineEnd();
            if (mPos < mEnd) ++mPos, ++mChunk.lines;
        }
        if (!mChunk.colors.empty()) mChunk.colors.resize(mChunk.positions.size(), glm::vec3(1.0f));
    }

private:
    static bool isBlank(char c) {
        return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
    }
    bool atLineEnd() const { return mPos >= mEnd || *mPos == '\n'; }
    bool atWordEnd() const { return atLineEnd() || isBlank(*mPos); }
    void skipBlanks() {
        while (mPos < mEnd && isBlank(*mPos)) ++mPos;
    }
    void skipToLineEnd() {
        if (atLineEnd()) return;
        const void* nl = std::memchr(mPos, '\n', size_t(mEnd - mPos));
        mPos = nl ? static_cast<const char*>(nl) : mEnd;
    }
    // The rest of the line without its surrounding blanks.
    std::string restOfLine() {
        skipBlanks();
        const char* start = mPos;
        skipToLineEnd();
        const char* stop = mPos;
        while (stop > start && isBlank(stop[-1])) --stop;
        return std::string(start, size_t(stop - start));
    }

    bool fail(std::string problem) {
        mChunk.error = std::move(problem);
        return false;
    }

    // Reads up to `max` numbers (more are ignored); fails on a word that is not one or on NaN or
    // infinity.
    bool numbers(double* out, int max, int& count, const char* what) {
        count = 0;
        for (;;) {
            skipBlanks();
            if (atLineEnd() || count == max) return true;
            const char* start = mPos < mEnd && *mPos == '+' ? mPos + 1 : mPos;
            if (shortDecimal(start, out[count]) && atWordEnd()) {
                ++count; // finite by construction
                continue;
            }
            const auto [stop, ec] = std::from_chars(start, mEnd, out[count]);
            mPos = stop;
            if (ec != std::errc() || !atWordEnd())
                return fail(std::string("bad number in ") + what + " line");
            if (!std::isfinite(out[count])) return fail(std::string("NaN or infinite ") + what);
            ++count;
        }
    }

    // A plain decimal ("-0.123456", "12", "3.5": no exponent) of at most 15 significant digits
    // and at most 22 after the point, read as std::from_chars would: the digits are an exact
    // double and so is the power of ten, so one division is correctly rounded (Clinger's fast
    // path), the same double bit for bit. False, with nothing consumed, for anything else.
    bool shortDecimal(const char* p, double& value) {
        static constexpr double kPowers[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                               1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                               1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
        const bool negative = p < mEnd && *p == '-';
        p += negative;
        uint64_t digits = 0;
        int count = 0, fraction = 0;
        const char* start = p;
        while (p < mEnd && unsigned(*p - '0') < 10)
            digits = digits * 10 + uint64_t(*p++ - '0'), ++count;
        const bool integerPart = p > start;
        if (p < mEnd && *p == '.') {
            const char* dot = ++p;
            while (p < mEnd && unsigned(*p - '0') < 10)
                digits = digits * 10 + uint64_t(*p++ - '0'), ++count;
            fraction = int(p - dot);
            if (!integerPart && fraction == 0) return false;
        } else if (!integerPart) {
            return false;
        }
        if (count > 15 || fraction > 22 || (p < mEnd && (*p == 'e' || *p == 'E'))) return false;
        const double magnitude = double(digits) / kPowers[fraction];
        value = negative ? -magnitude : magnitude;
        mPos = p;
        return true;
    }

    bool parseLine() {
        skipBlanks();
        if (atLineEnd()) return true;
        const char* word = mPos;
        while (!atWordEnd()) ++mPos;
        const std::string_view keyword(word, size_t(mPos - word));
        double v[7];
        int n = 0;
        if (keyword == "v") {
            if (!numbers(v, 7, n, "position")) return false;
            if (n < 3) return fail("vertex line has fewer than 3 coordinates");
            if (n >= 6) { // x y z r g b, or x y z w r g b
                if (mChunk.colors.empty())
                    mChunk.colors.assign(mChunk.positions.size(), glm::vec3(1.0f));
                const int c = n == 6 ? 3 : 4;
                mChunk.colors.emplace_back(float(v[c]), float(v[c + 1]), float(v[c + 2]));
            } else if (!mChunk.colors.empty()) {
                mChunk.colors.emplace_back(1.0f);
            }
            mChunk.positions.emplace_back(float(v[0]), float(v[1]), float(v[2]));
        } else if (keyword == "vt") {
            if (!numbers(v, 3, n, "UV")) return false;
            if (n < 1) return fail("texture coordinate line has no coordinates");
            mChunk.uvs.emplace_back(float(v[0]), n > 1 ? float(v[1]) : 0.0f);
        } else if (keyword == "vn") {
            if (!numbers(v, 3, n, "normal")) return false;
            if (n < 3) return fail("normal line has fewer than 3 coordinates");
            mChunk.normals.emplace_back(float(v[0]), float(v[1]), float(v[2]));
        } else if (keyword == "f") {
            return parseFace();
        } else if (keyword == "o" || keyword == "g") {
            mChunk.statements.push_back(
                {ObjStatement::kPart, mChunk.faceSides.size(), restOfLine()});
        } else if (keyword == "usemtl") {
            mChunk.statements.push_back(
                {ObjStatement::kMaterial, mChunk.faceSides.size(), restOfLine()});
        } else if (keyword == "mtllib") {
            mChunk.statements.push_back(
                {ObjStatement::kLibrary, mChunk.faceSides.size(), restOfLine()});
        }
        return true; // comments and statements meso keeps nothing of (s, l, p, vp, curves)
    }

    // Index `field` (0 position, 1 UV, 2 normal) of the last corner: positive counts from 1,
    // negative back from the last entry read.
    bool index(int field, size_t localCount) {
        const size_t corner = mChunk.cornerPositions.size() - 1;
        ChunkVector<uint32_t>& words = mChunk.field(field);
        if (words.empty()) { // the chunk's first UV or normal index: room for every corner
            words.reserve(mChunk.cornerPositions.capacity());
            words.resize(corner + 1);
            std::fill(words.begin(), words.end(), kObjNoIndex);
        }
        bool negative = false;
        if (mPos < mEnd && (*mPos == '-' || *mPos == '+')) negative = *mPos++ == '-';
        if (mPos >= mEnd || *mPos < '0' || *mPos > '9') return fail("bad index in face");
        uint64_t value = 0;
        while (mPos < mEnd && *mPos >= '0' && *mPos <= '9') {
            value = value * 10 + uint64_t(*mPos++ - '0');
            if (value >= kObjNoIndex) return fail("face index too large");
        }
        if (value == 0) return fail("index 0 in face (OBJ counts from 1)");
        if (!negative) {
            words[corner] = uint32_t(value - 1);
            return true;
        }
        const int64_t local = int64_t(localCount) - int64_t(value);
        if (local < INT32_MIN) return fail("face index too large");
        words[corner] = uint32_t(int32_t(local));
        mChunk.relativeFields.push_back(4 * corner + size_t(field));
        return true;
    }

    bool parseFace() {
        uint32_t sides = 0;
        for (;;) {
            skipBlanks();
            if (atLineEnd()) break;
            mChunk.cornerPositions.push_back(kObjNoIndex);
            if (!mChunk.cornerUvs.empty()) mChunk.cornerUvs.push_back(kObjNoIndex);
            if (!mChunk.cornerNormals.empty()) mChunk.cornerNormals.push_back(kObjNoIndex);
            if (!index(0, mChunk.positions.size())) return false;
            if (mPos < mEnd && *mPos == '/') {
                ++mPos;
                if (mPos < mEnd && *mPos == '/') { // v//n
                    ++mPos;
                    if (!index(2, mChunk.normals.size())) return false;
                } else if (!atWordEnd()) { // v/t or v/t/n
                    if (!index(1, mChunk.uvs.size())) return false;
                    if (mPos < mEnd && *mPos == '/') {
                        ++mPos;
                        if (!index(2, mChunk.normals.size())) return false;
                    }
                }
            }
            if (!atWordEnd()) return fail("bad face corner");
            ++sides;
        }
        mChunk.faceSides.push_back(sides);
        return true;
    }

    const char* mPos;
    const char* mEnd;
    ObjChunk& mChunk;
};

} // namespace

std::vector<std::span<const char>> splitObjAtLines(std::span<const char> text, size_t chunkBytes) {
    std::vector<std::span<const char>> chunks;
    size_t begin = 0;
    while (begin < text.size()) {
        size_t end = std::min(text.size(), begin + std::max<size_t>(chunkBytes, 1));
        if (end < text.size()) {
            const void* nl = std::memchr(text.data() + end, '\n', text.size() - end);
            end = nl ? size_t(static_cast<const char*>(nl) - text.data()) + 1 : text.size();
        }
        chunks.push_back(text.subspan(begin, end - begin));
        begin = end;
    }
    return chunks;
}

void parseObjChunk(std::span<const char> text, ObjChunk& chunk) {
    ObjChunkParser(text, chunk).run();
}

} // namespace meso
