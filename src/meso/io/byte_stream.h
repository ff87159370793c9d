// Flat byte streams for handing values between two processes of the same meso build (a reader
// child and its parent): raw copies, counts as uint64, strings and arrays as count + bytes. The
// reader fails, never reads past the end, on a stream cut short.
#pragma once

#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

namespace meso {

class ByteWriter {
public:
    explicit ByteWriter(std::vector<char>& out) : mOut(out) {}
    void raw(const void* data, size_t size) {
        if (size == 0) return;
        const size_t at = mOut.size();
        mOut.resize(at + size);
        std::memcpy(mOut.data() + at, data, size);
    }
    void count(uint64_t n) { raw(&n, sizeof n); }
    template <class T>
    void array(const std::vector<T>& v) {
        count(v.size());
        if (!v.empty()) raw(v.data(), v.size() * sizeof(T));
    }
    void string(const std::string& s) {
        count(s.size());
        raw(s.data(), s.size());
    }

private:
    std::vector<char>& mOut;
};

class ByteReader {
public:
    explicit ByteReader(std::span<const char> in) : mIn(in) {}
    bool raw(void* data, size_t size) {
        if (size > mIn.size() - mPos) return false;
        if (size) std::memcpy(data, mIn.data() + mPos, size);
        mPos += size;
        return true;
    }
    bool count(uint64_t& n) { return raw(&n, sizeof n); }
    template <class T>
    bool array(std::vector<T>& v) {
        uint64_t n = 0;
        if (!count(n) || n > (mIn.size() - mPos) / sizeof(T)) return false;
        v.resize(n);
        return raw(v.data(), n * sizeof(T));
    }
    bool string(std::string& s) {
        uint64_t n = 0;
        if (!count(n) || n > mIn.size() - mPos) return false;
        s.resize(n);
        return raw(s.data(), n);
    }
    bool done() const { return mPos == mIn.size(); }

private:
    std::span<const char> mIn;
    size_t mPos = 0;
};

} // namespace meso
