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
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>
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

vtkSmartPointer<vtkStringArray> stringArray(const char* name, const std::vector<std::string>& values) {
    auto a = make<vtkStringArray>();
    a->SetName(name);
    for (const auto& v : values) a->InsertNextValue(v);
    return a;
}

// "MaterialNames" and "FieldUnits": what ParaView's spreadsheet and the Python reader show beside
// the numbers.
void addLabels(vtkFieldData* fd, vtkPointData* pd, int dim, const std::vector<std::string>& materialNames) {
    if (!materialNames.empty()) fd->AddArray(stringArray("MaterialNames", materialNames));
    std::vector<std::string> units;
    for (int i = 0; i < pd->GetNumberOfArrays(); ++i) {
        const std::string name = pd->GetArrayName(i);
        if (auto unit = fieldUnit(name, dim)) units.push_back(name + " [" + *unit + "]");
    }
    fd->AddArray(stringArray("FieldUnits", units));
}

vtkSmartPointer<vtkPolyData> toPolyData(const Particles& p, double time, const std::vector<std::string>& names,
                                        const std::vector<std::string>& materialNames) {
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
    addLabels(poly->GetFieldData(), pd, dim, materialNames);
    return poly;
}

} // namespace

std::optional<std::string> fieldUnit(const std::string& name, int dim) {
    // Per unit depth (2D) or area (1D): the D-dimensional measure times the missing metres.
    static const char* const volume[] = {"m", "m^2", "m^3"};
    static const char* const mass[] = {"kg/m^2", "kg/m", "kg"};
    static const char* const energy[] = {"J/m^2", "J/m", "J"};
    const int d = std::clamp(dim, 1, 3) - 1;
    const std::map<std::string, std::string> units = {
        {field::velocity, "m/s"},
        {field::acceleration, "m/s^2"},
        {field::mass, mass[d]},
        {field::density, "kg/m^3"},
        {field::pressure, "Pa"},
        {field::internalEnergy, "J/kg"},
        {field::energyRate, "W/kg"},
        {field::smoothingLength, "m"},
        {field::soundSpeed, "m/s"},
        {field::signalVelocity, "m/s"},
        {field::gradHFactor, ""},
        {field::volume, volume[d]},
        {field::volumeRate, std::string(volume[d]) + "/s"},
        {field::pressureVolume, energy[d]},
        {field::pressureVolumeRate, std::string(energy[d]) + "/s"},
        {field::energyDensity, "J/m^3"},
        {field::velocityDivergence, "1/s"},
        {field::velocityCurl, "1/s"},
        {field::balsara, ""},
        {field::viscosityAlpha, ""},
        {field::timeBin, ""},
        {field::timeStepActive, ""},
        {"Id", ""},
        {"Material", ""},
    };
    auto it = units.find(name);
    if (it == units.end()) return std::nullopt;
    return it->second;
}

void writeVtp(const std::filesystem::path& file, const Particles& p, double time,
              const std::vector<std::string>& extraFields, const std::vector<std::string>& materialNames) {
    const auto names = fieldsToWrite(file, p, extraFields);
    auto poly = toPolyData(p, time, names, materialNames);

    const std::filesystem::path tmp = io::createTemporary(file); // O_EXCL, O_NOFOLLOW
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
            messages = vtkErrorCode::GetStringFromErrorCode(code); // the system's reason (e.g. "File too large")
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
