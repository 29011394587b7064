#pragma once
// VTK trusts the size headers in front of a .vtp's binary arrays: one flipped byte there makes it
// allocate or loop over billions of blocks (a hang or an out-of-memory kill, not an error). This
// check decodes only those headers, for every array VTK will decode from binary (raw or base64
// appended data, inline base64), and compares them with the bytes the file holds, before VTK
// gets the file.
#include "io/VtpHeaderCheck.hpp"

#include <filesystem>

namespace shizuku::io {

// Throws InputError(file, line of the array, "", reason naming the array) unless every binary
// array's header fits in the file. `layout` is what checkVtpHeader returned for the same file.
void checkBinaryHeaders(const std::filesystem::path& file, const VtpLayout& layout);

} // namespace shizuku::io
