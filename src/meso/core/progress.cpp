#include <meso/core/progress.h>

#include <cstdio>
#include <unistd.h>

namespace meso {

namespace {
std::atomic<bool> gQuiet{false};
}

void Progress::setQuiet(bool quiet) { gQuiet = quiet; }

bool Progress::enabled() { return !gQuiet && isatty(STDERR_FILENO); }

Progress::Progress(std::string label, uint64_t total, std::string unit)
    : mLabel(std::move(label)), mUnit(std::move(unit)), mTotal(total),
      mStart(std::chrono::steady_clock::now()), mActive(enabled()) {}

Progress::~Progress() { finish(); }

void Progress::advance(uint64_t done) {
    const uint64_t now = mDone.fetch_add(done) + done;
    if (!mActive) return;
    const int64_t ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                           std::chrono::steady_clock::now() - mStart)
                           .count();
    int64_t last = mLastDrawMs.load();
    if (ms - last < 100 || !mLastDrawMs.compare_exchange_strong(last, ms)) return;
    draw(now, false);
}

void Progress::finish() {
    if (!mActive || mFinished) return;
    mFinished = true;
    if (mDrawn) draw(mDone.load(), true);
}

void Progress::draw(uint64_t done, bool final) {
    std::lock_guard lock(mDrawMutex);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - mStart).count();
    const double fraction = mTotal ? double(done) / double(mTotal) : 1.0;
    const int width = 30;
    const int filled = int(fraction * width + 0.5);
    char bar[width + 1];
    for (int i = 0; i < width; ++i) bar[i] = i < filled ? '#' : '.';
    bar[width] = 0;
    const double rate = seconds > 0 ? double(done) / seconds : 0.0;
    const double left = rate > 0 && done < mTotal ? double(mTotal - done) / rate : 0.0;
    const char* prefix = rate >= 1e6 ? "M" : rate >= 1e3 ? "k" : "";
    const double shown = rate >= 1e6 ? rate / 1e6 : rate >= 1e3 ? rate / 1e3 : rate;
    std::fprintf(stderr, "\r%s [%s] %5.1f%%  %.1f %s%s/s  %.0fs left   ", mLabel.c_str(), bar,
                 fraction * 100.0, shown, prefix, mUnit.c_str(), left);
    if (final) std::fputc('\n', stderr);
    std::fflush(stderr);
    mDrawn = true;
}

} // namespace meso
