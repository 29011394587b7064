#include "io/VtpHeaderCheck.hpp"

#include "core/Error.hpp"

#include <expat.h>
#include <fmt/format.h>

#include <algorithm>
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
const std::vector<std::string> numericTypes = {"Int8", "UInt8", "Int16", "UInt16", "Int32",
                                               "UInt32", "Int64", "UInt64", "Float32", "Float64"};
const std::vector<std::string> formats = {"ascii", "binary", "appended"};
const std::vector<std::string> stringFieldData = {"MaterialNames", "FieldUnits"};
const std::vector<std::string> compressors = {"vtkZLibDataCompressor", "vtkLZ4DataCompressor",
                                              "vtkLZMADataCompressor"};
// Attributes that VTK reads as counts or offsets: whole numbers, never negative.
const std::vector<std::string> countAttributes = {"NumberOfPoints", "NumberOfVerts", "NumberOfLines",
                                                  "NumberOfStrips", "NumberOfPolys", "NumberOfTuples", "offset"};
constexpr int maxComponents = 9; // a 3x3 tensor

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

void checkDataArray(State& s, const std::map<std::string, std::string>& a) {
    const std::string what = describeArray(s, a);
    auto type = a.find("type");
    if (type == a.end()) return s.refuse(fmt::format("{} has no type; accepted types: {}", what, acceptedArrayTypes));
    if (!oneOf(type->second, numericTypes)) {
        return s.refuse(fmt::format("{} has type '{}'; a particle file holds numeric arrays only, of type {}", what,
                                    abbreviated(type->second), acceptedArrayTypes));
    }
    auto format = a.find("format");
    if (format != a.end() && !oneOf(format->second, formats)) {
        return s.refuse(fmt::format("{} has format '{}'; accepted formats: {}", what, abbreviated(format->second),
                                    joinNames(formats)));
    }
    auto components = a.find("NumberOfComponents");
    if (components != a.end()) {
        const std::string& v = components->second;
        if (!isCount(v) || std::stol(v) < 1 || std::stol(v) > maxComponents) {
            return s.refuse(fmt::format("{} has NumberOfComponents '{}'; accepted: 1 to {}", what, abbreviated(v),
                                        maxComponents));
        }
    }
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
    if (element == "DataArray") checkDataArray(s, a);
    if (element == "AppendedData") {
        // Raw binary follows the tag: the header ends here.
        s.done = true;
        XML_StopParser(s.parser, XML_FALSE);
        return;
    }
    s.open.push_back(element);
}

void XMLCALL onEnd(void* data, const XML_Char*) {
    State& s = *static_cast<State*>(data);
    if (!s.open.empty()) s.open.pop_back();
}

struct ParserDeleter {
    void operator()(XML_ParserStruct* p) const { XML_ParserFree(p); }
};

} // namespace

void checkVtpHeader(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file.string(), 0, "", "cannot open the file");
    std::unique_ptr<XML_ParserStruct, ParserDeleter> parser(XML_ParserCreate(nullptr));
    if (!parser) throw std::bad_alloc();
    State s;
    s.parser = parser.get();
    XML_SetUserData(parser.get(), &s);
    XML_SetElementHandler(parser.get(), onStart, onEnd);
    char chunk[65536];
    bool last = false;
    while (!last) {
        in.read(chunk, sizeof chunk);
        const std::streamsize got = in.gcount();
        last = got < static_cast<std::streamsize>(sizeof chunk);
        if (XML_Parse(parser.get(), chunk, static_cast<int>(got), last) == XML_STATUS_OK) continue;
        if (s.done) return;
        if (!s.problem.empty()) throw InputError(file.string(), s.problemLine, "", "refused .vtp file: " + s.problem);
        throw InputError(file.string(), static_cast<int>(XML_GetCurrentLineNumber(parser.get())), "",
                         fmt::format("malformed .vtp file: {}", XML_ErrorString(XML_GetErrorCode(parser.get()))));
    }
    if (!s.problem.empty()) throw InputError(file.string(), s.problemLine, "", "refused .vtp file: " + s.problem);
}

} // namespace shizuku::io
