#include "batch/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "core/error.h"

namespace mocapnav::batch {
namespace {

std::string HostName() {
    char name[256] = {};
    if (gethostname(name, sizeof(name) - 1) != 0) return "unknown";
    return name;
}

// What the holder wrote in the file: "pid 123 on host x" (or less, while it is writing).
std::string Holder(int fd) {
    char text[512] = {};
    const ssize_t n = pread(fd, text, sizeof(text) - 1, 0);
    std::string s(text, n > 0 ? static_cast<size_t>(n) : 0);
    while (!s.empty() && (s.back() == '\n' || s.back() == '\0')) s.pop_back();
    return s.empty() ? "a process that has not yet said which" : s;
}

}  // namespace

OutputLock::OutputLock(const std::filesystem::path& output) {
    const std::filesystem::path file = output / kOutputLockFile;
    // Close-on-exec: the workers must not inherit (and outlive the batch holding) the lock.
    fd_ = open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
        throw core::InputError({file.string()},
                               fmt::format("cannot open the batch lock: {}", std::strerror(errno)));
    if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        const int err = errno;
        const std::string holder = err == EWOULDBLOCK ? Holder(fd_) : std::strerror(err);
        close(fd_);
        fd_ = -1;
        throw core::InputError(
            {output.string()},
            fmt::format("another batch is writing into this folder ({}); wait for it to finish "
                        "or give another -o",
                        holder));
    }
    const std::string me = fmt::format("pid {} on host {}\n", getpid(), HostName());
    if (ftruncate(fd_, 0) != 0 || pwrite(fd_, me.data(), me.size(), 0) < 0) {
        // The lock holds without the note; a refused batch then names no holder.
    }
}

OutputLock::~OutputLock() {
    if (fd_ >= 0) close(fd_);  // releases the lock
}

}  // namespace mocapnav::batch
