#include "io/CasePaths.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace shizuku::io {

namespace fs = std::filesystem;

namespace {

// Component-wise prefix test (a string prefix would take /case2 for inside /case).
bool within(const fs::path& root, const fs::path& p) {
    auto r = root.begin(), q = p.begin();
    for (; r != root.end(); ++r, ++q) {
        if (r->empty()) continue; // a trailing separator
        if (q == p.end() || *r != *q) return false;
    }
    return true;
}

// An open directory descriptor, closed when it goes out of scope.
struct Fd {
    int fd = -1;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

} // namespace

fs::path confined(const fs::path& root, const std::string& relative, const char* what) {
    const fs::path rel(relative);
    if (relative.empty()) throw OutsideRoot("an empty path names no file");
    if (rel.is_absolute()) {
        throw OutsideRoot(fmt::format("'{}' is an absolute path; give a path inside the {} directory, relative to it",
                                      relative, what));
    }
    const fs::path lexical = rel.lexically_normal();
    if (!lexical.empty() && *lexical.begin() == "..") {
        throw OutsideRoot(fmt::format("'{}' leaves the {} directory ('..' climbs above it); give a path inside it",
                                      relative, what));
    }
    const fs::path path = root / rel;
    std::error_code ec;
    const fs::path realRoot = fs::canonical(root, ec);
    if (ec) throw OutsideRoot(fmt::format("the {} directory '{}' cannot be resolved: {}", what, root.string(), ec.message()));
    // Every prefix that exists is resolved; a link anywhere in it must land inside the root.
    fs::path prefix = root;
    for (const auto& part : lexical) {
        prefix /= part;
        const fs::file_status link = fs::symlink_status(prefix, ec);
        if (ec || !fs::exists(link)) break; // the rest does not exist yet
        if (!fs::is_symlink(link)) continue;
        const fs::path target = fs::weakly_canonical(prefix, ec);
        if (ec || !fs::exists(prefix, ec)) {
            throw OutsideRoot(fmt::format("'{}' goes through a dangling symbolic link '{}'", relative,
                                          prefix.lexically_relative(root).string()));
        }
        if (!within(realRoot, target)) {
            throw OutsideRoot(fmt::format("'{}' leaves the {} directory: '{}' is a symbolic link to '{}'", relative, what,
                                          prefix.lexically_relative(root).string(), target.string()));
        }
    }
    return path;
}

fs::path outputDirectory(const fs::path& root, const fs::path& relative) {
    Fd dir{::open(root.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)};
    if (dir.fd < 0) {
        throw OutsideRoot(fmt::format("cannot open the directory '{}': {}", root.string(), std::strerror(errno)));
    }
    fs::path done; // relative to root, for messages
    for (const auto& part : relative.lexically_normal()) {
        if (part.empty() || part == ".") continue;
        done /= part;
        if (part == ".." || part.is_absolute()) {
            throw OutsideRoot(fmt::format("'{}' is not a directory inside '{}'", relative.string(), root.string()));
        }
        if (::mkdirat(dir.fd, part.c_str(), 0755) != 0 && errno != EEXIST) {
            throw OutsideRoot(fmt::format("cannot create the directory '{}': {}", (root / done).string(), std::strerror(errno)));
        }
        Fd next{::openat(dir.fd, part.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC)};
        if (next.fd < 0) {
            const int err = errno;
            struct stat st {};
            const bool link = ::fstatat(dir.fd, part.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISLNK(st.st_mode);
            throw OutsideRoot(link ? fmt::format("'{}' is a symbolic link: output goes only into real "
                                                 "directories, never through a link; remove the link",
                                                 done.string())
                                   : fmt::format("cannot use '{}' as a directory: {}", (root / done).string(), std::strerror(err)));
        }
        std::swap(dir.fd, next.fd);
    }
    return root / relative;
}

} // namespace shizuku::io
