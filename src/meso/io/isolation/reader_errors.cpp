#include <meso/io/isolation/reader_errors.h>

#include <cstring>
#include <filesystem>
#include <sstream>
#include <sys/wait.h>

namespace meso {

double defaultReaderTimeout(const std::string& path) {
    std::error_code error;
    const double megabytes = double(std::filesystem::file_size(path, error)) / 1e6;
    return 60.0 + 2.0 * (error ? 0.0 : megabytes);
}

Error readerCrashError(const std::string& path, const std::string& reader, int status) {
    return inputError(path, reader + " crashed on this file (" + strsignal(WTERMSIG(status)) + ")");
}

Error readerTimeoutError(const std::string& path, const std::string& reader, double seconds) {
    std::ostringstream text;
    text << reader << " did not finish in " << seconds << " s on this file";
    return inputError(path, text.str());
}

} // namespace meso
