#include "io/BinaryHeaderCheck.hpp"

#include "core/Error.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <fstream>

namespace shizuku::io {

namespace {

// Largest expansion a compressor achieves (zlib ~1032:1, lz4 ~255:1); LZMA can exceed it, so for
// LZMA only the compressed sizes are checked.
constexpr std::uint64_t maxRatio = 1100;
// VTK's writers use 32 KiB blocks; the reader allocates one block of the header's size before it
// decompresses anything, whatever the number of blocks (0xc000000000000080 was asked for).
constexpr std::uint64_t maxBlockSize = 256ull << 20;

int base64Value(char c) {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
}

// The header integers of one array, `width` bytes each, counted from the start of its binary
// data: the file's own bytes (raw appended data) or the decoding of its base64 text (appended
// with encoding="base64", or inline format="binary"). VTK decodes each header as one base64 run.
class HeaderWords {
public:
    // Appended data starting at file offset `start`.
    HeaderWords(std::ifstream& in, std::uint64_t fileSize, std::uint64_t start, const VtpLayout& layout)
        : in_(&in), fileSize_(fileSize), start_(start), base64_(layout.appendedBase64), width_(layout.headerWidth),
          bigEndian_(layout.bigEndian) {}
    // Inline base64 text.
    HeaderWords(const std::string& text, const VtpLayout& layout)
        : text_(&text), base64_(true), width_(layout.headerWidth), bigEndian_(layout.bigEndian) {}

    // The most bytes of binary data the array can hold from its start.
    std::uint64_t available() const {
        const std::uint64_t stored = text_ ? text_->size() : fileSize_ - start_;
        return base64_ ? stored / 4 * 3 : stored;
    }
    // Header word k; false if it lies beyond the data.
    bool get(std::uint64_t k, std::uint64_t& value) {
        value = 0;
        for (int i = 0; i < width_; ++i) {
            const int j = bigEndian_ ? i : width_ - 1 - i;
            unsigned char b = 0;
            if (!byte(k * static_cast<std::uint64_t>(width_) + static_cast<std::uint64_t>(j), b)) return false;
            value = (value << 8) | b;
        }
        return true;
    }
    int width() const { return width_; }

private:
    bool stored(std::uint64_t i, char& c) {
        if (text_) {
            if (i >= text_->size()) return false;
            c = (*text_)[i];
            return true;
        }
        if (start_ + i >= fileSize_) return false;
        in_->clear();
        in_->seekg(static_cast<std::streamoff>(start_ + i));
        return static_cast<bool>(in_->get(c));
    }
    bool byte(std::uint64_t i, unsigned char& b) {
        if (!base64_) {
            char c = 0;
            if (!stored(i, c)) return false;
            b = static_cast<unsigned char>(c);
            return true;
        }
        const std::uint64_t quad = i / 3;
        if (quad != quad_) {
            quad_ = quad;
            produced_ = 0;
            int v[4] = {};
            int valid = 0;
            for (int k = 0; k < 4; ++k) {
                char c = 0;
                if (!stored(4 * quad + static_cast<std::uint64_t>(k), c) || base64Value(c) < 0) break;
                v[k] = base64Value(c);
                ++valid;
            }
            // Padding ('=') or the end leaves fewer than three bytes in the last quad.
            const std::uint32_t bits = (static_cast<std::uint32_t>(v[0]) << 18) | (static_cast<std::uint32_t>(v[1]) << 12) |
                                       (static_cast<std::uint32_t>(v[2]) << 6) | static_cast<std::uint32_t>(v[3]);
            decoded_[0] = static_cast<unsigned char>(bits >> 16);
            decoded_[1] = static_cast<unsigned char>(bits >> 8);
            decoded_[2] = static_cast<unsigned char>(bits);
            produced_ = valid >= 2 ? valid - 1 : 0;
        }
        if (static_cast<int>(i % 3) >= produced_) return false;
        b = decoded_[i % 3];
        return true;
    }

    std::ifstream* in_ = nullptr;
    const std::string* text_ = nullptr;
    std::uint64_t fileSize_ = 0;
    std::uint64_t start_ = 0;
    bool base64_;
    int width_;
    bool bigEndian_;
    std::uint64_t quad_ = UINT64_MAX;
    unsigned char decoded_[3] = {};
    int produced_ = 0;
};

// "" if the header fits the data behind it.
std::string checkArray(HeaderWords& words, bool compressed, bool boundedRatio) {
    const std::uint64_t available = words.available();
    const std::uint64_t width = static_cast<std::uint64_t>(words.width());
    std::uint64_t n = 0;
    if (!words.get(0, n)) return "data header lies beyond the end of the file";
    if (!compressed) {
        if (n > available - width) return fmt::format("{} bytes of data do not fit in the file", n);
        return {};
    }
    // Compressed: [#blocks][block size][last block size][compressed size of each block], data.
    std::uint64_t blockSize = 0, lastSize = 0;
    if (n > available / width || !words.get(1, blockSize) || !words.get(2, lastSize)) {
        return fmt::format("compression header claims {} blocks, more than the file holds", n);
    }
    if (lastSize > blockSize) return "last block is larger than the block size";
    // VTK takes the data's size as n * block size - block size + last size: with no blocks that
    // wraps round to 2^64 and it reads a block that does not exist (vtpFuzzer, a null read).
    if (n == 0 && lastSize != 0) return fmt::format("no blocks, but a last block of {} bytes", lastSize);
    if (blockSize > maxBlockSize) return fmt::format("compression block size {} is over {} bytes", blockSize, maxBlockSize);
    std::uint64_t total = 0;
    for (std::uint64_t b = 0; b < n; ++b) {
        std::uint64_t c = 0;
        if (!words.get(3 + b, c)) return "compression header is cut off";
        total += c;
        if (total > available) return "compressed blocks do not fit in the file";
        // VTK allocates the uncompressed size; it must be reachable from c bytes.
        const std::uint64_t raw = b + 1 == n && lastSize != 0 ? lastSize : blockSize;
        if (boundedRatio && raw > maxRatio * c + 4096) {
            return fmt::format("block of {} bytes cannot come from {} compressed bytes", raw, c);
        }
    }
    return {};
}

} // namespace

void checkBinaryHeaders(const std::filesystem::path& file, const VtpLayout& layout) {
    if (layout.arrays.empty()) return;
    const auto fail = [&](int line, const std::string& why) {
        throw InputError(file.string(), line, "", "corrupt .vtp file: " + why);
    };
    std::ifstream in(file, std::ios::binary);
    if (!in) fail(0, "cannot open the file");
    in.seekg(0, std::ios::end);
    const std::uint64_t size = static_cast<std::uint64_t>(in.tellg());

    // Where VTK's parser puts the appended data: from the element's '<' to the first '>', past
    // white space, and one character more, which it takes to be the '_' without looking. The
    // check insists on the '_': any other character there moves VTK's offsets and not ours.
    std::uint64_t start = 0;
    if (layout.appendedTagStart != 0) {
        in.seekg(static_cast<std::streamoff>(layout.appendedTagStart));
        char c = 0;
        while (in.get(c) && c != '>') {}
        while (in.get(c) && (c == ' ' || c == '\t' || c == '\n' || c == '\r')) {}
        if (!in || c != '_') {
            fail(0, "the appended data do not begin with '_' after <AppendedData ...> and white space");
        }
        start = static_cast<std::uint64_t>(in.tellg());
    }
    const bool compressed = !layout.compressor.empty();
    const bool boundedRatio = compressed && layout.compressor.find("LZMA") == std::string::npos;
    for (const BinaryArray& a : layout.arrays) {
        const auto bad = [&](const std::string& what) { fail(a.line, fmt::format("array '{}': {}", a.name, what)); };
        std::string why;
        if (a.appended) {
            if (layout.appendedTagStart == 0) bad("format 'appended', but the file has no <AppendedData>");
            if (a.offset >= size - start) bad(fmt::format("offset {} lies beyond the end of the file", a.offset));
            HeaderWords words(in, size, start + a.offset, layout);
            why = checkArray(words, compressed, boundedRatio);
        } else {
            HeaderWords words(a.text, layout);
            why = checkArray(words, compressed, boundedRatio);
        }
        if (!why.empty()) bad(why);
    }
}

} // namespace shizuku::io
