#include <meso/io/descriptor_io.h>

#include <algorithm>
#include <cerrno>
#include <poll.h>
#include <sys/socket.h>

namespace meso {

bool sendAll(int socket, const char* data, size_t size) {
    while (size > 0) {
        const ssize_t n = ::send(socket, data, size, MSG_NOSIGNAL);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        data += n, size -= size_t(n);
    }
    return true;
}

Receive receiveAll(int socket, char* data, size_t size,
                   std::optional<std::chrono::steady_clock::time_point> deadline) {
    while (size > 0) {
        if (deadline) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                                  *deadline - std::chrono::steady_clock::now())
                                  .count();
            if (left <= 0) return Receive::kTimedOut;
            pollfd p{socket, POLLIN, 0};
            const int ready = ::poll(&p, 1, int(std::min<long long>(left, 1000)));
            if (ready < 0 && errno != EINTR) return Receive::kFailed;
            if (ready <= 0) continue;
        }
        const ssize_t n = ::recv(socket, data, size, 0);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return Receive::kFailed;
        data += n, size -= size_t(n);
    }
    return Receive::kDone;
}

} // namespace meso
