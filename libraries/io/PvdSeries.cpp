#include "io/PvdSeries.hpp"

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <map>
#include <unistd.h>

namespace shizuku {

namespace {

std::string escapeXml(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default: out += c;
        }
    }
    return out;
}

std::string unescapeXml(const std::string& s) {
    static const std::pair<const char*, char> entities[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    std::string out;
    for (std::size_t i = 0; i < s.size();) {
        bool replaced = false;
        if (s[i] == '&') {
            for (const auto& [name, c] : entities) {
                if (s.compare(i, std::char_traits<char>::length(name), name) == 0) {
                    out += c;
                    i += std::char_traits<char>::length(name);
                    replaced = true;
                    break;
                }
            }
        }
        if (!replaced) out += s[i++];
    }
    return out;
}

int lineOf(const std::string& text, std::size_t pos) {
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

// Attributes of one tag, text between "<DataSet" and "/>" or ">": name="value" or name='value'.
std::map<std::string, std::string> parseAttributes(const std::string& file, const std::string& text,
                                                   std::size_t begin, std::size_t end) {
    std::map<std::string, std::string> attrs;
    std::size_t i = begin;
    auto skipSpace = [&] { while (i < end && std::isspace(static_cast<unsigned char>(text[i]))) ++i; };
    while (true) {
        skipSpace();
        if (i >= end || text[i] == '/') break;
        std::size_t nameStart = i;
        while (i < end && text[i] != '=' && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
        std::string name = text.substr(nameStart, i - nameStart);
        skipSpace();
        if (i >= end || text[i] != '=') throw InputError(file, lineOf(text, i), name, "expected '=' after attribute name");
        ++i;
        skipSpace();
        if (i >= end || (text[i] != '"' && text[i] != '\'')) {
            throw InputError(file, lineOf(text, i), name, "expected a quoted attribute value");
        }
        const char quote = text[i++];
        std::size_t close = text.find(quote, i);
        if (close == std::string::npos || close > end) throw InputError(file, lineOf(text, i), name, "unterminated attribute value");
        attrs[name] = unescapeXml(text.substr(i, close - i));
        i = close + 1;
    }
    return attrs;
}

} // namespace

PvdSeries::PvdSeries(const std::filesystem::path& dir, const std::string& caseName)
    : path_(dir / (caseName + ".pvd")) {
    std::error_code ec;
    if (std::filesystem::exists(std::filesystem::symlink_status(path_, ec))) read();
}

// Reads the <DataSet .../> entries: enough XML for the files this class and ParaView write.
void PvdSeries::read() {
    const std::string file = path_.string();
    // O_NOFOLLOW: a link in the series' place is refused, never read through.
    const int fd = ::open(path_.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) {
        throw InputError(file, 0, "",
                         errno == ELOOP ? std::string("is a symbolic link: the series must be a file of the case")
                                        : fmt::format("cannot open the existing series: {}", std::strerror(errno)));
    }
    std::string text;
    char chunk[65536];
    for (ssize_t n; (n = ::read(fd, chunk, sizeof chunk)) != 0;) {
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            ::close(fd);
            throw InputError(file, 0, "", fmt::format("cannot read the existing series: {}", std::strerror(errno)));
        }
        text.append(chunk, static_cast<std::size_t>(n));
    }
    ::close(fd);
    if (text.find("<Collection") == std::string::npos) {
        throw InputError(file, 0, "", "not a ParaView collection file (no <Collection> element)");
    }
    if (text.find("</Collection>") == std::string::npos) {
        throw InputError(file, 0, "", "truncated collection file (no </Collection>)");
    }
    entries_.clear();
    for (std::size_t pos = text.find("<DataSet"); pos != std::string::npos; pos = text.find("<DataSet", pos + 1)) {
        const std::size_t end = text.find('>', pos);
        if (end == std::string::npos) throw InputError(file, lineOf(text, pos), "DataSet", "unterminated element");
        auto attrs = parseAttributes(file, text, pos + 8, end);
        const int line = lineOf(text, pos);
        if (!attrs.count("file")) throw InputError(file, line, "file", "DataSet without a file attribute");
        double time = 0.0;
        if (auto it = attrs.find("timestep"); it != attrs.end()) {
            char* stop = nullptr;
            errno = 0;
            time = std::strtod(it->second.c_str(), &stop);
            if (stop == it->second.c_str() || *stop != '\0' || errno == ERANGE) {
                throw InputError(file, line, "timestep", fmt::format("'{}' is not a number", it->second));
            }
        }
        entries_.push_back({time, attrs["file"]});
    }
}

void PvdSeries::write() const {
    std::string xml = "<?xml version=\"1.0\"?>\n"
                      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                      "  <Collection>\n";
    for (const auto& e : entries_) {
        // %.17g: the time read back by ParaView or a restart is the exact double written.
        xml += fmt::format("    <DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", e.time,
                           escapeXml(e.file));
    }
    xml += "  </Collection>\n</VTKFile>\n";
    io::writeFileAtomically(path_, xml);
}

void PvdSeries::add(double time, const std::string& relativeVtpPath) {
    std::erase_if(entries_, [time](const Entry& e) { return e.time >= time; });
    entries_.push_back({time, relativeVtpPath});
    write();
}

void PvdSeries::truncateAfter(double time) { truncate(entries_.size(), time); }

void PvdSeries::truncate(std::size_t count, double time) {
    if (entries_.size() > count) entries_.resize(count);
    std::erase_if(entries_, [time](const Entry& e) { return e.time > time; });
    write();
}

} // namespace shizuku
