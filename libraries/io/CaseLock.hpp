#pragma once
// One writer per case: a process that writes into a case directory (sphSolve running it, sphInit,
// sphSample) first holds an advisory write lock (fcntl F_SETLK) on <case>/.shizuku.lock, a file
// holding the holder's pid and program. A second one is refused at once, naming the holder's pid
// (from F_GETLK, so it is right even before the holder has written the file). The kernel drops
// the lock when the holder exits however it exits, SIGKILL included; the file itself stays (it
// is not the lock, and removing it would race with the next process that opens it).
#include <filesystem>
#include <string>

namespace shizuku::io {

class CaseLock {
public:
    // Takes the lock on <dir>/.shizuku.lock for `program` or throws std::runtime_error naming
    // the holder's pid. The file is opened with O_NOFOLLOW and must be a regular file.
    CaseLock(const std::filesystem::path& dir, const std::string& program);
    ~CaseLock(); // closing the descriptor releases the lock
    CaseLock(const CaseLock&) = delete;
    CaseLock& operator=(const CaseLock&) = delete;

    static constexpr const char* fileName = ".shizuku.lock";

private:
    int fd_ = -1;
};

} // namespace shizuku::io
