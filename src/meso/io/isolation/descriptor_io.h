// Whole transfers over a socket or file descriptor, retried across interrupts and short counts:
// what meso and its reader processes (image_reader_process.h) use to talk.
#pragma once

#include <chrono>
#include <cstddef>
#include <optional>

namespace meso {

// All `size` bytes, or false. MSG_NOSIGNAL: a peer that died must not end this process with
// SIGPIPE.
bool sendAll(int socket, const char* data, size_t size);

// sendAll, with the descriptor `fd` passed along with the first byte (SCM_RIGHTS): the peer
// gets its own copy of it.
bool sendAllWithDescriptor(int socket, const char* data, size_t size, int fd);

// All `size` bytes (before `deadline`, where one is given). kFailed: the peer closed its end
// (it died) or the socket failed.
enum class Receive { kDone, kFailed, kTimedOut };
Receive receiveAll(int socket, char* data, size_t size,
                   std::optional<std::chrono::steady_clock::time_point> deadline = {});

// receiveAll without a deadline, keeping a descriptor that came with the bytes in `fd` (-1 for
// none; a second one is closed). Plain receives drop descriptors sent with sendAllWithDescriptor.
Receive receiveAllWithDescriptor(int socket, char* data, size_t size, int& fd);

} // namespace meso
