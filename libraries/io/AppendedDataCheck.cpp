#include "io/AppendedDataCheck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>

namespace shizuku::io {

namespace {

// Largest expansion a compressor achieves (zlib ~1032:1, lz4 ~255:1); LZMA can exceed it, so for
// LZMA only the compressed sizes are checked.
constexpr std::uint64_t maxRatio = 1100;
// VTK's writers use 32 KiB blocks; the reader allocates one block of the header's size before it
// decompresses anything, whatever the number of blocks (0xc000000000000080 was asked for).
constexpr std::uint64_t maxBlockSize = 256ull << 20;

std::string attribute(const std::string& tag, const std::string& name) {
    const std::string key = name + "=\"";
    for (std::size_t at = tag.find(key); at != std::string::npos; at = tag.find(key, at + 1)) {
        if (at == 0 || !std::isspace(static_cast<unsigned char>(tag[at - 1]))) continue; // "xoffset="
        const std::size_t begin = at + key.size();
        const std::size_t end = tag.find('"', begin);
        return end == std::string::npos ? std::string() : tag.substr(begin, end - begin);
    }
    return {};
}

class Reader {
public:
    Reader(std::ifstream& in, std::uint64_t size, int width, bool bigEndian)
        : in_(in), size_(size), width_(width), bigEndian_(bigEndian) {}
    // One header integer at `pos`; false if it lies beyond the end of the file.
    bool read(std::uint64_t pos, std::uint64_t& value) {
        if (pos + width_ > size_) return false;
        unsigned char b[8] = {};
        in_.seekg(static_cast<std::streamoff>(pos));
        in_.read(reinterpret_cast<char*>(b), width_);
        if (!in_) return false;
        value = 0;
        for (int i = 0; i < width_; ++i) {
            const int k = bigEndian_ ? i : width_ - 1 - i;
            value = (value << 8) | b[k];
        }
        return true;
    }
    int width() const { return width_; }

private:
    std::ifstream& in_;
    std::uint64_t size_;
    int width_;
    bool bigEndian_;
};

} // namespace

std::string checkAppendedData(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return "cannot open the file";
    in.seekg(0, std::ios::end);
    const std::uint64_t size = static_cast<std::uint64_t>(in.tellg());
    in.seekg(0);

    // The XML part ends where the raw block begins; it is small (one tag per array).
    std::string head;
    std::size_t appended = std::string::npos;
    char chunk[65536];
    while (appended == std::string::npos && head.size() < (64u << 20)) { // larger: not a file this check knows
        in.read(chunk, sizeof chunk);
        if (in.gcount() <= 0) break;
        // Search from a little before the new chunk: the tag may straddle two chunks.
        const std::size_t from = head.size() > 16 ? head.size() - 16 : 0;
        head.append(chunk, static_cast<std::size_t>(in.gcount()));
        appended = head.find("<AppendedData", from);
    }
    in.clear();
    if (appended == std::string::npos) return {};
    const std::size_t tagEnd = head.find('>', appended);
    if (tagEnd == std::string::npos) return "the <AppendedData> tag is cut off";
    const std::string appendedTag = head.substr(appended, tagEnd - appended + 1);
    if (attribute(appendedTag, "encoding") != "raw") return {};
    const std::size_t underscore = head.find('_', tagEnd);
    if (underscore == std::string::npos) return "the appended data block is cut off";
    const std::uint64_t start = underscore + 1;

    const std::size_t fileTagAt = head.find("<VTKFile");
    if (fileTagAt == std::string::npos) return {};
    const std::string fileTag = head.substr(fileTagAt, head.find('>', fileTagAt) - fileTagAt + 1);
    const int width = attribute(fileTag, "header_type") == "UInt64" ? 8 : 4;
    const std::string compressor = attribute(fileTag, "compressor");
    const bool compressed = !compressor.empty();
    const bool boundedRatio = compressed && compressor.find("LZMA") == std::string::npos;
    Reader reader(in, size, width, attribute(fileTag, "byte_order") == "BigEndian");

    for (std::size_t at = head.find("<DataArray"); at < appended; at = head.find("<DataArray", at + 1)) {
        const std::size_t close = head.find('>', at);
        if (close == std::string::npos || close > appended) return "a <DataArray> tag is cut off";
        const std::string tag = head.substr(at, close - at + 1);
        if (attribute(tag, "format") != "appended") continue;
        const std::string name = attribute(tag, "Name");
        const std::string offset = attribute(tag, "offset");
        if (offset.empty()) return fmt::format("array '{}' has no offset", name);
        const std::uint64_t pos = start + std::stoull(offset);
        const auto bad = [&](const std::string& what) { return fmt::format("array '{}': {}", name, what); };
        std::uint64_t n = 0;
        if (!reader.read(pos, n)) return bad("data header lies beyond the end of the file");
        if (!compressed) {
            if (pos + width + n > size) return bad(fmt::format("{} bytes of data do not fit in the file", n));
            continue;
        }
        // Compressed: [#blocks][block size][last block size][compressed size of each block], data.
        std::uint64_t blockSize = 0, lastSize = 0;
        if (n > (size - pos) / width || !reader.read(pos + width, blockSize) || !reader.read(pos + 2 * width, lastSize)) {
            return bad(fmt::format("compression header claims {} blocks, more than the file holds", n));
        }
        if (lastSize > blockSize) return bad("last block is larger than the block size");
        if (blockSize > maxBlockSize) {
            return bad(fmt::format("compression block size {} is over {} bytes", blockSize, maxBlockSize));
        }
        std::uint64_t total = 0;
        const std::uint64_t sizesAt = pos + 3 * width;
        for (std::uint64_t b = 0; b < n; ++b) {
            std::uint64_t c = 0;
            if (!reader.read(sizesAt + b * width, c)) return bad("compression header is cut off");
            total += c;
            if (total > size) return bad("compressed blocks do not fit in the file");
            // VTK allocates the uncompressed size; it must be reachable from c bytes.
            const std::uint64_t raw = b + 1 == n && lastSize != 0 ? lastSize : blockSize;
            if (boundedRatio && raw > maxRatio * c + 4096) {
                return bad(fmt::format("block of {} bytes cannot come from {} compressed bytes", raw, c));
            }
        }
        if (sizesAt + n * width + total > size) return bad("compressed blocks do not fit in the file");
    }
    return {};
}

} // namespace shizuku::io
