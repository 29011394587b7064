#pragma once
// Errors of the framework. InputError is what a user sees for a bad case: it always names the
// file, the line and the key, so the message alone is enough to fix the input.
#include <stdexcept>
#include <string>
#include <vector>

namespace shizuku {

// The message is capped (maxMessageLength, see abbreviated()): whatever a caller echoes into it.
class InputError : public std::runtime_error {
public:
    static constexpr std::size_t maxMessageLength = 4096;
    InputError(std::string file, int line, std::string key, const std::string& message);
    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& key() const { return key_; }
    const std::string& reason() const { return reason_; }

private:
    std::string file_;
    int line_;
    std::string key_;
    std::string reason_;
};

// A run that went physically wrong (NaN, negative pressure where a formulation cannot take it...).
class RunError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The closest candidate by edit distance, or "" if nothing is close enough to be a likely typo.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "".
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);

// `text` itself when it is at most `max` characters, else its first `max` characters and how long
// it was: a value echoed into a message stays readable (a 10 MB value is not a 10 MB message).
std::string abbreviated(const std::string& text, std::size_t max = 80);

// "a, b, c"
std::string joinNames(const std::vector<std::string>& names, const std::string& sep = ", ");

} // namespace shizuku
