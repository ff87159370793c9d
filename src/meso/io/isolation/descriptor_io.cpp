#include <meso/io/isolation/descriptor_io.h>

#include <algorithm>
#include <cerrno>
#include <poll.h>
#include <cstring>
#include <sys/socket.h>
#include <unistd.h>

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

bool sendAllWithDescriptor(int socket, const char* data, size_t size, int fd) {
    if (size == 0) return false;
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(int))] = {};
    iovec first{const_cast<char*>(data), 1};
    msghdr message{};
    message.msg_iov = &first;
    message.msg_iovlen = 1;
    message.msg_control = control;
    message.msg_controllen = sizeof control;
    cmsghdr* header = CMSG_FIRSTHDR(&message);
    header->cmsg_level = SOL_SOCKET;
    header->cmsg_type = SCM_RIGHTS;
    header->cmsg_len = CMSG_LEN(sizeof(int));
    std::memcpy(CMSG_DATA(header), &fd, sizeof fd);
    ssize_t n = 0;
    while ((n = ::sendmsg(socket, &message, MSG_NOSIGNAL)) < 0 && errno == EINTR) {
    }
    return n == 1 && sendAll(socket, data + 1, size - 1);
}

Receive receiveAllWithDescriptor(int socket, char* data, size_t size, int& fd) {
    fd = -1;
    while (size > 0) {
        alignas(cmsghdr) char control[CMSG_SPACE(sizeof(int))] = {};
        iovec part{data, size};
        msghdr message{};
        message.msg_iov = &part;
        message.msg_iovlen = 1;
        message.msg_control = control;
        message.msg_controllen = sizeof control;
        const ssize_t n = ::recvmsg(socket, &message, MSG_CMSG_CLOEXEC);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return Receive::kFailed;
        for (cmsghdr* h = CMSG_FIRSTHDR(&message); h; h = CMSG_NXTHDR(&message, h)) {
            if (h->cmsg_level != SOL_SOCKET || h->cmsg_type != SCM_RIGHTS) continue;
            int received = -1;
            std::memcpy(&received, CMSG_DATA(h), sizeof received);
            if (fd < 0)
                fd = received;
            else
                ::close(received);
        }
        data += n, size -= size_t(n);
    }
    return Receive::kDone;
}

} // namespace meso
