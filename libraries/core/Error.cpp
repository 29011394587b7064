#include "core/Error.hpp"

#include <algorithm>
#include <cctype>
#include <fmt/format.h>

namespace shizuku {

namespace {
std::string formatLocation(const std::string& file, int line, const std::string& key,
                           const std::string& message) {
    std::string where = abbreviated(file, 512);
    if (line > 0) where += fmt::format(":{}", line);
    std::string text = key.empty() ? fmt::format("{}: {}", where, message)
                                   : fmt::format("{}: '{}': {}", where, abbreviated(key, 200), message);
    return abbreviated(text, InputError::maxMessageLength - 64); // room for the "... (N characters in all)"
}

std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            std::size_t up = row[j];
            // Through unsigned char: UTF-8 bytes (keys like 'γ') are negative chars, and
            // std::tolower of a negative value other than EOF is undefined behaviour.
            std::size_t cost = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                                       std::tolower(static_cast<unsigned char>(b[j - 1]))
                                   ? 0
                                   : 1;
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + cost});
            diag = up;
        }
    }
    return row[b.size()];
}
} // namespace

InputError::InputError(std::string file, int line, std::string key, const std::string& message)
    : std::runtime_error(formatLocation(file, line, key, message)), file_(std::move(file)),
      line_(line), key_(std::move(key)), reason_(message) {}

std::string abbreviated(const std::string& text, std::size_t max) {
    if (text.size() <= max) return text;
    std::size_t cut = max;
    // Not inside a UTF-8 sequence: continuation bytes are 10xxxxxx.
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
    return fmt::format("{}... ({} characters in all)", text.substr(0, cut), text.size());
}

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
    // Names are short: a long word is no typo of one, and the edit distance is quadratic.
    constexpr std::size_t longestName = 100;
    if (word.size() > longestName) return {};
    std::string best;
    std::size_t bestDistance = std::max<std::size_t>(2, word.size() / 3) + 1;
    for (const auto& c : candidates) {
        std::size_t d = editDistance(word, c);
        // As many edits as the longer word has letters: nothing in common, not a typo
        // ('x' for 'y', 'dt' for 'h').
        if (d >= std::max(word.size(), c.size())) continue;
        if (d < bestDistance) {
            bestDistance = d;
            best = c;
        }
    }
    return best;
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates) {
    std::string best = closestMatch(word, candidates);
    return best.empty() ? std::string() : fmt::format(" (did you mean '{}'?)", best);
}

std::string joinNames(const std::vector<std::string>& names, const std::string& sep) {
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (i) out += sep;
        out += names[i];
    }
    return out;
}

} // namespace shizuku
