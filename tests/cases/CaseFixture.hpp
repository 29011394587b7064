#pragma once
// Test helper: a private copy of a tutorial case in a temporary directory, with text edits
// applied to its dictionaries, initial particles generated, and the whole pipeline run
// in-process (the same code path as sphInit + sphSolve).
#include "core/FieldNames.hpp"
#include "eos/Materials.hpp"
#include "exact/ErrorNorms.hpp"
#include "exact/ExactSolution.hpp"
#include "init/ParticleGenerator.hpp"
#include "io/VtpWriter.hpp"
#include "simulation/Case.hpp"
#include "simulation/Simulation.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace shizuku::testing {

namespace fs = std::filesystem;

inline fs::path tutorial(const std::string& relative) { return fs::path(SHIZUKU_SOURCE_DIR) / "tutorials" / relative; }

class CaseCopy {
public:
    // Copies system/ and constant/ of `source` into a fresh temporary directory named `name`.
    CaseCopy(const fs::path& source, const std::string& name) {
        std::random_device rd;
        dir_ = fs::temp_directory_path() / ("shizuku-test-" + std::to_string(rd())) / name;
        fs::create_directories(dir_);
        for (const char* sub : {"system", "constant"}) {
            if (fs::exists(source / sub)) fs::copy(source / sub, dir_ / sub, fs::copy_options::recursive);
        }
    }
    ~CaseCopy() {
        std::error_code ec;
        fs::remove_all(dir_.parent_path(), ec);
    }
    const fs::path& dir() const { return dir_; }

    std::string read(const std::string& file) const {
        std::ifstream in(dir_ / file);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }
    void write(const std::string& file, const std::string& text) const {
        fs::create_directories((dir_ / file).parent_path());
        std::ofstream(dir_ / file) << text;
    }
    // Replaces every occurrence of `from` in `file`; fails the test if there is none.
    void replace(const std::string& file, const std::string& from, const std::string& to) const {
        std::string text = read(file);
        std::size_t pos = text.find(from);
        ASSERT_NE(pos, std::string::npos) << "'" << from << "' not found in " << file;
        while (pos != std::string::npos) {
            text.replace(pos, from.size(), to);
            pos = text.find(from, pos + to.size());
        }
        write(file, text);
    }
    // sphInit: particles from system/initDict into 0/particles.vtp.
    void initialise() const {
        Case c(dir_);
        Materials materials = Materials::fromDictionary(c.materials());
        Particles p = generateParticles(c.initDict(), c.dimension(), materials);
        fs::create_directories(dir_ / "0");
        writeVtp(dir_ / "0/particles.vtp", p, 0.0);
    }

private:
    fs::path dir_;
};

// Starts `solver -case dir` as a process of its own, its stdout and stderr in dir/log.sphSolve,
// for the tests that signal or kill a real run. Returns its pid, 0 if it could not be started.
inline pid_t spawnSolver(const fs::path& solver, const fs::path& dir) {
    const std::string log = (dir / "log.sphSolve").string();
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    std::vector<std::string> args = {solver.string(), "-case", dir.string()};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (posix_spawn(&pid, solver.c_str(), &actions, nullptr, argv.data(), environ) != 0) pid = 0;
    posix_spawn_file_actions_destroy(&actions);
    return pid;
}

// The message of the InputError that setting up `c` throws (sphInit first when `initialise`,
// then the Case and its Simulation), "" if none.
inline std::string inputErrorOf(const CaseCopy& c, bool initialise = true) {
    try {
        if (initialise) c.initialise();
        Case cs(c.dir());
        Simulation sim(cs);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// Every component of every field of `p` compared bit for bit with the same field of `q`, particle
// by particle in storage order (q may have more fields); "" when equal, else one line per field
// that differs, with its first differing particle.
inline std::string differingFields(const Particles& p, const Particles& q) {
    const std::size_t n = std::min(p.size(), q.size());
    std::string differing;
    for (const auto& name : p.fieldNames()) {
        if (!q.has(name)) {
            differing += "\n  " + name + " is missing";
            continue;
        }
        const Field& f = p.field(name);
        const Field& g = q.field(name);
        for (int k = 0; k < f.components(); ++k) {
            if (std::memcmp(f.data[k].data(), g.data[k].data(), n * sizeof(double)) == 0) continue;
            std::size_t i = 0;
            while (std::memcmp(&f.data[k][i], &g.data[k][i], sizeof(double)) == 0) ++i;
            differing += fmt::format("\n  {}[{}]: first at index {} (id {}): {:.17g} vs {:.17g}", name, k, i,
                                     p.ids()[i], f.data[k][i], g.data[k][i]);
        }
    }
    return differing;
}

// L1 errors (particle average) of a 1D run's density, velocity and pressure against an exact
// Riemann solution at time t, over the particles with xmin <= x <= xmax.
struct RiemannErrors {
    double density, velocity, pressure;
    std::size_t particles; // in the window
};

inline RiemannErrors riemannErrors(const Particles& p, const RiemannExact& exact, double t, double xmin,
                                   double xmax) {
    std::vector<double> x, rho, v, P, rhoEx, vEx, PEx;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double xi = p.component(field::position, 0)[i];
        if (xi < xmin || xi > xmax) continue;
        const GasState s = exact.state(xi, t);
        x.push_back(xi);
        rho.push_back(p.scalar(field::density)[i]);
        v.push_back(p.component(field::velocity, 0)[i]);
        P.push_back(p.scalar(field::pressure)[i]);
        rhoEx.push_back(s.rho);
        vEx.push_back(s.u);
        PEx.push_back(s.p);
    }
    const auto w = particleWeights(x.size());
    return {l1Error(x, rho, rhoEx, w), l1Error(x, v, vEx, w), l1Error(x, P, PEx, w), x.size()};
}

} // namespace shizuku::testing
