#include "io/AtomicFile.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace shizuku::io {

namespace {
std::runtime_error ioError(const std::filesystem::path& file, const std::string& what, int err) {
    return std::runtime_error(fmt::format("cannot write '{}': {}: {}", file.string(), what, std::strerror(err)));
}

void removeQuietly(const std::filesystem::path& tmp) { ::unlink(tmp.c_str()); }

// O_EXCL | O_NOFOLLOW: never reuse or follow what is already there. One retry after unlinking
// it (unlink removes a symbolic link itself, not its target).
int openTemporary(const std::filesystem::path& tmp, const std::filesystem::path& file) {
    const int flags = O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC;
    int fd = ::open(tmp.c_str(), flags, 0644);
    if (fd < 0 && errno == EEXIST && ::unlink(tmp.c_str()) == 0) fd = ::open(tmp.c_str(), flags, 0644);
    if (fd < 0) throw ioError(file, fmt::format("cannot create '{}'", tmp.string()), errno);
    return fd;
}

// rename() is atomic with respect to crashes of this process; fsync makes it hold across a power
// loss too (otherwise the rename may reach the disk before the data does).
void syncFile(const std::filesystem::path& tmp, const std::filesystem::path& file) {
    int fd = ::open(tmp.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) throw ioError(file, fmt::format("cannot open '{}'", tmp.string()), errno);
    int rc = ::fsync(fd);
    int err = errno;
    ::close(fd);
    if (rc != 0) throw ioError(file, "fsync failed", err);
}
} // namespace

std::filesystem::path temporaryPath(const std::filesystem::path& file) {
    std::filesystem::path tmp = file;
    tmp += ".tmp";
    return tmp;
}

std::filesystem::path createTemporary(const std::filesystem::path& file) {
    const std::filesystem::path tmp = temporaryPath(file);
    ::close(openTemporary(tmp, file));
    return tmp;
}

void commitTemporary(const std::filesystem::path& tmp, const std::filesystem::path& file) {
    try {
        syncFile(tmp, file);
    } catch (...) {
        removeQuietly(tmp);
        throw;
    }
    if (std::rename(tmp.c_str(), file.c_str()) != 0) {
        const int err = errno;
        removeQuietly(tmp);
        throw ioError(file, fmt::format("rename from '{}' failed", tmp.string()), err);
    }
}

void writeFileAtomically(const std::filesystem::path& file, std::string_view content) {
    AtomicFile out(file);
    if (!content.empty()) std::fwrite(content.data(), 1, content.size(), out.stream());
    out.commit();
}

AtomicFile::AtomicFile(const std::filesystem::path& file) : file_(file), tmp_(temporaryPath(file)) {
    const int fd = openTemporary(tmp_, file_);
    stream_ = ::fdopen(fd, "wb");
    if (!stream_) {
        const int err = errno;
        ::close(fd);
        removeQuietly(tmp_);
        throw ioError(file_, "fdopen failed", err);
    }
}

AtomicFile::~AtomicFile() {
    if (!stream_) return;
    std::fclose(stream_);
    removeQuietly(tmp_);
}

void AtomicFile::commit() {
    std::FILE* f = stream_;
    stream_ = nullptr;
    const bool wrote = std::ferror(f) == 0 && std::fflush(f) == 0;
    const int err = errno;
    if (std::fclose(f) != 0 || !wrote) {
        removeQuietly(tmp_);
        throw ioError(file_, "write failed", wrote ? errno : (err ? err : EIO));
    }
    commitTemporary(tmp_, file_);
}

} // namespace shizuku::io
