#include "io/CaseLock.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace shizuku::io {

namespace {
struct flock wholeFile(short type) {
    struct flock l {};
    l.l_type = type;
    l.l_whence = SEEK_SET; // l_start = l_len = 0: the whole file
    return l;
}

// What the holder wrote, "<pid> <program>", for the message when F_GETLK cannot say.
std::string contents(int fd) {
    char buffer[128] = {};
    const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
    std::string s(buffer, n > 0 ? static_cast<std::size_t>(n) : 0);
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
}
} // namespace

CaseLock::CaseLock(const std::filesystem::path& dir, const std::string& program) {
    const std::filesystem::path file = dir / fileName;
    // O_NONBLOCK: a FIFO planted under the name must not hang the open.
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK, 0644);
    if (fd_ < 0) {
        throw std::runtime_error(fmt::format("cannot open the case lock '{}': {}{}", file.string(), std::strerror(errno),
                                             errno == ELOOP ? " (it is a symbolic link; remove it)" : ""));
    }
    struct stat st {};
    if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd_);
        throw std::runtime_error(fmt::format("the case lock '{}' is not a regular file; remove it", file.string()));
    }
    struct flock l = wholeFile(F_WRLCK);
    if (::fcntl(fd_, F_SETLK, &l) != 0) {
        const int err = errno;
        struct flock holder = wholeFile(F_WRLCK);
        const bool known = ::fcntl(fd_, F_GETLK, &holder) == 0 && holder.l_type != F_UNLCK;
        const std::string written = contents(fd_);
        ::close(fd_);
        if (err != EAGAIN && err != EACCES) {
            throw std::runtime_error(fmt::format("cannot lock '{}': {}", file.string(), std::strerror(err)));
        }
        // The kernel's word for the pid; the file's for the program ("<pid> <program>").
        const std::string pid = known ? std::to_string(holder.l_pid) : written.substr(0, written.find(' '));
        const std::size_t space = written.find(' ');
        const std::string program = space == std::string::npos ? "" : written.substr(space + 1);
        throw std::runtime_error(fmt::format(
            "the case '{}' is in use by process {}{}: it holds the lock '{}'. One process at a time writes into a "
            "case; wait for it to finish or stop it",
            dir.string(), pid.empty() ? "(unknown pid)" : pid, program.empty() ? "" : fmt::format(" ({})", program),
            file.string()));
    }
    const std::string line = fmt::format("{} {}\n", ::getpid(), program);
    // Best effort: the lock holds without the pid in the file, and F_GETLK still names the holder.
    [[maybe_unused]] const bool recorded =
        ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, line.data(), line.size(), 0) == static_cast<ssize_t>(line.size());
}

CaseLock::~CaseLock() {
    if (fd_ >= 0) ::close(fd_);
}

} // namespace shizuku::io
