// sphSample: compares a case's output with an exact solution (system/sampleDict):
//
//   exact: {type: riemann, left: [1, 0, 1], right: [0.125, 0, 0.1], gamma: 1.4, periodic: [-1, 1]}
//   profile: {type: cartesian}  # or {type: radial, centre: [0.5, 0.5]} (see below)
//   errors:
//     fields: [Density, Velocity, Pressure]
//     min: [-0.5]          # region where errors are measured (default: everywhere)
//     max: [0.5]
//     weight: particle     # particle: mean over particles; volume: weighted by m/ρ
//
// Writes postProcessing/sample/<output>.csv (positions, values and exact values of the
// particles in the region) and appends the L1 errors to postProcessing/sample/errors.csv.
//
// A radial profile (blasts, vortices) measures r = |x - centre| (centre: the exact solution's
// own; given only for a solution without one, or equal to it), writes r as a column, takes
// min/max as one radius each ([rmin], [rmax]) and adds two fields made from the particles'
// Velocity: RadialVelocity (along r̂) and AzimuthalVelocity (along ẑ × r̂, from the x-y
// components). A cartesian profile measures a vector field by its x component (a tube).
#include "../../common/ApplicationMain.hpp"
#include "core/Error.hpp"
#include "core/FieldNames.hpp"
#include "core/Params.hpp"
#include "exact/ErrorNorms.hpp"
#include "exact/ExactRegistry.hpp"
#include "io/AtomicFile.hpp"
#include "io/CaseLock.hpp"
#include "io/PvdSeries.hpp"
#include "io/VtpReader.hpp"
#include "simulation/Case.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <limits>

using namespace shizuku;
namespace fs = std::filesystem;

namespace {

// The value of a particle field for errors: vector fields are measured by their x component
// (a tube) — the exact solutions name "Velocity" as the velocity along x.
const double* fieldData(const Particles& p, const std::string& name, const fs::path& file) {
    if (!p.has(name)) throw InputError(file.string(), 0, name, fmt::format("output has no array '{}'", name));
    return p.field(name).data[0].data();
}

// Radial and azimuthal components of a particle's velocity about the centre (0 at the centre).
struct RadialParts {
    double r, vr, vphi;
};
RadialParts radialParts(const Particles& p, std::size_t i, int dim, const std::array<double, 3>& c) {
    std::array<double, 3> d{0, 0, 0}, v{0, 0, 0};
    double r2 = 0;
    for (int k = 0; k < dim; ++k) {
        d[k] = p.component(field::position, k)[i] - c[k];
        v[k] = p.component(field::velocity, k)[i];
        r2 += d[k] * d[k];
    }
    double r = std::sqrt(r2), rxy = std::hypot(d[0], d[1]);
    double vr = r > 0 ? (d[0] * v[0] + d[1] * v[1] + d[2] * v[2]) / r : 0.0;
    double vphi = rxy > 0 ? (d[0] * v[1] - d[1] * v[0]) / rxy : 0.0;
    return {r, vr, vphi};
}

// The file's text, "" if it does not exist.
std::string readText(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"sphSample: errors of a case's output against an exact solution", "sphSample"};
    useOpenFoamStyleHelp(app);
    std::string caseDir = ".";
    double time = std::numeric_limits<double>::quiet_NaN();
    app.add_option("-c,--case", caseDir, "case directory")->option_text("DIR");
    app.add_option("case_dir", caseDir, "case directory");
    app.add_option("--time", time, "output time to sample (nearest written; default: the latest)")->option_text("T");
    if (auto code = parseArguments(app, openFoamStyleArgs(argc, argv, {"case", "time"}))) return *code;
    return runReportingErrors([&] {
        Case c(caseDir);
        io::CaseLock lock(c.dir(), "sphSample"); // it writes postProcessing/
        const ParamList declared = sampleDictParams();
        const Params sample(Dictionary::fromFile(c.file("system/sampleDict")), declared, "system/sampleDict", {});
        const int dim = c.dimension();
        auto exact = exactRegistry().create(sample.dict().sub("exact"));
        const Params profileDict(sample.dict().subOrEmpty("profile"), subParams(declared, "profile"),
                                 "sampleDict 'profile'", {});
        const bool radial = profileDict.word("type") == "radial";
        std::array<double, 3> centre{0, 0, 0};
        if (radial) {
            auto given = profileDict.reals("centre");
            auto own = exact->centre();
            if (!given.empty()) {
                if (given.size() != static_cast<std::size_t>(dim))
                    throw profileDict.error("centre", fmt::format("expected {} coordinates", dim));
                std::copy(given.begin(), given.end(), centre.begin());
                // Particles about one centre against an exact solution about another would
                // measure the offset, not the run.
                for (int k = 0; own && k < dim; ++k)
                    if (centre[k] != (*own)[k])
                        throw profileDict.error("centre", fmt::format("({}) differs from the exact solution's centre "
                                                                      "({}): leave it out or make them agree",
                                                                      fmt::join(given, ", "),
                                                                      fmt::join(own->begin(), own->begin() + dim, ", ")));
            } else if (own) {
                centre = *own;
            } else {
                throw profileDict.error("centre", "the exact solution has no centre of its own: give one");
            }
        }
        const std::size_t regionSize = radial ? 1 : static_cast<std::size_t>(dim);
        const Params errorsDict(sample.dict().sub("errors"), subParams(declared, "errors"), "sampleDict 'errors'", {});
        const Dictionary& errors = errorsDict.dict();
        auto fields = errorsDict.given("fields") ? errorsDict.words("fields") : exact->fields();
        auto lo = errorsDict.reals("min");
        auto hi = errorsDict.reals("max");
        const std::string weight = errorsDict.word("weight");
        if (lo.size() != hi.size() || (!lo.empty() && lo.size() != regionSize)) {
            throw errors.error("min", radial ? std::string("a radial profile takes min: [rmin], max: [rmax]")
                                             : fmt::format("min and max need {} entries each", dim));
        }
        sample.dict().requireAllRead();

        PvdSeries series(c.file("VTK"), c.name());
        if (series.entries().empty()) {
            throw InputError(series.path().string(), 0, "", "no output written yet: run sphSolve first");
        }
        const PvdSeries::Entry* chosen = &series.entries().back();
        if (!std::isnan(time)) {
            for (const auto& e : series.entries()) {
                if (std::abs(e.time - time) < std::abs(chosen->time - time)) chosen = &e;
            }
        }
        fs::path file = c.file("VTK/" + chosen->file); // the .pvd names it: confined like any case path
        VtpData data = readVtp(file, dim);
        const Particles& p = data.particles;
        // Velocity components about the centre are computed per particle, not read.
        auto derived = [&](const std::string& f) {
            return radial && (f == field::radialVelocity || f == field::azimuthalVelocity);
        };
        std::vector<const double*> values;
        for (const auto& f : fields) {
            if (derived(f)) {
                values.push_back(nullptr);
                fieldData(p, field::velocity, file); // checks the array is there
            } else {
                if (f == field::radialVelocity || f == field::azimuthalVelocity)
                    throw errors.error("fields", fmt::format("'{}' needs profile: {{type: radial}}", f));
                values.push_back(fieldData(p, f, file));
            }
        }
        const double* m = fieldData(p, field::mass, file);
        const double* rho = fieldData(p, field::density, file);

        fs::path outDir = c.outputDirectory("postProcessing/sample");
        fs::path profile = outDir / (fs::path(chosen->file).stem().string() + ".csv");
        std::string profileText; // written atomically once complete, like every output file
        auto out = std::back_inserter(profileText);
        const char* axes[3] = {"x", "y", "z"};
        for (int k = 0; k < dim; ++k) fmt::format_to(out, "{},", axes[k]);
        if (radial) fmt::format_to(out, "r,");
        for (const auto& f : fields) fmt::format_to(out, "{},{}Exact,", f, f);
        fmt::format_to(out, "weight\n");

        std::vector<double> sumErr(fields.size(), 0.0);
        double sumW = 0;
        std::size_t used = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            std::array<double, 3> x{0, 0, 0};
            bool inside = true;
            for (int k = 0; k < dim; ++k) {
                x[k] = p.component(field::position, k)[i];
                if (!radial && !lo.empty() && (x[k] < lo[k] || x[k] > hi[k])) inside = false;
            }
            RadialParts rp{};
            if (radial) {
                rp = radialParts(p, i, dim, centre);
                if (!lo.empty() && (rp.r < lo[0] || rp.r > hi[0])) inside = false;
            }
            if (!inside) continue;
            double w = weight == "volume" ? m[i] / rho[i] : 1.0;
            for (int k = 0; k < dim; ++k) fmt::format_to(out, "{:.10g},", x[k]);
            if (radial) fmt::format_to(out, "{:.10g},", rp.r);
            for (std::size_t f = 0; f < fields.size(); ++f) {
                double ex = exact->value(fields[f], x, data.time);
                double v = values[f] ? values[f][i] : fields[f] == field::radialVelocity ? rp.vr : rp.vphi;
                sumErr[f] += w * std::abs(v - ex);
                fmt::format_to(out, "{:.10g},{:.10g},", v, ex);
            }
            fmt::format_to(out, "{:.10g}\n", w);
            sumW += w;
            ++used;
        }
        io::writeFileAtomically(profile, profileText);
        if (used == 0) throw errors.error(lo.empty() ? "fields" : "min", "no particle lies in the measured region");

        // Appended to by rewriting it whole: a link there is replaced, never written through.
        fs::path summary = c.file("postProcessing/sample/errors.csv");
        std::string sumText = readText(summary);
        if (sumText.empty()) sumText = "file,time,particles,field,L1\n";
        auto sum = std::back_inserter(sumText);
        fmt::print("{} at t = {:.6g}: {} particles in the measured region ({} weights{})\n", chosen->file, data.time,
                   used, weight,
                   radial ? fmt::format(", r from ({:g}, {:g}, {:g})", centre[0], centre[1], centre[2]) : "");
        for (std::size_t f = 0; f < fields.size(); ++f) {
            double l1 = sumErr[f] / sumW;
            fmt::print("  L1({:<15}) = {:.6e}\n", fields[f], l1);
            fmt::format_to(sum, "{},{:.10g},{},{},{:.10e}\n", chosen->file, data.time, used, fields[f], l1);
        }
        io::writeFileAtomically(summary, sumText);
        fmt::print("Profile: {}\n", profile.string());
        return 0;
    });
}
