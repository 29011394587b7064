#include "simulation/Checkpoint.hpp"

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "io/AtomicFile.hpp"
#include "io/PvdSeries.hpp"
#include "simulation/Simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <numeric>
#include <optional>
#include <set>
#include <stdexcept>
#include <type_traits>

namespace shizuku {

namespace fs = std::filesystem;

namespace {

constexpr char magic[8] = {'S', 'H', 'Z', 'K', 'C', 'K', 'P', 'T'};
constexpr std::uint32_t maxNameLength = 1024;
constexpr std::uint32_t maxFields = 100000;
constexpr std::uint32_t maxStateValues = 1u << 20;

// Fixed-width values as little-endian bytes, whatever the host's byte order.
template <class T> void toLittle(T value, unsigned char* out) {
    using U = std::conditional_t<sizeof(T) == 8, std::uint64_t, std::uint32_t>;
    static_assert(sizeof(T) == sizeof(U));
    U u = std::bit_cast<U>(value);
    for (std::size_t b = 0; b < sizeof(U); ++b) out[b] = static_cast<unsigned char>(u >> (8 * b));
}

template <class T> T fromLittle(const unsigned char* in) {
    using U = std::conditional_t<sizeof(T) == 8, std::uint64_t, std::uint32_t>;
    static_assert(sizeof(T) == sizeof(U));
    U u = 0;
    for (std::size_t b = 0; b < sizeof(U); ++b) u |= static_cast<U>(in[b]) << (8 * b);
    return std::bit_cast<T>(u);
}

// Buffered output to a FILE*, hashing every byte on its way out.
class Sink {
public:
    Sink(std::FILE* f) : f_(f) { buffer_.reserve(1 << 20); }
    template <class T> void put(T value) {
        unsigned char b[sizeof(T)];
        toLittle(value, b);
        bytes(b, sizeof(T));
    }
    template <class T> void putArray(const T* data, std::size_t n) {
        if constexpr (std::endian::native == std::endian::little) {
            bytes(data, n * sizeof(T));
        } else {
            for (std::size_t i = 0; i < n; ++i) put(data[i]);
        }
    }
    void bytes(const void* data, std::size_t n) {
        hash_ = fnv1a(data, n, hash_);
        const auto* c = static_cast<const unsigned char*>(data);
        if (buffer_.size() + n > buffer_.capacity()) flush();
        if (n >= buffer_.capacity()) {
            ok_ = ok_ && std::fwrite(c, 1, n, f_) == n;
        } else {
            buffer_.insert(buffer_.end(), c, c + n);
        }
    }
    void flush() {
        if (!buffer_.empty()) ok_ = ok_ && std::fwrite(buffer_.data(), 1, buffer_.size(), f_) == buffer_.size();
        buffer_.clear();
    }
    std::uint64_t hash() const { return hash_; }
    bool ok() const { return ok_; }

private:
    std::FILE* f_;
    std::vector<unsigned char> buffer_;
    std::uint64_t hash_ = fnvOffset;
    bool ok_ = true;
};

// Bounds-checked reading of the file's bytes; running past the end is a truncated file.
class Source {
public:
    Source(const std::string& file, const std::vector<unsigned char>& data) : file_(file), data_(data) {}
    template <class T> T get(const char* what) {
        need(sizeof(T), what);
        T v = fromLittle<T>(data_.data() + pos_);
        pos_ += sizeof(T);
        return v;
    }
    std::string text(std::size_t n, const char* what) {
        need(n, what);
        std::string s(reinterpret_cast<const char*>(data_.data() + pos_), n);
        pos_ += n;
        return s;
    }
    void need(std::size_t n, const char* what) const {
        if (data_.size() - pos_ < n) {
            throw InputError(file_, 0, "",
                             fmt::format("truncated checkpoint: the file ends ({} bytes) inside the {}",
                                         data_.size(), what));
        }
    }
    std::size_t pos() const { return pos_; }
    void seek(std::size_t p) { pos_ = p; }
    const unsigned char* at(std::size_t p) const { return data_.data() + p; }

private:
    const std::string& file_;
    const std::vector<unsigned char>& data_;
    std::size_t pos_ = 0;
};

template <class T> void getArray(const unsigned char* in, std::size_t n, T* out) {
    if constexpr (std::endian::native == std::endian::little) {
        std::memcpy(out, in, n * sizeof(T));
    } else {
        for (std::size_t i = 0; i < n; ++i) out[i] = fromLittle<T>(in + i * sizeof(T));
    }
}

std::runtime_error writeError(const fs::path& file, const std::string& what) {
    return std::runtime_error(fmt::format("cannot write checkpoint '{}': {}", file.string(), what));
}

std::string hex(std::uint64_t v) { return fmt::format("{:016x}", v); }

} // namespace

std::uint64_t fnv1a(const void* data, std::size_t bytes, std::uint64_t hash) {
    const auto* c = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) {
        hash ^= c[i];
        hash *= 1099511628211ull;
    }
    return hash;
}

fs::path checkpointPath(const fs::path& caseDir) { return caseDir / "checkpoint" / "latest.chk"; }

void writeCheckpoint(const fs::path& file, const Particles& p, const CheckpointState& s) {
    std::optional<io::AtomicFile> f;
    try {
        f.emplace(file); // replaces a .tmp left by a killed run
    } catch (const std::runtime_error& e) {
        throw writeError(file, e.what());
    }
    const std::uint64_t n = p.size();
    const std::vector<std::string> names = p.fieldNames();
    Sink out(f->stream());
    out.bytes(magic, sizeof magic);
    out.put<std::uint32_t>(checkpointVersion);
    out.put<std::uint32_t>(static_cast<std::uint32_t>(p.dim()));
    out.put<std::uint64_t>(n);
    out.put<std::uint64_t>(s.steps);
    out.put<double>(s.time);
    out.put<double>(s.nextWrite);
    out.put<double>(s.nextCheckpoint);
    out.put<std::int64_t>(s.outputIndex);
    const Totals& t = s.initialTotals;
    for (double v : {t.mass, t.momentum[0], t.momentum[1], t.momentum[2], t.kinetic, t.internal, t.potential}) {
        out.put<double>(v);
    }
    out.put<std::uint32_t>(static_cast<std::uint32_t>(s.integratorState.size()));
    for (double v : s.integratorState) out.put<double>(v);
    out.put<std::uint32_t>(static_cast<std::uint32_t>(names.size()));
    std::uint64_t components = 0;
    for (const auto& name : names) {
        const Field& fld = p.field(name);
        out.put<std::uint32_t>(static_cast<std::uint32_t>(fld.components()));
        out.put<std::uint32_t>(static_cast<std::uint32_t>(name.size()));
        out.bytes(name.data(), name.size());
        components += fld.components();
    }
    out.put<std::uint64_t>(n * (8 + 4 + 8 * components));
    out.putArray(p.ids().data(), n);
    out.putArray(p.materials().data(), n);
    for (const auto& name : names) {
        const Field& fld = p.field(name);
        for (int k = 0; k < fld.components(); ++k) out.putArray(fld.data[k].data(), n);
    }
    out.put<std::uint64_t>(out.hash());
    out.flush();
    if (!out.ok()) throw writeError(file, fmt::format("write failed: {}", std::strerror(errno ? errno : EIO)));
    f->commit();
}

CheckpointState readCheckpoint(const fs::path& file, Particles& p, std::size_t materialCount) {
    const std::string name = file.string();
    auto fail = [&](const std::string& reason) { return InputError(name, 0, "", reason); };
    std::vector<unsigned char> data;
    {
        std::ifstream in(file, std::ios::binary);
        if (!in) throw fail("cannot open the checkpoint");
        in.seekg(0, std::ios::end);
        const std::streamoff size = in.tellg();
        if (size < 0) throw fail("cannot read the checkpoint");
        in.seekg(0);
        data.resize(static_cast<std::size_t>(size));
        if (!data.empty() && !in.read(reinterpret_cast<char*>(data.data()), size)) {
            throw fail("cannot read the checkpoint");
        }
    }
    if (data.size() < sizeof magic) {
        throw fail(fmt::format("short file ({} bytes): not a complete checkpoint", data.size()));
    }
    if (std::memcmp(data.data(), magic, sizeof magic) != 0) {
        throw fail("not a Shizuku checkpoint (bad magic number; expected \"SHZKCKPT\")");
    }
    Source in(name, data);
    in.seek(sizeof magic);
    const auto version = in.get<std::uint32_t>("header");
    if (version != checkpointVersion && version != 1) {
        throw fail(fmt::format("checkpoint format version {}, but this build reads versions 1 to {}", version,
                               checkpointVersion));
    }
    const auto dim = in.get<std::uint32_t>("header");
    const auto n = in.get<std::uint64_t>("header");
    CheckpointState s;
    s.steps = in.get<std::uint64_t>("header");
    s.time = in.get<double>("header");
    s.nextWrite = in.get<double>("header");
    s.nextCheckpoint = in.get<double>("header");
    s.outputIndex = in.get<std::int64_t>("header");
    Totals& t = s.initialTotals;
    for (double* v : {&t.mass, &t.momentum[0], &t.momentum[1], &t.momentum[2], &t.kinetic, &t.internal,
                      &t.potential}) {
        *v = in.get<double>("header");
    }
    if (version >= 2) {
        const auto count = in.get<std::uint32_t>("header");
        if (count > maxStateValues) throw fail(fmt::format("corrupt header: {} integrator state values", count));
        for (std::uint32_t k = 0; k < count; ++k) s.integratorState.push_back(in.get<double>("integrator state"));
    }
    const auto fieldCount = in.get<std::uint32_t>("header");
    if (fieldCount > maxFields) throw fail(fmt::format("corrupt header: {} fields", fieldCount));
    struct Stored {
        std::string name;
        std::uint32_t components;
    };
    std::vector<Stored> stored;
    std::uint64_t components = 0;
    for (std::uint32_t f = 0; f < fieldCount; ++f) {
        const auto c = in.get<std::uint32_t>("field table");
        const auto len = in.get<std::uint32_t>("field table");
        if ((c != 1 && c != 3) || len == 0 || len > maxNameLength) {
            throw fail(fmt::format("corrupt field table (entry {}: {} components, name of {} bytes)", f, c, len));
        }
        stored.push_back({in.text(len, "field table"), c});
        components += c;
    }
    const auto payload = in.get<std::uint64_t>("header");
    // n is bounded by the file size before it is multiplied, so nothing below can overflow.
    if (n > data.size() || payload != n * (8 + 4 + 8 * components)) {
        throw fail(fmt::format("corrupt header: {} particles with {} field components do not make {} payload bytes",
                               n, components, payload));
    }
    const std::size_t payloadStart = in.pos();
    const std::uint64_t expected = payloadStart + payload + 8;
    if (data.size() < expected) {
        throw fail(fmt::format("truncated checkpoint: {} bytes, but its header describes {} (the write was cut off)",
                               data.size(), expected));
    }
    if (data.size() > expected) {
        throw fail(fmt::format("{} bytes, but its header describes {}: trailing data after the checksum",
                               data.size(), expected));
    }
    const std::uint64_t computed = fnv1a(data.data(), expected - 8);
    const std::uint64_t checksum = fromLittle<std::uint64_t>(in.at(expected - 8));
    if (computed != checksum) {
        throw fail(fmt::format("checksum mismatch (stored {}, computed {}): the checkpoint is corrupt", hex(checksum),
                               hex(computed)));
    }

    // An intact file: does it belong to this case?
    if (static_cast<int>(dim) != p.dim()) {
        throw fail(fmt::format("the checkpoint is {}-dimensional but the case (system/sphSchemes) is {}-dimensional",
                               dim, p.dim()));
    }
    std::set<std::string> caseFields;
    for (const auto& f : p.fieldNames()) caseFields.insert(f);
    std::vector<std::string> missing, unexpected, kind;
    std::set<std::string> inFile;
    for (const auto& f : stored) {
        inFile.insert(f.name);
        if (!caseFields.count(f.name)) {
            unexpected.push_back(f.name);
        } else if (p.field(f.name).components() != static_cast<int>(f.components)) {
            kind.push_back(f.name);
        }
    }
    for (const auto& f : caseFields) {
        if (!inFile.count(f)) missing.push_back(f);
    }
    if (inFile.size() != stored.size()) throw fail("corrupt field table: a field is listed twice");
    if (!missing.empty() || !unexpected.empty() || !kind.empty()) {
        std::string why = "its fields differ from those the case's models use (was the formulation, an effect "
                          "or the integrator changed?):";
        if (!missing.empty()) why += " missing " + joinNames(missing) + ";";
        if (!unexpected.empty()) why += " not used by this case " + joinNames(unexpected) + ";";
        if (!kind.empty()) why += " scalar/vector mismatch " + joinNames(kind) + ";";
        why.pop_back();
        throw fail(why);
    }
    std::vector<std::int64_t> ids(n);
    std::vector<std::int32_t> materials(n);
    std::size_t pos = payloadStart;
    getArray(in.at(pos), n, ids.data());
    pos += 8 * n;
    getArray(in.at(pos), n, materials.data());
    pos += 4 * n;
    for (std::size_t i = 0; i < n; ++i) {
        if (materials[i] < 0 || static_cast<std::size_t>(materials[i]) >= materialCount) {
            throw fail(fmt::format("particle {} has material {} but constant/materials defines {}", ids[i],
                                   materials[i], materialCount));
        }
    }
    // Everything checked: only now is p changed.
    p.resize(n);
    p.ids() = std::move(ids);
    p.materials() = std::move(materials);
    for (const auto& f : stored) {
        Field& fld = p.field(f.name);
        for (std::uint32_t k = 0; k < f.components; ++k) {
            getArray(in.at(pos), n, fld.data[k].data());
            pos += 8 * n;
        }
    }
    return s;
}

std::uint64_t stateHash(const Particles& p) {
    const std::size_t n = p.size();
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    const auto& id = p.ids();
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return id[a] < id[b]; });
    std::vector<const double*> columns;
    for (const auto& name : p.fieldNames()) {
        const Field& f = p.field(name);
        for (int k = 0; k < f.components(); ++k) columns.push_back(f.data[k].data());
    }
    std::uint64_t h = fnvOffset;
    for (std::size_t i : order) {
        h = fnv1a(&id[i], sizeof id[i], h);
        h = fnv1a(&p.materials()[i], sizeof(std::int32_t), h);
        for (const double* c : columns) h = fnv1a(&c[i], sizeof(double), h);
    }
    return h;
}

std::size_t removeStaleTemporaries(const fs::path& dir) {
    std::error_code ec;
    std::size_t removed = 0;
    if (!fs::is_directory(dir, ec)) return 0;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
        if (entry.is_regular_file(ec) && entry.path().extension() == ".tmp") {
            if (fs::remove(entry.path(), ec)) ++removed;
        }
    }
    return removed;
}

} // namespace shizuku
