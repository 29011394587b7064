#pragma once
// Run-time selection of exact solutions (family "exact"), so sphSample and sphStudy can measure
// errors of any case whose system/sampleDict names one.
#include "core/Registry.hpp"
#include "exact/ExactSolution.hpp"

namespace shizuku {

using ExactRegistry = Registry<ExactSolution>;
ExactRegistry& exactRegistry();

// The declared keys of system/sampleDict (`sphSolve -help sampleDict`), read by sphSample: the
// exact solution, the profile (cartesian or radial about a centre) and the error window.
ParamList sampleDictParams();

} // namespace shizuku
