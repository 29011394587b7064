#pragma once
// VTK's XML readers trust the header of a .vtp: an array of a type they do not expect (one
// `<DataArray type="String">` among the point data) crashed VTK 9.1's reader inside its parse.
// This check parses the XML header itself (expat) before VTK sees the file and accepts only what
// a particle file consists of: a PolyData file of numeric DataArrays in one of VTK's own formats.
// It also returns where each binary array's size header lies, for BinaryHeaderCheck: the same
// parse that VTK will make, so the two never disagree on which arrays are binary or where.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace shizuku::io {

// The numeric VTK array types a particle file may hold, for messages.
extern const char* const acceptedArrayTypes;

// One array whose values VTK decodes from binary, behind a size header it trusts.
struct BinaryArray {
    std::string name;
    int line = 0;
    bool appended = false;     // in <AppendedData> at `offset`; otherwise inline (format="binary")
    std::uint64_t offset = 0;  // appended: bytes (raw) or characters (base64) after the '_'
    std::string text;          // inline: the element's base64 text, whitespace removed
};

struct VtpLayout {
    int headerWidth = 4;            // header_type UInt32 (4 bytes) or UInt64 (8)
    bool bigEndian = false;
    std::string compressor;         // "" when the data are not compressed
    bool appendedBase64 = false;    // <AppendedData encoding="base64"> (else raw)
    std::uint64_t appendedTagStart = 0; // file offset of the '<' of <AppendedData ...>; 0: none
    std::vector<BinaryArray> arrays;
};

// Throws InputError(file, line, "", reason) for malformed XML, a file that is not VTK PolyData,
// an element a particle file has no use for, an array whose type, format, number of components
// or number of values VTK's reader is not to be trusted with, or an offset on an array that is
// not appended (and none on one that is); the reason names the array and what is accepted. The
// header ends at <AppendedData> (binary after it) or at the end of the file.
VtpLayout checkVtpHeader(const std::filesystem::path& file);

} // namespace shizuku::io
