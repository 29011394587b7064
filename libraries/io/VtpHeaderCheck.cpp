#include "io/VtpHeaderCheck.hpp"

#include "core/Error.hpp"

#include <expat.h>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace shizuku::io {

const char* const acceptedArrayTypes = "Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Float32, Float64";

namespace {

// The elements of a PolyData file as VTK writes it (InformationKey/Value: the ranges VTK stores
// with some arrays). Anything else is refused, and so is a string `<Array>` anywhere but the two
// that Shizuku's own writer puts in <FieldData> (VtpWriter.cpp): a string DataArray among the
// point data crashed VTK 9.1's reader, and nothing Shizuku reads needs other strings.
const std::vector<std::string> knownElements = {"VTKFile", "PolyData", "Piece", "FieldData", "PointData",
                                                "CellData", "Points", "Verts", "Lines", "Strips", "Polys",
                                                "DataArray", "InformationKey", "Value", "AppendedData"};
// The numeric types a particle file may hold, with their bytes per value.
const std::map<std::string, int> numericTypes = {{"Int8", 1},  {"UInt8", 1},  {"Int16", 2},   {"UInt16", 2},
                                                 {"Int32", 4}, {"UInt32", 4}, {"Int64", 8},   {"UInt64", 8},
                                                 {"Float32", 4}, {"Float64", 8}};
const std::vector<std::string> formats = {"ascii", "binary", "appended"};
const std::vector<std::string> stringFieldData = {"MaterialNames", "FieldUnits"};
const std::vector<std::string> compressors = {"vtkZLibDataCompressor", "vtkLZ4DataCompressor",
                                              "vtkLZMADataCompressor"};
// Attributes that VTK reads as counts or offsets: whole numbers, never negative.
const std::vector<std::string> countAttributes = {"NumberOfPoints", "NumberOfVerts", "NumberOfLines",
                                                  "NumberOfStrips", "NumberOfPolys", "NumberOfTuples", "offset"};
constexpr int maxComponents = 9; // a 3x3 tensor
// VTK allocates an array's values from the counts in the header before it reads any data. A count
// is believable if the file could hold that many bytes of values: as stored (ASCII: at least two
// characters per value of up to 8 bytes, base64 4/3), or compressed at the compressor's best ratio
// (zlib ~1032:1, LZ4 ~255:1; LZMA can go further on constant data).
constexpr std::uint64_t uncompressedRatio = 8;
constexpr std::uint64_t slack = 4096;

std::uint64_t compressionRatio(const std::string& compressor) {
    if (compressor.empty()) return uncompressedRatio;
    if (compressor == "vtkLZMADataCompressor") return 100000;
    return 1100;
}


bool oneOf(const std::string& v, const std::vector<std::string>& list) {
    return std::find(list.begin(), list.end(), v) != list.end();
}

bool isCount(const std::string& v) {
    return !v.empty() && v.size() <= 19 && std::all_of(v.begin(), v.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// Handlers must not throw through expat's C frames: the first problem is kept and parsing stopped.
struct State {
    XML_Parser parser = nullptr;
    std::string problem;
    int problemLine = 0;
    std::vector<std::string> open; // enclosing elements
    bool sawRoot = false;
    bool done = false; // reached <AppendedData>: binary follows
    std::uint64_t fileSize = 0;
    VtpLayout layout;
    // The enclosing <Piece>'s counts: the number of tuples of the arrays below it.
    std::map<std::string, std::uint64_t> piece;
    bool collectingText = false; // inside an inline binary <DataArray>: its base64 text is kept

    void refuse(std::string why) {
        if (!problem.empty()) return;
        problem = std::move(why);
        problemLine = static_cast<int>(XML_GetCurrentLineNumber(parser));
        XML_StopParser(parser, XML_FALSE);
    }
};

std::map<std::string, std::string> attributesOf(const XML_Char** attrs) {
    std::map<std::string, std::string> out;
    for (int i = 0; attrs[i] && attrs[i + 1]; i += 2) out[attrs[i]] = attrs[i + 1];
    return out;
}

std::string describeArray(const State& s, const std::map<std::string, std::string>& a) {
    auto name = a.find("Name");
    std::string where = s.open.empty() ? std::string() : " in <" + s.open.back() + ">";
    return fmt::format("array '{}'{}", name == a.end() ? std::string("(no name)") : abbreviated(name->second), where);
}

std::uint64_t count(const std::map<std::string, std::uint64_t>& counts, const char* key) {
    auto it = counts.find(key);
    return it == counts.end() ? 0 : it->second;
}

// The number of values VTK will allocate for this array, against what the file can hold.
void checkValueCount(State& s, const std::map<std::string, std::string>& a, const std::string& what,
                     const std::string& type, int nc) {
    const std::string where = s.open.empty() ? std::string() : s.open.back();
    std::uint64_t tuples = 0;
    std::string from;
    if (where == "FieldData") {
        auto t = a.find("NumberOfTuples");
        tuples = t == a.end() ? 1 : std::stoull(t->second);
        from = "NumberOfTuples";
    } else if (where == "PointData" || where == "Points") {
        tuples = count(s.piece, "NumberOfPoints");
        from = "the piece's NumberOfPoints";
    } else if (where == "CellData") {
        for (const char* k : {"NumberOfVerts", "NumberOfLines", "NumberOfStrips", "NumberOfPolys"}) {
            const std::uint64_t c = count(s.piece, k);
            tuples = tuples > UINT64_MAX - c ? UINT64_MAX : tuples + c;
        }
        from = "the piece's number of cells";
    } else if (where == "Verts" || where == "Lines" || where == "Strips" || where == "Polys") {
        auto name = a.find("Name");
        if (name == a.end() || name->second != "offsets") return; // connectivity: sized by its offsets
        tuples = count(s.piece, ("NumberOf" + where).c_str());
        from = "the piece's NumberOf" + where;
    }
    const std::uint64_t ceiling = compressionRatio(s.layout.compressor) * s.fileSize + slack;
    const std::uint64_t perTuple = static_cast<std::uint64_t>(nc) * static_cast<std::uint64_t>(numericTypes.at(type));
    if (tuples > ceiling / perTuple) {
        return s.refuse(fmt::format("{} would hold {} values ({}), more than a file of {} bytes can hold", what,
                                    tuples, from, s.fileSize));
    }
}

void checkDataArray(State& s, const std::map<std::string, std::string>& a) {
    const std::string what = describeArray(s, a);
    auto type = a.find("type");
    if (type == a.end()) return s.refuse(fmt::format("{} has no type; accepted types: {}", what, acceptedArrayTypes));
    if (!numericTypes.count(type->second)) {
        return s.refuse(fmt::format("{} has type '{}'; a particle file holds numeric arrays only, of type {}", what,
                                    abbreviated(type->second), acceptedArrayTypes));
    }
    auto format = a.find("format");
    if (format != a.end() && !oneOf(format->second, formats)) {
        return s.refuse(fmt::format("{} has format '{}'; accepted formats: {}", what, abbreviated(format->second),
                                    joinNames(formats)));
    }
    int nc = 1;
    auto components = a.find("NumberOfComponents");
    if (components != a.end()) {
        const std::string& v = components->second;
        if (!isCount(v) || std::stol(v) < 1 || std::stol(v) > maxComponents) {
            return s.refuse(fmt::format("{} has NumberOfComponents '{}'; accepted: 1 to {}", what, abbreviated(v),
                                        maxComponents));
        }
        nc = static_cast<int>(std::stol(v));
    }
    checkValueCount(s, a, what, type->second, nc);
    if (!s.problem.empty()) return;

    // VTK reads an array from <AppendedData> when it has an offset, whatever its format says;
    // the binary check must see the same arrays, so the two attributes must agree.
    const std::string f = format == a.end() ? std::string() : format->second;
    auto offset = a.find("offset");
    if (f == "appended" && offset == a.end()) return s.refuse(fmt::format("{} has format 'appended' but no offset", what));
    if (f != "appended" && offset != a.end()) {
        return s.refuse(fmt::format("{} has an offset but format '{}'; an offset belongs to format 'appended' only",
                                    what, abbreviated(f)));
    }
    if (f != "appended" && f != "binary") return;
    BinaryArray b;
    auto name = a.find("Name");
    if (name != a.end()) b.name = abbreviated(name->second);
    b.line = static_cast<int>(XML_GetCurrentLineNumber(s.parser));
    b.appended = f == "appended";
    if (b.appended) b.offset = std::stoull(offset->second);
    s.layout.arrays.push_back(std::move(b));
    s.collectingText = f == "binary";
}

// <Array type="String"> directly in <FieldData>, named as the writer names them.
void checkStringArray(State& s, const std::map<std::string, std::string>& a) {
    auto name = a.find("Name");
    auto type = a.find("type");
    if (s.open.empty() || s.open.back() != "FieldData" || name == a.end() || !oneOf(name->second, stringFieldData) ||
        type == a.end() || type->second != "String") {
        const std::string where = s.open.empty() ? std::string() : " in <" + s.open.back() + ">";
        return s.refuse(fmt::format("unexpected element <Array '{}'>{}: a particle file holds numeric <DataArray>s "
                                    "only (of type {}), and in <FieldData> the string arrays {}",
                                    name == a.end() ? std::string("(no name)") : abbreviated(name->second), where,
                                    acceptedArrayTypes, joinNames(stringFieldData)));
    }
    auto format = a.find("format");
    if (format != a.end() && !oneOf(format->second, formats)) {
        return s.refuse(fmt::format("{} has format '{}'; accepted formats: {}", describeArray(s, a),
                                    abbreviated(format->second), joinNames(formats)));
    }
}

void XMLCALL onStart(void* data, const XML_Char* name, const XML_Char** attrs) {
    State& s = *static_cast<State*>(data);
    const std::string element = name;
    const auto a = attributesOf(attrs);
    if (!s.sawRoot) {
        s.sawRoot = true;
        if (element != "VTKFile") return s.refuse(fmt::format("the root element is <{}>, not <VTKFile>", abbreviated(element)));
        auto type = a.find("type");
        if (type == a.end() || type->second != "PolyData") {
            return s.refuse(fmt::format("a VTK file of type '{}', not PolyData (.vtp)",
                                        type == a.end() ? std::string() : abbreviated(type->second)));
        }
        auto header = a.find("header_type");
        if (header != a.end() && header->second != "UInt32" && header->second != "UInt64") {
            return s.refuse(fmt::format("header_type '{}'; accepted: UInt32, UInt64", abbreviated(header->second)));
        }
        auto compressor = a.find("compressor");
        if (compressor != a.end() && !oneOf(compressor->second, compressors)) {
            return s.refuse(fmt::format("compressor '{}'; accepted: {}", abbreviated(compressor->second),
                                        joinNames(compressors)));
        }
        auto order = a.find("byte_order");
        if (order != a.end() && order->second != "LittleEndian" && order->second != "BigEndian") {
            return s.refuse(fmt::format("byte_order '{}'; accepted: LittleEndian, BigEndian", abbreviated(order->second)));
        }
        s.layout.headerWidth = header != a.end() && header->second == "UInt64" ? 8 : 4;
        s.layout.bigEndian = order != a.end() && order->second == "BigEndian";
        if (compressor != a.end()) s.layout.compressor = compressor->second;
    } else if (element == "Array") {
        checkStringArray(s, a);
        if (!s.problem.empty()) return;
    } else if (!oneOf(element, knownElements)) {
        std::string what = element;
        if (auto n = a.find("Name"); n != a.end()) what += " '" + abbreviated(n->second) + "'";
        return s.refuse(fmt::format("unexpected element <{}>{}: a particle file holds numeric <DataArray>s only "
                                    "(of type {})",
                                    abbreviated(what), s.open.empty() ? "" : " in <" + s.open.back() + ">",
                                    acceptedArrayTypes));
    }
    for (const auto& key : countAttributes) {
        auto v = a.find(key);
        if (v != a.end() && !isCount(v->second)) {
            return s.refuse(fmt::format("<{}> has {}=\"{}\"; expected a whole number >= 0", element, key,
                                        abbreviated(v->second)));
        }
    }
    if (element == "Piece") {
        s.piece.clear();
        for (const char* k : {"NumberOfPoints", "NumberOfVerts", "NumberOfLines", "NumberOfStrips", "NumberOfPolys"}) {
            if (auto v = a.find(k); v != a.end()) s.piece[k] = std::stoull(v->second);
        }
    }
    if (element == "DataArray") checkDataArray(s, a);
    if (!s.problem.empty()) return;
    if (element == "AppendedData") {
        auto encoding = a.find("encoding");
        if (encoding == a.end() || (encoding->second != "raw" && encoding->second != "base64")) {
            return s.refuse(fmt::format("<AppendedData> has encoding '{}'; accepted: raw, base64",
                                        encoding == a.end() ? std::string() : abbreviated(encoding->second)));
        }
        s.layout.appendedBase64 = encoding->second == "base64";
        s.layout.appendedTagStart = static_cast<std::uint64_t>(XML_GetCurrentByteIndex(s.parser));
        // Binary follows the tag: the header ends here.
        s.done = true;
        XML_StopParser(s.parser, XML_FALSE);
        return;
    }
    s.open.push_back(element);
}

void XMLCALL onEnd(void* data, const XML_Char*) {
    State& s = *static_cast<State*>(data);
    if (!s.open.empty()) s.open.pop_back();
    s.collectingText = false;
}

// The base64 text of an inline binary array, for the size check of its header.
void XMLCALL onText(void* data, const XML_Char* text, int length) {
    State& s = *static_cast<State*>(data);
    if (!s.collectingText) return;
    std::string& out = s.layout.arrays.back().text;
    for (int i = 0; i < length; ++i) {
        if (!std::isspace(static_cast<unsigned char>(text[i]))) out.push_back(text[i]);
    }
}

struct ParserDeleter {
    void operator()(XML_ParserStruct* p) const { XML_ParserFree(p); }
};

} // namespace

VtpLayout checkVtpHeader(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file.string(), 0, "", "cannot open the file");
    std::error_code ec;
    const std::uint64_t size = std::filesystem::file_size(file, ec);
    std::unique_ptr<XML_ParserStruct, ParserDeleter> parser(XML_ParserCreate(nullptr));
    if (!parser) throw std::bad_alloc();
    State s;
    s.parser = parser.get();
    s.fileSize = ec ? 0 : size;
    XML_SetUserData(parser.get(), &s);
    XML_SetElementHandler(parser.get(), onStart, onEnd);
    XML_SetCharacterDataHandler(parser.get(), onText);
    char chunk[65536];
    bool last = false;
    while (!last) {
        in.read(chunk, sizeof chunk);
        const std::streamsize got = in.gcount();
        last = got < static_cast<std::streamsize>(sizeof chunk);
        if (XML_Parse(parser.get(), chunk, static_cast<int>(got), last) == XML_STATUS_OK) continue;
        if (s.done) return s.layout;
        if (!s.problem.empty()) throw InputError(file.string(), s.problemLine, "", "refused .vtp file: " + s.problem);
        throw InputError(file.string(), static_cast<int>(XML_GetCurrentLineNumber(parser.get())), "",
                         fmt::format("malformed .vtp file: {}", XML_ErrorString(XML_GetErrorCode(parser.get()))));
    }
    if (!s.problem.empty()) throw InputError(file.string(), s.problemLine, "", "refused .vtp file: " + s.problem);
    return s.layout;
}

} // namespace shizuku::io
