#include "StudyDict.hpp"

#include "StudyPaths.hpp"

#include "core/Threads.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>

namespace shizuku {

StudyDict readStudyDict(const Dictionary& d, const std::filesystem::path& studyDir) {
    StudyDict s;
    s.caseDir = d.get<std::string>("case");
    // With the study's directory: the base case must exist, and every `set:` file be inside it.
    const std::filesystem::path base = (studyDir / s.caseDir).lexically_normal();
    const bool checkPaths = !studyDir.empty();
    if (checkPaths && !std::filesystem::exists(base / "system/controlDict")) {
        throw d.error("case", fmt::format("'{}' is not a case directory", base.string()));
    }
    s.field = d.sub("error").get<std::string>("field");
    const long threads = d.get<long>("threads", 1);
    if (std::string why = threadCountProblem(threads); !why.empty()) throw d.error("threads", why);
    s.threads = static_cast<int>(threads);
    const long parallel = d.get<long>("parallel", std::max(1L, omp_get_num_procs() / threads));
    if (parallel < 1 || parallel > maxThreads) {
        throw d.error("parallel", fmt::format("{} runs at a time: must be at least 1 and at most {}", parallel, maxThreads));
    }
    s.parallel = static_cast<int>(parallel);
    std::size_t points = 1;
    for (const auto& a : d.list("axes")) {
        Axis axis{a.get<std::string>("name"), {}};
        for (const auto& v : a.list("values")) {
            AxisValue value{study::safeLabel(v), {}};
            Dictionary set = v.sub("set");
            for (const auto& key : set.keys()) {
                if (checkPaths) study::checkEditTarget(set, key, base);
                value.edits.push_back({key, set.get<std::string>(key)});
            }
            axis.values.push_back(value);
        }
        if (axis.values.empty()) throw a.error("values", "an axis needs at least one value");
        points *= axis.values.size();
        if (points > maxStudyPoints) {
            throw a.error("values", fmt::format("the sweep has more than {} points (the product of the axes' "
                                                "lengths): split it into several studies",
                                                maxStudyPoints));
        }
        s.axes.push_back(axis);
    }
    d.requireAllRead();
    return s;
}

} // namespace shizuku
