// Progress on stderr for long work: a bar with percent, rate and time left, redrawn at most
// ten times a second, only when stderr is a terminal and the user did not ask for --quiet.
// advance() is thread-safe and cheap enough to call once per chunk of work.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace meso {

class Progress {
public:
    // `unit` names what is counted ("texels", "rays").
    Progress(std::string label, uint64_t total, std::string unit = "items");
    ~Progress(); // finishes the line if anything was drawn

    void advance(uint64_t done);
    void finish();

    // Global switch set by the CLI's --quiet; also off when stderr is not a terminal.
    static void setQuiet(bool quiet);
    static bool enabled();

private:
    void draw(uint64_t done, bool final);

    std::string mLabel;
    std::string mUnit;
    uint64_t mTotal;
    std::atomic<uint64_t> mDone{0};
    std::chrono::steady_clock::time_point mStart;
    std::atomic<int64_t> mLastDrawMs{-1000};
    std::mutex mDrawMutex;
    bool mActive;
    bool mDrawn = false;
    bool mFinished = false;
};

} // namespace meso
