#pragma once
// Tables of numbers (profiles, probes, error norms) as CSV for plotting scripts and spreadsheets.
#include <filesystem>
#include <string>
#include <vector>

namespace shizuku {

// Writes a header line and one line per row, values printed with %.17g so they read back exactly.
// Every row must have as many values as the header has names (std::invalid_argument otherwise).
// Written through "<file>.tmp" and a rename; throws std::runtime_error naming `file` on failure.
void writeCsv(const std::filesystem::path& file, const std::vector<std::string>& header,
              const std::vector<std::vector<double>>& rows);

// The same text, for callers that print or append it themselves.
std::string formatCsv(const std::vector<std::string>& header, const std::vector<std::vector<double>>& rows);

// One data line ("v0,v1,...\n", %.17g), for series that grow a row at a time (CsvSeries.hpp).
std::string formatCsvRow(const std::vector<double>& row);

} // namespace shizuku
