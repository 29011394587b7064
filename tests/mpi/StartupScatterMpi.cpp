// The start-up of a distributed run (parallel/ScatterShares.hpp, parallel/RootOnly.hpp), under
// mpirun on 1, 2 and 3 processes:
//   - scatterShares: the root holds every particle, the others none; afterwards every process
//     holds exactly its contiguous share of the serial order (ids, materials, a scalar and a
//     vector field, each value the root's), its arrays' memory is the share's and no more (the
//     root's released too), for a count the process count does not divide, fewer particles than
//     processes, and messages cut into pieces smaller than one value (every piece boundary);
//   - onRootAlone: the work runs on the root only; an InputError it throws reaches every
//     process as an InputError with the same file, key and text, another error as that text,
//     and success as nothing (here the root goes on after its error, so the others do not wait
//     for it to end the run: rootEndsWithin 0).
// The root prints "startup scatter ok" when every check passed on every process.
#include "core/Error.hpp"
#include "MpiCheck.hpp"
#include "parallel/RootOnly.hpp"
#include "parallel/ScatterShares.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

using namespace shizuku;
using namespace shizuku::parallel;

namespace {

using shizuku::test::Check;

// Particle i of the serial order, as the root "read" it.
double massOf(std::size_t i) { return 0.5 + 0.25 * static_cast<double>(i); }
double velocityOf(std::size_t i, int k) { return static_cast<double>(i) * (k + 1) - 7.0; }

Particles declared() {
    Particles p(2);
    p.addScalar("Mass");
    p.addVector("Velocity");
    return p;
}

void scatter(const Communicator& comm, std::size_t n, std::size_t chunkBytes, Check& check) {
    Particles p = declared();
    if (comm.root()) {
        p.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            p.ids()[i] = static_cast<std::int64_t>(1000 + i);
            p.materials()[i] = static_cast<std::int32_t>(i % 3);
            p.scalar("Mass")[i] = massOf(i);
            for (int k = 0; k < 3; ++k) p.component("Velocity", k)[i] = velocityOf(i, k);
        }
    }
    const Share s = scatterShares(comm, p, chunkBytes);
    const Share expected = shareOf(n, comm.rank(), comm.size());
    const std::string what = "n = " + std::to_string(n) + ", pieces of " + std::to_string(chunkBytes) + " bytes: ";
    check.expect(s.first == expected.first && s.count == expected.count, what + "the share returned");
    check.expect(p.size() == expected.count, what + "the particles held");
    check.expect(p.bytes() == expected.count * p.bytesPerParticle(), what + "the memory held is more than the share's");
    for (std::size_t j = 0; j < p.size(); ++j) {
        const std::size_t i = expected.first + j;
        bool same = p.ids()[j] == static_cast<std::int64_t>(1000 + i) && p.materials()[j] == static_cast<std::int32_t>(i % 3) &&
                    p.scalar("Mass")[j] == massOf(i);
        for (int k = 0; k < 3; ++k) same = same && p.component("Velocity", k)[j] == velocityOf(i, k);
        if (!same) {
            check.expect(false, what + "particle " + std::to_string(i) + " differs from the root's");
            break;
        }
    }
    // The shares cover the serial order once, in rank order.
    check.expect(comm.sum(std::uint64_t{p.size()}) == n, what + "the shares do not add up to n");
}

template <class Error> std::string caughtOnEveryProcess(const Communicator& comm, const std::function<void()>& fail,
                                                      Check& check, const std::string& what) {
    try {
        onRootAlone(comm, fail, std::chrono::milliseconds(0));
    } catch (const Error& e) {
        return e.what();
    } catch (const std::exception& e) {
        check.expect(false, what + ": another kind of error: " + e.what());
        return {};
    }
    check.expect(false, what + ": no error");
    return {};
}

void rootErrors(const Communicator& comm, Check& check) {
    int ran = 0;
    onRootAlone(comm, [&] { ++ran; });
    check.expect(comm.sum(std::uint64_t(ran)) == 1 && ran == (comm.root() ? 1 : 0), "the work ran on the root alone");

    const InputError input("case/checkpoint/latest.chk", 0, "", "checksum mismatch (stored 1, computed 2)");
    const std::string got = caughtOnEveryProcess<InputError>(
        comm, [&] { throw input; }, check, "an input error on the root");
    check.expect(got == input.what(), "the input error's text: '" + got + "'");
    int lines = 0;
    try {
        onRootAlone(comm, [] { throw InputError("case/0/particles.vtp", 12, "Material", "particle 3 has material 9"); },
                    std::chrono::milliseconds(0));
    } catch (const InputError& e) {
        lines = e.line();
        check.expect(e.file() == "case/0/particles.vtp" && e.key() == "Material", "the input error's file and key");
    }
    check.expect(lines == 12, "the input error's line");
    const std::string other = caughtOnEveryProcess<std::runtime_error>(
        comm, [] { throw std::runtime_error("cannot read the checkpoint"); }, check, "another error on the root");
    check.expect(other == "cannot read the checkpoint", "another error's text: '" + other + "'");
    bool input2 = false;
    try {
        onRootAlone(comm, [] { throw std::runtime_error("not an input error"); }, std::chrono::milliseconds(0));
    } catch (const InputError&) {
        input2 = true;
    } catch (const std::runtime_error&) {
    }
    check.expect(!input2, "another error became an input error");
}

} // namespace

int main(int argc, char** argv) {
    MpiSession mpi(argc, argv);
    const Communicator& comm = Communicator::world();
    Check check;
    for (std::size_t n : {1001, 2, 0}) {
        for (std::size_t chunk : {scatterChunkBytes, std::size_t{24}, std::size_t{5}}) scatter(comm, n, chunk, check);
    }
    rootErrors(comm, check);
    const bool everywhere = !comm.any(!check.ok);
    if (comm.root()) std::printf(everywhere ? "startup scatter ok on %d processes\n" : "FAIL on %d processes\n", comm.size());
    return everywhere ? 0 : 1;
}
