#include "StudyDict.hpp"

#include "StudyPaths.hpp"

#include "core/Threads.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>

namespace shizuku {

ParamList studyDictParams() {
    const ParamList value = {
        ParamSpec::requiredWord("label", "the point's name in its directory runs/<label>_...: letters, digits, . _ + -"),
        ParamSpec::dict("set", {}, "edits of the point's copy of the case: \"FILE:key.path\": value, e.g. "
                                   "\"system/sphSchemes:kernel.type\": wendlandC2")
            .require(),
    };
    const ParamList axis = {
        ParamSpec::requiredWord("name", "the axis' name (a column of study.csv)"),
        ParamSpec::dicts("values", value, "the axis' choices, at least one").require(),
    };
    return {
        ParamSpec::requiredWord("case", "the base case, relative to the study directory (only read)"),
        ParamSpec::dict("error", {ParamSpec::requiredWord("field", "whose L1 of sphSample's errors.csv is the error")},
                        "the error measured at each point")
            .require(),
        ParamSpec::integer("threads", 1, "OpenMP threads per run").atLeast(1).atMost(maxThreads),
        ParamSpec::integer("parallel", 1, "runs at a time").atLeast(1).atMost(maxThreads).absentMeans("cores / threads"),
        ParamSpec::dicts("axes", axis, fmt::format("the sweep: the product of the axes, at most {} points", maxStudyPoints)),
    };
}

StudyDict readStudyDict(const Dictionary& d, const std::filesystem::path& studyDir) {
    // The declaration refuses unknown keys (did-you-mean, the valid ones) and names missing ones;
    // threads, parallel, labels and `set:` targets are checked below with their own messages.
    const ParamList specs = studyDictParams();
    const Params declared(d, specs, "system/studyDict", {});
    StudyDict s;
    s.caseDir = declared.word("case");
    // With the study's directory: the base case must exist, and every `set:` file be inside it.
    const std::filesystem::path base = (studyDir / s.caseDir).lexically_normal();
    const bool checkPaths = !studyDir.empty();
    if (checkPaths && !std::filesystem::exists(base / "system/controlDict")) {
        throw d.error("case", fmt::format("'{}' is not a case directory", base.string()));
    }
    s.field = declared.sub("error").word("field");
    const long threads = d.get<long>("threads", 1);
    if (std::string why = threadCountProblem(threads); !why.empty()) throw d.error("threads", why);
    s.threads = static_cast<int>(threads);
    const long parallel = d.get<long>("parallel", std::max(1L, omp_get_num_procs() / threads));
    if (parallel < 1 || parallel > maxThreads) {
        throw d.error("parallel", fmt::format("{} runs at a time: must be at least 1 and at most {}", parallel, maxThreads));
    }
    s.parallel = static_cast<int>(parallel);
    std::size_t points = 1;
    const ParamList& axisSpecs = subParams(specs, "axes");
    for (const auto& a : d.list("axes")) {
        const Params axisDict(a, axisSpecs, "an axis of system/studyDict", {});
        Axis axis{axisDict.word("name"), {}};
        for (const auto& v : a.list("values")) {
            const Params valueDict(v, subParams(axisSpecs, "values"), "a value of an axis", {});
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
