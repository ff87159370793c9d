#include "forked_reader.h"

#include <meso/io/isolation/reader_errors.h>
#include <meso/io/mapped_file.h>
#include <meso/io/mesh/mesh_stream.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

namespace meso {

namespace {

bool writeAll(int fd, const char* data, size_t size) {
    while (size > 0) {
        const ssize_t n = ::write(fd, data, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        data += n, size -= size_t(n);
    }
    return true;
}

[[noreturn]] void runChild(int fd, const std::function<Result<Mesh>()>& reader) {
    Result<Mesh> mesh = reader();
    std::vector<char> out;
    if (mesh) {
        out.push_back('M');
        const std::vector<char> bytes = encodeMesh(*mesh);
        out.insert(out.end(), bytes.begin(), bytes.end());
    } else {
        out.push_back('E');
        const Error& e = mesh.error();
        out.insert(out.end(), e.problem.begin(), e.problem.end());
        out.push_back('\0');
        out.insert(out.end(), e.place.begin(), e.place.end());
    }
    _exit(writeAll(fd, out.data(), out.size()) ? 0 : 1);
}

} // namespace

Result<Mesh> readMeshInChild(const std::string& path, const MeshFileReader& reader,
                             const std::string& importer, double timeoutSeconds) {
    MESO_TRY(checkReadableFile(path));
    if (timeoutSeconds <= 0) timeoutSeconds = meso::defaultReaderTimeout(path);
    return runMeshReaderInChild(
        path, [&] { return reader(path); }, importer, timeoutSeconds);
}

Result<Mesh> runMeshReaderInChild(const std::string& path,
                                  const std::function<Result<Mesh>()>& reader,
                                  const std::string& importer, double timeoutSeconds) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) return inputError(path, "cannot start " + importer);
    std::fflush(nullptr); // the child must not write the parent's buffered output again
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(fds[0]), ::close(fds[1]);
        return inputError(path, "cannot start " + importer);
    }
    if (pid == 0) {
        ::close(fds[0]);
        // The reader's own messages (Assimp prints its assertion failures) would break the
        // one-line error rule and could mix into the parent's output: they go nowhere.
        const int devNull = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
        if (devNull >= 0) ::dup2(devNull, STDOUT_FILENO), ::dup2(devNull, STDERR_FILENO);
        // A crash ends the child at once: handlers the parent installed (a crash reporter, a
        // sanitizer's or a fuzzer's) would otherwise report it as the parent's own.
        for (const int signal : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL})
            std::signal(signal, SIG_DFL);
        runChild(fds[1], reader);
    }
    ::close(fds[1]);
    std::vector<char> reply;
    bool timedOut = false;
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
    for (;;) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                              deadline - std::chrono::steady_clock::now())
                              .count();
        if (left <= 0) {
            timedOut = true;
            break;
        }
        pollfd p{fds[0], POLLIN, 0};
        const int ready = ::poll(&p, 1, int(std::min<long long>(left, 1000)));
        if (ready < 0 && errno != EINTR) break;
        if (ready <= 0) continue;
        char block[1 << 16];
        const ssize_t n = ::read(fds[0], block, sizeof block);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        reply.insert(reply.end(), block, block + n);
    }
    ::close(fds[0]);
    if (timedOut) ::kill(pid, SIGKILL);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (timedOut) return meso::readerTimeoutError(path, importer, timeoutSeconds);
    if (WIFSIGNALED(status)) return meso::readerCrashError(path, importer, status);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || reply.empty())
        return inputError(path, importer + " failed on this file");
    if (reply[0] == 'E') {
        const std::string text(reply.begin() + 1, reply.end());
        const size_t split = text.find('\0');
        return inputError(path, text.substr(0, split),
                          split == std::string::npos ? "" : text.substr(split + 1));
    }
    if (reply[0] != 'M') return inputError(path, importer + " failed on this file");
    return decodeMesh(std::span<const char>(reply).subspan(1), path);
}

} // namespace meso
