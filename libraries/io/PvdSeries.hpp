#pragma once
// The ParaView collection file <dir>/<case>.pvd that lists one .vtp per output time, so ParaView
// shows physical time rather than file indices. It is rewritten whole (atomically) after every
// entry, so it is valid after each write even if the run dies.
#include <filesystem>
#include <string>
#include <vector>

namespace shizuku {

class PvdSeries {
public:
    struct Entry {
        double time;
        std::string file; // relative to the .pvd's directory
    };

    // Opens <dir>/<caseName>.pvd. An existing series is read in (a restarted run continues it);
    // a malformed one, or a symbolic link in its place, throws InputError. Nothing is written
    // until add() or truncate*().
    PvdSeries(const std::filesystem::path& dir, const std::string& caseName);

    // Appends an entry and rewrites the .pvd. Entries at or after `time` are dropped first, so
    // the times stay strictly increasing when a restarted run rewrites its restart step.
    void add(double time, const std::string& relativeVtpPath);

    // Drops entries with time > `time` (the output of the run past a restart point) and rewrites.
    void truncateAfter(double time);
    // Keeps at most the first `count` entries, none after `time` (the series as a checkpoint
    // saw it: `count` outputs up to its time), and rewrites.
    void truncate(std::size_t count, double time);

    const std::vector<Entry>& entries() const { return entries_; }
    const std::filesystem::path& path() const { return path_; }

private:
    void read();
    void write() const;

    std::filesystem::path path_;
    std::vector<Entry> entries_;
};

} // namespace shizuku
