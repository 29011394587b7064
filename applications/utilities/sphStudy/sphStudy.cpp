// sphStudy: runs one case as a sweep and writes error against wall time per choice.
// system/studyDict of the study directory:
//
//   case: ../../shockTube/sod          # base case (relative to the study directory)
//   error: {field: Density}            # which L1 of sphSample's errors.csv is the error
//   parallel: 2                        # runs at a time (default: cores / threads)
//   threads: 1                         # OpenMP threads per run
//   axes:                              # the sweep is the product of all axes
//     - name: resolution
//       values:
//         - {label: "450", set: {"system/initDict:regions[0].particleMass": 2.2222222222222222e-3, ...}}
//     - name: kernel
//       values:
//         - {label: cubicSpline, set: {"system/sphSchemes:kernel.type": cubicSpline}}
//
// Each point runs in runs/<label>_<label>/ (sphInit, sphSolve, sphSample, each started with
// posix_spawn and an argument vector, no shell); a point whose result.csv exists is not run
// again, so an interrupted sweep resumes where it stopped. Labels are safe names (StudyPaths.hpp)
// and every `set:` edit changes a file of the point's own copy; the base case named by `case:`
// is only read (its system/ and constant/ copied, links copied as links).
// Writes study.csv and study.md (one row per point) in the study directory.
// `sphStudy -help studyDict` prints the dictionary's declared keys (studyDictParams(), StudyDict.cpp).
#include "../../common/ApplicationMain.hpp"
#include "../../common/CaseEdit.hpp"
#include "../../common/DictionaryHelp.hpp"
#include "PointProcess.hpp"
#include "StudyDict.hpp"
#include "StudyPaths.hpp"
#include "core/Dictionary.hpp"
#include "io/AtomicFile.hpp"
#include "io/CaseLock.hpp"
#include "io/CasePaths.hpp"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <iterator>
#include <mutex>
#include <regex>
#include <sstream>
#include <thread>

using namespace shizuku;
namespace fs = std::filesystem;

namespace {

struct Point {
    std::vector<const AxisValue*> choice;
    std::string name() const {
        std::string n;
        for (const auto* v : choice) n += (n.empty() ? "" : "_") + v->label;
        return n;
    }
};
struct Result {
    double error = 0, wall = 0, particleStepsPerSecond = 0, peakMB = 0;
    long steps = 0, particles = 0;
    bool ok = false;
    std::string message;
};

// Text built with print(), written atomically once complete (io/AtomicFile.hpp).
struct Table {
    std::string text;
    template <class... Args> void print(fmt::format_string<Args...> format, Args&&... args) {
        fmt::format_to(std::back_inserter(text), format, std::forward<Args>(args)...);
    }
};

// A file of the study, not read through a link out of it; refused with the reason.
fs::path insideStudy(const fs::path& study, const std::string& relative) {
    try {
        return io::confined(study, relative, "study");
    } catch (const io::OutsideRoot& e) {
        throw InputError((study / relative).string(), 0, "", e.what());
    }
}

// A study's output directory (runs/), made without following links; refused with the reason.
fs::path outputDirectory(const fs::path& study, const char* name) {
    try {
        return io::outputDirectory(study, name);
    } catch (const io::OutsideRoot& e) {
        throw InputError((study / name).string(), 0, "", e.what());
    }
}

std::string readFile(const fs::path& f) {
    std::ifstream in(f);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

Result runPoint(const fs::path& base, const fs::path& dir, const Point& pt, const std::string& field,
                const fs::path& bin, int threads) {
    Result r;
    study::preparePointCopy(base, dir);
    for (const auto* v : pt.choice) {
        for (const auto& [address, value] : v->edits) applyCaseEdit(dir, address, value);
    }
    auto step = [&](const char* app, const char* log) {
        study::ProcessResult p = study::runProcess({(bin / app).string(), "-case", "."}, dir, dir / log, threads);
        if (p.status != 0) {
            r.message = fmt::format("{} failed (exit {}), see {}", app, p.status, (dir / log).string());
        }
        return p;
    };
    if (step("sphInit", "log.sphInit").status != 0) return r;
    study::ProcessResult solve = step("sphSolve", "log.sphSolve");
    if (solve.status != 0) return r;
    if (step("sphSample", "log.sphSample").status != 0) return r;
    std::string log = readFile(dir / "log.sphSolve");
    std::smatch m;
    if (std::regex_search(log, m, std::regex(R"(after (\d+) steps)"))) r.steps = std::stol(m[1]);
    if (std::regex_search(log, m, std::regex(R"(Work: (\d+) particles)"))) r.particles = std::stol(m[1]);
    std::string errors = readFile(dir / "postProcessing/sample/errors.csv");
    std::regex row(fmt::format(R"(,{},([0-9.eE+-]+)\s*$)", field));
    std::istringstream lines(errors);
    for (std::string line; std::getline(lines, line);) {
        if (std::regex_search(line, m, row)) r.error = std::stod(m[1]);
    }
    r.wall = solve.wall;
    r.peakMB = solve.maxRssMB;
    // Particle-updates (individual time steps update only the active particles per step).
    double updates = static_cast<double>(r.particles) * r.steps;
    if (std::regex_search(log, m, std::regex(R"((\d+) particle-updates)"))) updates = std::stod(m[1]);
    r.particleStepsPerSecond = r.wall > 0 ? updates / r.wall : 0;
    r.ok = r.error > 0;
    if (!r.ok) r.message = fmt::format("no L1 of '{}' in errors.csv", field);
    return r;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"sphStudy: accuracy against cost over a sweep of one case", "sphStudy"};
    useOpenFoamStyleHelp(app, {{"help-dict", "help"}});
    std::string studyDir = ".";
    bool restartAll = false;
    std::string helpDict;
    app.add_option("-c,--case", studyDir, "study directory (holding system/studyDict)")->option_text("DIR");
    app.add_option("study_dir", studyDir, "study directory");
    app.add_flag("--rerun", restartAll, "run every point again instead of resuming");
    app.add_option("--help-dict", helpDict, "the declared keys of a dictionary: studyDict")->option_text("DICTIONARY");
    auto args = openFoamStyleArgs(argc, argv, {"case", "rerun"});
    helpWithArgumentsTo(args, "--help-dict");
    if (auto code = parseArguments(app, args)) return *code;
    if (app.count("--help-dict")) {
        const std::vector<DeclaredDictionary> dicts = {
            {"studyDict", "system/studyDict", "a sweep of one case: error against wall time per point",
             studyDictParams()}};
        if (printDictionaryHelp(dicts, helpDict)) return exitCode::ok;
        fmt::print(stderr, "unknown dictionary '{}'{}. Dictionaries: {}\n", helpDict,
                   didYouMean(helpDict, dictionaryNames(dicts)), joinNames(dictionaryNames(dicts)));
        return exitCode::badInput;
    }
    return runReportingErrors([&] {
        fs::path dir = fs::absolute(studyDir);
        Dictionary d = Dictionary::fromFile(insideStudy(dir, "system/studyDict"));
        io::CaseLock lock(dir, "sphStudy"); // one sweep at a time per study (its points lock their own)
        const StudyDict study = readStudyDict(d, dir);
        const fs::path base = (dir / study.caseDir).lexically_normal();
        const std::string& field = study.field;
        const int threads = study.threads, parallel = study.parallel;
        const std::vector<Axis>& axes = study.axes;
        std::vector<Point> points{{}};
        for (const auto& axis : axes) {
            std::vector<Point> next;
            for (const auto& p : points) {
                for (const auto& v : axis.values) {
                    Point q = p;
                    q.choice.push_back(&v);
                    next.push_back(q);
                }
            }
            points = next;
        }
        fs::path bin = fs::canonical("/proc/self/exe").parent_path();
        const fs::path runs = outputDirectory(dir, "runs");
        std::vector<Result> results(points.size());
        std::atomic<std::size_t> next{0}, done{0};
        std::mutex printMutex;
        auto worker = [&] {
            for (std::size_t i; (i = next++) < points.size();) {
                fs::path runDir = study::pointDirectory(runs, points[i].name());
                fs::path saved = runDir / "result.csv";
                // Only a regular file counts (a link planted there is not read; the point runs again).
                if (!restartAll && fs::is_regular_file(fs::symlink_status(saved))) {
                    std::istringstream in(readFile(saved));
                    Result& r = results[i];
                    in >> r.error >> r.wall >> r.steps >> r.particles >> r.particleStepsPerSecond >> r.peakMB;
                    r.ok = true;
                } else {
                    try {
                        results[i] = runPoint(base, runDir, points[i], field, bin, threads);
                    } catch (const std::exception& e) {
                        results[i].message = e.what(); // a bad edit address fails this point, not the sweep
                    }
                    if (results[i].ok) {
                        const Result& r = results[i];
                        io::writeFileAtomically(saved, fmt::format("{:.10e} {:.6f} {} {} {:.6e} {:.3f}\n", r.error, r.wall,
                                                            r.steps, r.particles, r.particleStepsPerSecond, r.peakMB));
                    }
                }
                std::lock_guard<std::mutex> lock(printMutex);
                const Result& r = results[i];
                fmt::print("[{}/{}] {:<32} {}\n", ++done, points.size(), points[i].name(),
                           r.ok ? fmt::format("L1({}) = {:.4e}  wall {:.2f} s  {} steps", field, r.error, r.wall, r.steps)
                                : "FAILED: " + r.message);
                std::fflush(stdout);
            }
        };
        std::vector<std::thread> pool;
        for (int t = 0; t < std::max(1, parallel); ++t) pool.emplace_back(worker);
        for (auto& t : pool) t.join();

        Table csv, md;
        std::string header;
        for (const auto& a : axes) header += a.name + ",";
        csv.print("{}error,wall_s,steps,particles,particle_steps_per_s,peak_MB\n", header);
        md.print("|");
        for (const auto& a : axes) md.print(" {} |", a.name);
        md.print(" L1 {} | wall s | steps | particles | particle-steps/s | peak MB |\n|", field);
        for (std::size_t k = 0; k < axes.size() + 6; ++k) md.print("---|");
        md.print("\n");
        int failed = 0;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const Result& r = results[i];
            if (!r.ok) {
                ++failed;
                continue;
            }
            for (const auto* v : points[i].choice) csv.print("{},", v->label);
            csv.print("{:.10e},{:.6f},{},{},{:.6e},{:.3f}\n", r.error, r.wall, r.steps, r.particles,
                      r.particleStepsPerSecond, r.peakMB);
            md.print("|");
            for (const auto* v : points[i].choice) md.print(" {} |", v->label);
            md.print(" {:.3e} | {:.2f} | {} | {} | {:.3g} | {:.0f} |\n", r.error, r.wall, r.steps, r.particles,
                     r.particleStepsPerSecond, r.peakMB);
        }
        io::writeFileAtomically(dir / "study.csv", csv.text);
        io::writeFileAtomically(dir / "study.md", md.text);
        fmt::print("Wrote {} and {}{}\n", (dir / "study.csv").string(), (dir / "study.md").string(),
                   failed ? fmt::format(" ({} points failed)", failed) : "");
        return failed ? 3 : 0;
    });
}
