#include "io/VtpReader.hpp"

#include "core/Error.hpp"
#include "core/FieldNames.hpp"
#include "io/BinaryHeaderCheck.hpp"
#include "io/VtpHeaderCheck.hpp"
#include "io/VtkMessages.hpp"

#include <fmt/format.h>
#include <vtkAOSDataArrayTemplate.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <system_error>

namespace shizuku {

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& reason) {
    throw InputError(file.string(), 0, "", reason);
}

// 64-bit ids do not survive a trip through double beyond 2^53, so integer arrays of 8-byte types
// are read directly; anything else (another tool's Int32 or Float64 ids) through GetComponent.
template <class T>
bool copyInt64(vtkDataArray* a, std::vector<std::int64_t>& out) {
    auto* typed = vtkAOSDataArrayTemplate<T>::FastDownCast(a);
    if (!typed) return false;
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<std::int64_t>(typed->GetValue(static_cast<vtkIdType>(i)));
    return true;
}

template <class T>
void readIntegers(const std::filesystem::path& file, vtkDataArray* a, std::vector<T>& out) {
    if (a->GetNumberOfComponents() != 1) {
        fail(file, fmt::format("point array '{}' has {} components, expected 1", a->GetName(), a->GetNumberOfComponents()));
    }
    if constexpr (sizeof(T) == 8) {
        if (copyInt64<long long>(a, out) || copyInt64<long>(a, out) || copyInt64<unsigned long long>(a, out) ||
            copyInt64<unsigned long>(a, out)) {
            return;
        }
    }
    for (std::size_t i = 0; i < out.size(); ++i) {
        const double v = a->GetComponent(static_cast<vtkIdType>(i), 0);
        if (!std::isfinite(v) || v != std::floor(v)) {
            fail(file, fmt::format("point array '{}' holds {} at point {}, expected an integer", a->GetName(), v, i));
        }
        out[i] = static_cast<T>(v);
    }
}

void readField(vtkDataArray* a, Particles& p, int dim) {
    const std::string name = a->GetName();
    const int nc = a->GetNumberOfComponents();
    const std::size_t n = p.size();
    if (nc == 1) {
        p.addScalar(name, true);
    } else {
        p.addVector(name, true);
    }
    Field& f = p.field(name);
    const int used = nc == 1 ? 1 : dim;
    for (int k = 0; k < used; ++k) {
        double* out = f.data[k].data();
        for (std::size_t i = 0; i < n; ++i) out[i] = a->GetComponent(static_cast<vtkIdType>(i), k);
    }
}

// With appended data VTK's XML parser stops where the binary block begins and never sees the
// end of the file, so a file cut inside its last (often empty) arrays reads without complaint.
// Every complete VTK XML file ends with the closing tag; check for it.
bool endsWithClosingTag(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    const std::string tag = "</VTKFile>";
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    const std::streamoff tail = std::min<std::streamoff>(size, 256);
    std::string end(static_cast<std::size_t>(tail), '\0');
    in.seekg(size - tail);
    in.read(end.data(), tail);
    if (!in) return false;
    while (!end.empty() && std::isspace(static_cast<unsigned char>(end.back()))) end.pop_back();
    return end.size() >= tag.size() && end.compare(end.size() - tag.size(), tag.size(), tag) == 0;
}

// The file's text without its string <Array> elements, which VtpHeaderCheck allows only as the
// writer's own MaterialNames and FieldUnits in <FieldData>. VTK 9.1's string-array reader reads
// out of bounds on a damaged one (vtpFuzzer: an appended FieldUnits whose NumberOfTuples does not
// match its data, heap-use-after-free in vtkXMLReader::ReadArrayValues), and nothing read here
// needs them (the Python reader and ParaView read them themselves). Appended offsets count from
// the start of <AppendedData>, so removing header elements leaves them valid.
std::string withoutStringArrays(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::size_t at = 0;
    for (;;) {
        const std::size_t headerEnd = std::min(text.find("<AppendedData"), text.size());
        at = text.find("<Array", at);
        if (at >= headerEnd) break;
        const char next = at + 6 < text.size() ? text[at + 6] : '\0';
        if (next != ' ' && next != '\t' && next != '\n' && next != '\r' && next != '>') {
            at += 6; // another element whose name begins with "Array"
            continue;
        }
        const std::size_t close = text.find('>', at);
        if (close == std::string::npos || close >= headerEnd) break; // the header check refused such a file
        std::size_t end = close + 1;
        if (text[close - 1] != '/') {
            const std::size_t endTag = text.find("</Array>", close);
            if (endTag == std::string::npos || endTag >= headerEnd) break;
            end = endTag + 8;
        }
        text.erase(at, end - at);
    }
    return text;
}

vtkSmartPointer<vtkPolyData> readPolyData(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) fail(file, "file not found");
    if (!std::filesystem::is_regular_file(file, ec)) fail(file, "not a regular file");
    if (std::filesystem::file_size(file, ec) == 0) fail(file, "file is empty");

    io::VtkMessageCapture capture;
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    if (!reader->CanReadFile(file.c_str())) {
        std::string why = capture.summary();
        fail(file, "not a VTK XML PolyData (.vtp) file" + (why.empty() ? std::string() : ": " + why));
    }
    if (!endsWithClosingTag(file)) fail(file, "truncated .vtp file: it does not end with </VTKFile>");
    const io::VtpLayout layout = io::checkVtpHeader(file);
    io::checkBinaryHeaders(file, layout);
    const std::string text = withoutStringArrays(file);
    reader->ReadFromInputStringOn();
    reader->SetInputString(text);
    try {
        reader->Update();
    } catch (const std::exception& e) {
        // Scrambled compression headers can ask for absurd buffer sizes (std::bad_alloc).
        std::string why = capture.summary();
        fail(file, fmt::format("corrupt .vtp file: reading failed ({}){}", e.what(), why.empty() ? "" : ": " + why));
    }
    // VTK returns partial or empty data on a damaged file and only says so in its messages.
    if (reader->GetErrorCode() != 0 || capture.hasErrors()) {
        std::string why = capture.summary();
        fail(file, "corrupt or truncated .vtp file" + (why.empty() ? std::string() : ": " + why));
    }
    vtkSmartPointer<vtkPolyData> poly = reader->GetOutput();
    if (!poly) fail(file, "corrupt .vtp file: the reader produced no data");
    return poly;
}

} // namespace

VtpData readVtp(const std::filesystem::path& file, int dim) {
    vtkSmartPointer<vtkPolyData> poly = readPolyData(file);
    const vtkIdType nPoints = poly->GetNumberOfPoints();
    vtkPoints* points = poly->GetPoints();
    if (nPoints > 0 && (!points || !points->GetData())) fail(file, "corrupt .vtp file: points are missing");

    VtpData out{Particles(dim), 0.0, {}};
    Particles& p = out.particles;
    const std::size_t n = static_cast<std::size_t>(nPoints);
    p.resize(n);
    for (int k = 0; k < dim; ++k) {
        double* x = p.component(field::position, k);
        for (std::size_t i = 0; i < n; ++i) x[i] = points->GetPoint(static_cast<vtkIdType>(i))[k];
    }

    bool haveIds = false;
    vtkPointData* pd = poly->GetPointData();
    for (int a = 0; a < pd->GetNumberOfArrays(); ++a) {
        vtkAbstractArray* abstract = pd->GetAbstractArray(a);
        const std::string name = abstract && abstract->GetName() ? abstract->GetName() : "";
        if (name.empty()) fail(file, fmt::format("point array {} has no name", a));
        auto* array = vtkDataArray::SafeDownCast(abstract);
        if (!array) fail(file, fmt::format("point array '{}' is not numeric", name));
        if (array->GetNumberOfTuples() != nPoints) {
            fail(file, fmt::format("point array '{}' has {} values but there are {} points", name,
                                   array->GetNumberOfTuples(), nPoints));
        }
        out.arrays.push_back(name);
        if (name == "Id") {
            readIntegers(file, array, p.ids());
            haveIds = true;
        } else if (name == "Material") {
            readIntegers(file, array, p.materials());
        } else if (name == field::position) {
            continue; // the points are the positions
        } else if (array->GetNumberOfComponents() == 1 || array->GetNumberOfComponents() == 3) {
            readField(array, p, dim);
        } else {
            fail(file, fmt::format("point array '{}' has {} components; only scalars (1) and vectors (3) are supported",
                                   name, array->GetNumberOfComponents()));
        }
    }
    if (!haveIds) {
        for (std::size_t i = 0; i < n; ++i) p.ids()[i] = static_cast<std::int64_t>(i);
    }

    if (vtkDataArray* t = poly->GetFieldData()->GetArray("TimeValue")) {
        if (t->GetNumberOfTuples() < 1) fail(file, "field array 'TimeValue' is empty");
        out.time = t->GetComponent(0, 0);
    }
    return out;
}

} // namespace shizuku
