#include "io/CsvSeries.hpp"

#include "io/CsvWriter.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace shizuku {

namespace fs = std::filesystem;

namespace {
// The numbers of one data line, or nothing when it is not a complete row of `columns` values
// (a line cut off by a killed run).
std::optional<std::vector<double>> parseRow(const std::string& line, std::size_t columns) {
    std::vector<double> row;
    const char* s = line.c_str();
    while (true) {
        char* end = nullptr;
        errno = 0;
        double v = std::strtod(s, &end);
        if (end == s || errno == ERANGE) return std::nullopt;
        row.push_back(v);
        if (*end == '\0') break;
        if (*end != ',') return std::nullopt;
        s = end + 1;
    }
    if (row.size() != columns) return std::nullopt;
    return row;
}
} // namespace

CsvSeries CsvSeries::create(const fs::path& file, std::vector<std::string> header) {
    CsvSeries s(file, std::move(header));
    s.writeKept({});
    return s;
}

CsvSeries CsvSeries::resume(const fs::path& file, std::vector<std::string> header, double until) {
    CsvSeries s(file, std::move(header));
    std::ifstream in(file);
    std::string line;
    if (!in || !std::getline(in, line) || line + '\n' != formatCsv(s.header_, {})) {
        s.writeKept({});
        return s;
    }
    std::vector<std::vector<double>> kept;
    while (std::getline(in, line)) {
        auto row = parseRow(line, s.header_.size());
        if (!row) break; // a half-written line is the last one a killed run wrote
        if (!((*row)[0] <= until)) break;
        kept.push_back(std::move(*row));
    }
    s.restarted_ = true;
    s.writeKept(kept);
    return s;
}

void CsvSeries::writeKept(const std::vector<std::vector<double>>& rows) {
    if (!file_.parent_path().empty()) fs::create_directories(file_.parent_path());
    writeCsv(file_, header_, rows);
    first_ = last_ = std::nullopt;
    if (!rows.empty()) first_ = rows.front()[0], last_ = rows.back()[0];
}

void CsvSeries::append(const std::vector<double>& row) {
    if (row.size() != header_.size()) {
        throw std::invalid_argument(fmt::format("{}: a row of {} values for {} columns", file_.string(), row.size(),
                                                header_.size()));
    }
    std::ofstream out(file_, std::ios::app | std::ios::binary);
    out << formatCsvRow(row);
    out.flush();
    if (!out) throw std::runtime_error(fmt::format("cannot append to {}", file_.string()));
    if (!first_) first_ = row[0];
    last_ = row[0];
}

} // namespace shizuku
