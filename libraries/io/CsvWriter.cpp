#include "io/CsvWriter.hpp"

#include "io/AtomicFile.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace shizuku {

namespace {
// RFC 4180 quoting, only where a name would otherwise split or break the header.
std::string quoted(const std::string& name) {
    if (name.find_first_of(",\"\n\r") == std::string::npos) return name;
    std::string out = "\"";
    for (char c : name) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}
} // namespace

std::string formatCsv(const std::vector<std::string>& header, const std::vector<std::vector<double>>& rows) {
    std::string out;
    for (std::size_t j = 0; j < header.size(); ++j) {
        if (j) out += ',';
        out += quoted(header[j]);
    }
    out += '\n';
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (rows[i].size() != header.size()) {
            throw std::invalid_argument(
                fmt::format("CSV row {} has {} values but the header has {} columns", i, rows[i].size(), header.size()));
        }
        out += formatCsvRow(rows[i]);
    }
    return out;
}

std::string formatCsvRow(const std::vector<double>& row) {
    std::string out;
    for (std::size_t j = 0; j < row.size(); ++j) {
        if (j) out += ',';
        out += fmt::format("{:.17g}", row[j]);
    }
    out += '\n';
    return out;
}

void writeCsv(const std::filesystem::path& file, const std::vector<std::string>& header,
              const std::vector<std::vector<double>>& rows) {
    io::writeFileAtomically(file, formatCsv(header, rows));
}

} // namespace shizuku
