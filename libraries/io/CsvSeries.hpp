#pragma once
// A CSV time series that a run grows one row at a time and a restarted run continues: the first
// column is the simulated time, the header names every column (CsvWriter's format, %.17g, so
// values read back exactly). Rows are appended and flushed as they come, so a killed run keeps
// everything up to its last row; the next run drops what lies after its restart time and carries
// on, the same contract as the .pvd series (io/PvdSeries.hpp).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shizuku {

class CsvSeries {
public:
    // Starts `file` anew with `header` (its first name is the time column): an existing file is
    // replaced. The directory is created.
    static CsvSeries create(const std::filesystem::path& file, std::vector<std::string> header);
    // Continues `file`: keeps the rows whose time is <= `until` and drops the rest (a killed run's
    // rows past its checkpoint, a half-written last line). When the file is missing, unreadable
    // or has another header (the columns changed), it is started anew and `restarted()` is false.
    static CsvSeries resume(const std::filesystem::path& file, std::vector<std::string> header, double until);

    // Appends one row (as many values as the header has names) and flushes it.
    void append(const std::vector<double>& row);

    const std::filesystem::path& file() const { return file_; }
    // The times of the rows kept from the earlier run (resume) and appended since, in order.
    std::optional<double> firstTime() const { return first_; }
    std::optional<double> lastTime() const { return last_; }
    bool restarted() const { return restarted_; } // resume() kept the file's rows

private:
    CsvSeries(std::filesystem::path file, std::vector<std::string> header)
        : file_(std::move(file)), header_(std::move(header)) {}
    void writeKept(const std::vector<std::vector<double>>& rows);

    std::filesystem::path file_;
    std::vector<std::string> header_;
    std::optional<double> first_, last_;
    bool restarted_ = false;
};

} // namespace shizuku
