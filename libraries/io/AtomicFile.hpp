#pragma once
// Output files are replaced, never edited in place: the new content goes to "<file>.tmp", is
// flushed to disk and then renamed over <file>. A crash (or a full disk) therefore leaves either
// the old file or the new one, never a half-written one that ParaView or a restart would choke on.
//
// The temporary is created with O_CREAT | O_EXCL | O_NOFOLLOW: whatever sits at "<file>.tmp" (a
// stale temporary of a killed run, a symbolic link planted there) is unlinked first, never
// written through. The rename replaces <file> itself, so a symbolic link planted at <file> is
// replaced by the new file and its target is left alone. The directory is the caller's to make
// safe (io/CasePaths.hpp: outputDirectory creates it without following symbolic links).
#include <cstdio>
#include <filesystem>
#include <string_view>

namespace shizuku::io {

// "<file>.tmp", next to the file so the rename stays on one file system (and stays atomic).
std::filesystem::path temporaryPath(const std::filesystem::path& file);

// Creates an empty temporaryPath(file) as above and returns its path, for writers that open a
// file by name (VTK's XML writers): they then write into this regular file of ours.
std::filesystem::path createTemporary(const std::filesystem::path& file);

// Flushes `tmp` to disk and renames it over `file`. Throws std::runtime_error naming `file`.
void commitTemporary(const std::filesystem::path& tmp, const std::filesystem::path& file);

// Writes `content` to `file` through the temporary and a rename.
void writeFileAtomically(const std::filesystem::path& file, std::string_view content);

// The same for writers that print to a FILE*: stream() writes into the temporary, commit()
// renames it over the file. Destroyed without commit() (an exception), the temporary is removed
// and the file is left as it was.
class AtomicFile {
public:
    explicit AtomicFile(const std::filesystem::path& file);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::FILE* stream() { return stream_; }
    // Checks every write succeeded, closes, flushes to disk and renames. Throws std::runtime_error.
    void commit();

private:
    std::filesystem::path file_, tmp_;
    std::FILE* stream_ = nullptr;
};

} // namespace shizuku::io
