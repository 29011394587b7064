#include "io/VtpWriter.hpp"

#include "core/Error.hpp"
#include "core/FieldNames.hpp"
#include "io/AtomicFile.hpp"
#include "io/VtkMessages.hpp"

#include <fmt/format.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace shizuku {

namespace {

template <class T>
vtkSmartPointer<T> make() {
    return vtkSmartPointer<T>::New();
}

// Interleaves a field's first n values into a VTK array; vector fields always get three
// components because ParaView only treats 3-component arrays as vectors (glyphs, stream lines).
vtkSmartPointer<vtkDoubleArray> toArray(const Field& f, std::size_t n, int dim) {
    auto a = make<vtkDoubleArray>();
    a->SetName(f.name.c_str());
    const int nc = f.components();
    a->SetNumberOfComponents(nc);
    a->SetNumberOfTuples(static_cast<vtkIdType>(n));
    double* out = a->GetPointer(0);
    for (int k = 0; k < nc; ++k) {
        const bool used = !f.vector || k < dim;
        const double* in = f.data[k].data();
        for (std::size_t i = 0; i < n; ++i) out[i * nc + k] = used ? in[i] : 0.0;
    }
    return a;
}

// Fields to write, in a stable order: those marked for output, then the extra ones asked for.
std::vector<std::string> fieldsToWrite(const std::filesystem::path& file, const Particles& p,
                                       const std::vector<std::string>& extraFields) {
    std::vector<std::string> names;
    for (const auto& name : p.fieldNames()) {
        if (name != field::position && p.field(name).write) names.push_back(name);
    }
    for (const auto& name : extraFields) {
        if (!p.has(name)) {
            throw std::invalid_argument(fmt::format("cannot write field '{}' to '{}': no such particle field{}", name,
                                                    file.string(), didYouMean(name, p.fieldNames())));
        }
        if (name != field::position && std::find(names.begin(), names.end(), name) == names.end()) {
            names.push_back(name);
        }
    }
    return names;
}

vtkSmartPointer<vtkPolyData> toPolyData(const Particles& p, double time, const std::vector<std::string>& names) {
    const std::size_t n = p.size();
    const vtkIdType nv = static_cast<vtkIdType>(n);
    const int dim = p.dim();

    auto coords = toArray(p.field(field::position), n, dim);
    auto points = make<vtkPoints>();
    points->SetData(coords);

    // One vertex cell per particle, so ParaView renders points without a glyph filter.
    auto offsets = make<vtkIdTypeArray>();
    auto connectivity = make<vtkIdTypeArray>();
    offsets->SetNumberOfValues(nv + 1);
    connectivity->SetNumberOfValues(nv);
    for (vtkIdType i = 0; i < nv; ++i) {
        offsets->SetValue(i, i);
        connectivity->SetValue(i, i);
    }
    offsets->SetValue(nv, nv);
    auto verts = make<vtkCellArray>();
    verts->SetData(offsets, connectivity);

    auto poly = make<vtkPolyData>();
    poly->SetPoints(points);
    poly->SetVerts(verts);

    vtkPointData* pd = poly->GetPointData();
    for (const auto& name : names) pd->AddArray(toArray(p.field(name), n, dim));

    auto ids = make<vtkTypeInt64Array>();
    ids->SetName("Id");
    ids->SetNumberOfValues(nv);
    std::copy_n(p.ids().begin(), n, ids->GetPointer(0));
    pd->AddArray(ids);

    auto materials = make<vtkIntArray>();
    materials->SetName("Material");
    materials->SetNumberOfValues(nv);
    std::copy_n(p.materials().begin(), n, materials->GetPointer(0));
    pd->AddArray(materials);

    auto timeValue = make<vtkDoubleArray>();
    timeValue->SetName("TimeValue");
    timeValue->SetNumberOfValues(1);
    timeValue->SetValue(0, time);
    poly->GetFieldData()->AddArray(timeValue);
    return poly;
}

} // namespace

void writeVtp(const std::filesystem::path& file, const Particles& p, double time,
              const std::vector<std::string>& extraFields) {
    const auto names = fieldsToWrite(file, p, extraFields);
    auto poly = toPolyData(p, time, names);

    const std::filesystem::path tmp = io::temporaryPath(file);
    int ok = 0;
    std::string messages;
    {
        io::VtkMessageCapture capture;
        auto writer = make<vtkXMLPolyDataWriter>();
        writer->SetFileName(tmp.c_str());
        writer->SetInputData(poly);
        writer->SetDataModeToAppended();
        writer->EncodeAppendedDataOff(); // raw bytes, not base64
        writer->SetCompressorTypeToZLib();
        writer->SetHeaderTypeToUInt64(); // arrays over 4 GiB
        ok = writer->Write();
        if (capture.hasErrors()) ok = 0;
        // VTK's own messages are a pipeline trace; what failed is in its error code. A full disk
        // is said as the system says it (its stream does not keep errno).
        const unsigned long code = writer->GetErrorCode();
        if (code == vtkErrorCode::OutOfDiskSpaceError) {
            messages = std::strerror(ENOSPC);
        } else if (code != vtkErrorCode::NoError) {
            messages = fmt::format("{} ({})", vtkErrorCode::GetStringFromErrorCode(code), abbreviated(capture.summary(), 300));
        } else {
            messages = abbreviated(capture.summary(), 300);
        }
    }
    if (!ok) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw std::runtime_error(fmt::format("cannot write '{}'{}", file.string(),
                                             messages.empty() ? std::string() : ": " + messages));
    }
    io::commitTemporary(tmp, file);
}

} // namespace shizuku
