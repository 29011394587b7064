// The size headers in front of binary arrays are checked before VTK reads them, in each of the
// three encodings VTK decodes (raw and base64 appended data, inline base64): a file as VTK writes
// it reads, and a header that claims more than the file holds is refused with the array's name.
#include "io/VtpReader.hpp"

#include "TempDir.hpp"
#include "core/Error.hpp"

#include <gtest/gtest.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

using namespace shizuku;

namespace {

std::string base64(const std::string& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        std::uint32_t v = 0;
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
        for (std::size_t k = 0; k < 3; ++k) v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
        for (std::size_t k = 0; k < 4; ++k) out.push_back(k <= n ? digits[(v >> (18 - 6 * k)) & 63] : '=');
    }
    return out;
}

// An uncompressed array as VTK stores it: a UInt32 byte count, then the values (little endian).
std::string withHeader(const std::vector<double>& values, std::uint32_t claimed = UINT32_MAX) {
    const std::uint32_t n = claimed == UINT32_MAX ? static_cast<std::uint32_t>(8 * values.size()) : claimed;
    std::string header(4, '\0');
    std::memcpy(header.data(), &n, 4);
    std::string data(8 * values.size(), '\0');
    std::memcpy(data.data(), values.data(), data.size());
    return header + data;
}

const std::vector<double> points = {0, 0, 0, 0.5, 0.25, 0, 1, 1, 0};
const std::vector<double> density = {1, 2, 3};

std::string polyData(const std::string& pointData, const std::string& pointsArray, const std::string& appended) {
    return "<?xml version=\"1.0\"?>\n"
           "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\" header_type=\"UInt32\">\n"
           "  <PolyData>\n"
           "    <Piece NumberOfPoints=\"3\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" "
           "NumberOfPolys=\"0\">\n"
           "      <PointData>\n        " + pointData + "\n      </PointData>\n"
           "      <Points>\n        " + pointsArray + "\n      </Points>\n"
           "    </Piece>\n"
           "  </PolyData>\n" + appended +
           "</VTKFile>\n";
}

// Inline base64 (format="binary"): VTK encodes the header and the values as two base64 runs.
std::string inlineFile(std::uint32_t claimedDensityBytes = UINT32_MAX) {
    const auto encoded = [](const std::vector<double>& v, std::uint32_t claimed) {
        const std::string raw = withHeader(v, claimed);
        return base64(raw.substr(0, 4)) + base64(raw.substr(4));
    };
    return polyData("<DataArray type=\"Float64\" Name=\"rho\" format=\"binary\">" + encoded(density, claimedDensityBytes) +
                        "</DataArray>",
                    "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">\n          " +
                        encoded(points, UINT32_MAX) + "\n        </DataArray>",
                    "");
}

// Appended data, raw or base64; offsets count bytes (raw) or characters (base64) after the '_'.
std::string appendedFile(bool asBase64, std::uint32_t claimedDensityBytes = UINT32_MAX) {
    const auto stored = [&](const std::vector<double>& v, std::uint32_t claimed) {
        const std::string raw = withHeader(v, claimed);
        return asBase64 ? base64(raw.substr(0, 4)) + base64(raw.substr(4)) : raw;
    };
    const std::string rho = stored(density, claimedDensityBytes);
    const std::string pos = stored(points, UINT32_MAX);
    return polyData("<DataArray type=\"Float64\" Name=\"rho\" format=\"appended\" offset=\"0\"/>",
                    "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" offset=\"" +
                        std::to_string(rho.size()) + "\"/>",
                    std::string("  <AppendedData encoding=\"") + (asBase64 ? "base64" : "raw") + "\">\n   _" + rho + pos +
                        "\n  </AppendedData>\n");
}

std::filesystem::path write(const test::TempDir& dir, const std::string& name, const std::string& text) {
    const auto file = dir / name;
    std::ofstream(file, std::ios::binary) << text;
    return file;
}

void expectReadsBack(const std::filesystem::path& file) {
    const VtpData d = readVtp(file, 3);
    ASSERT_EQ(d.particles.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(d.particles.scalar("rho")[i], density[i]);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(d.particles.component("Position", k)[i], points[3 * i + k]);
    }
}

std::string reasonOf(const std::filesystem::path& file) {
    try {
        readVtp(file, 3);
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), file.string());
        return e.reason();
    }
    return "";
}

TEST(VtpBinaryHeaders, EachEncodingOfAGoodFileReads) {
    test::TempDir dir;
    expectReadsBack(write(dir, "inline.vtp", inlineFile()));
    expectReadsBack(write(dir, "raw.vtp", appendedFile(false)));
    expectReadsBack(write(dir, "base64.vtp", appendedFile(true)));
}

TEST(VtpBinaryHeaders, AHeaderClaimingMoreThanTheFileIsRefusedInEachEncoding) {
    test::TempDir dir;
    const std::uint32_t huge = 4000000000u;
    for (const auto& [name, text] : {std::pair{"inline.vtp", inlineFile(huge)}, std::pair{"raw.vtp", appendedFile(false, huge)},
                                     std::pair{"base64.vtp", appendedFile(true, huge)}}) {
        const std::string why = reasonOf(write(dir, name, text));
        EXPECT_NE(why.find("array 'rho': 4000000000 bytes of data do not fit in the file"), std::string::npos)
            << name << ": " << why;
    }
}

// VTK allocates NumberOfPoints values per array before it reads any: a count no file of this
// size can hold is refused first.
TEST(VtpBinaryHeaders, ACountNoFileOfItsSizeCanHoldIsRefused) {
    test::TempDir dir;
    std::string text = appendedFile(false);
    text.replace(text.find("NumberOfPoints=\"3\""), 18, "NumberOfPoints=\"99999999999\"");
    const std::string why = reasonOf(write(dir, "count.vtp", text));
    EXPECT_NE(why.find("array 'rho' in <PointData> would hold 99999999999 values (the piece's NumberOfPoints)"),
              std::string::npos)
        << why;
}

TEST(VtpBinaryHeaders, AnOffsetAndTheFormatMustAgree) {
    test::TempDir dir;
    std::string text = appendedFile(false);
    text.replace(text.find("format=\"appended\" offset=\"0\""), 17, "format=\"binary\"");
    EXPECT_NE(reasonOf(write(dir, "offset.vtp", text)).find("array 'rho' in <PointData> has an offset but format 'binary'"),
              std::string::npos);
    text = appendedFile(false);
    text.replace(text.find(" offset=\"0\""), 11, "");
    EXPECT_NE(reasonOf(write(dir, "nooffset.vtp", text)).find("array 'rho' in <PointData> has format 'appended' but no offset"),
              std::string::npos);
    text = appendedFile(false);
    text.replace(text.find("encoding=\"raw\""), 14, "encoding=\"hex\"");
    EXPECT_NE(reasonOf(write(dir, "encoding.vtp", text)).find("<AppendedData> has encoding 'hex'; accepted: raw, base64"),
              std::string::npos);
}

// Files as VTK's own writer makes them in the modes Shizuku's writer does not use: compressed
// (zlib, its headers then list every block) inline base64, and base64 appended data.
TEST(VtpBinaryHeaders, VtksOwnCompressedBase64FilesRead) {
    test::TempDir dir;
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    auto pts = vtkSmartPointer<vtkPoints>::New();
    pts->SetDataTypeToDouble();
    for (std::size_t i = 0; i < 3; ++i) pts->InsertNextPoint(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
    poly->SetPoints(pts);
    auto rho = vtkSmartPointer<vtkDoubleArray>::New();
    rho->SetName("rho");
    for (double v : density) rho->InsertNextValue(v);
    poly->GetPointData()->AddArray(rho);
    for (const bool appended : {false, true}) {
        const auto file = dir / (appended ? "appended64.vtp" : "binary.vtp");
        auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
        writer->SetInputData(poly);
        writer->SetFileName(file.c_str());
        writer->SetCompressorTypeToZLib();
        if (appended) {
            writer->SetDataModeToAppended();
            writer->EncodeAppendedDataOn();
        } else {
            writer->SetDataModeToBinary();
        }
        ASSERT_EQ(writer->Write(), 1);
        expectReadsBack(file);
    }
}

} // namespace
