#pragma once
// VTK's XML readers trust the header of a .vtp: an array of a type they do not expect (one
// `<DataArray type="String">` among the point data) crashed VTK 9.1's reader inside its parse.
// This check parses the XML header itself (expat) before VTK sees the file and accepts only what
// a particle file consists of: a PolyData file of numeric DataArrays in one of VTK's own formats.
#include <filesystem>
#include <string>

namespace shizuku::io {

// The numeric VTK array types a particle file may hold, for messages.
extern const char* const acceptedArrayTypes;

// Throws InputError(file, line, "", reason) for malformed XML, a file that is not VTK PolyData,
// an element a particle file has no use for, or an array whose type, format or number of
// components VTK's reader is not to be trusted with; the reason names the array and what is
// accepted. The header ends at <AppendedData> (binary after it) or at the end of the file.
void checkVtpHeader(const std::filesystem::path& file);

} // namespace shizuku::io
