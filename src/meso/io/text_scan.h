// Line-by-line scanning of text formats (OBJ, MTL, ASCII PLY and STL) in place: words and
// numbers are read without copies, numbers correctly rounded (std::from_chars).
#pragma once

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string_view>

namespace meso {

class TextScanner {
public:
    explicit TextScanner(std::span<const char> text)
        : mNext(text.data()), mEnd(text.data() + text.size()) {}

    // Moves to the next line (false at the end of the text). Lines end at '\n'; a '\r' before
    // it is dropped. Counts lines from 1.
    bool nextLine() {
        if (mNext >= mEnd) return false;
        const void* nl = std::memchr(mNext, '\n', size_t(mEnd - mNext));
        mPos = mNext;
        mLineEnd = nl ? static_cast<const char*>(nl) : mEnd;
        mNext = mLineEnd + 1;
        if (mLineEnd > mPos && mLineEnd[-1] == '\r') --mLineEnd;
        ++mLine;
        return true;
    }
    size_t line() const { return mLine; }
    // Where the line after the current one starts (one past the text's end after the last).
    const char* nextLineStart() const { return mNext; }

    // The next word of the line (empty at its end), after spaces and tabs.
    std::string_view word() {
        skipBlanks();
        const char* start = mPos;
        while (mPos < mLineEnd && !isBlank(*mPos)) ++mPos;
        return {start, size_t(mPos - start)};
    }
    // The rest of the line without its leading and trailing blanks.
    std::string_view rest() {
        skipBlanks();
        const char* end = mLineEnd;
        while (end > mPos && isBlank(end[-1])) --end;
        std::string_view r(mPos, size_t(end - mPos));
        mPos = mLineEnd;
        return r;
    }
    bool atLineEnd() {
        skipBlanks();
        return mPos >= mLineEnd;
    }

    // Reads one number as a word; false (nothing consumed) if the next word is not a number.
    // "nan" and "inf" parse (the caller decides); a leading '+' is allowed.
    bool number(double& value) {
        skipBlanks();
        const char* p = mPos;
        if (p < mLineEnd && *p == '+') ++p;
        const auto [end, ec] = std::from_chars(p, mLineEnd, value);
        if (ec != std::errc() || (end < mLineEnd && !isBlank(*end))) return false;
        mPos = end;
        return true;
    }
    // Reads a signed decimal integer that ends at a blank, '/' or the line's end.
    bool integer(int64_t& value) {
        const char* p = mPos;
        if (p < mLineEnd && *p == '+') ++p;
        const auto [end, ec] = std::from_chars(p, mLineEnd, value);
        if (ec != std::errc()) return false;
        mPos = end;
        return true;
    }
    bool consume(char c) {
        if (mPos < mLineEnd && *mPos == c) {
            ++mPos;
            return true;
        }
        return false;
    }
    bool atBlankOrEnd() const { return mPos >= mLineEnd || isBlank(*mPos); }
    void skipBlanks() {
        while (mPos < mLineEnd && isBlank(*mPos)) ++mPos;
    }

    static bool isBlank(char c) {
        return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
    }

private:
    const char* mNext;
    const char* mEnd;
    const char* mPos = nullptr;
    const char* mLineEnd = nullptr;
    size_t mLine = 0;
};

} // namespace meso
