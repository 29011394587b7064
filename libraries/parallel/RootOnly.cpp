#include "parallel/RootOnly.hpp"

#include "core/Error.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>

namespace shizuku::parallel {

namespace {
// The root's outcome as bytes: empty on success, else the kind, then length-prefixed strings.
enum class Kind : char { input = 'I', run = 'R', other = 'O' };

void putText(std::vector<char>& b, const std::string& s) {
    const std::uint64_t n = s.size();
    const char* c = reinterpret_cast<const char*>(&n);
    b.insert(b.end(), c, c + sizeof n);
    b.insert(b.end(), s.begin(), s.end());
}
std::string getText(const std::vector<char>& b, std::size_t& at) {
    std::uint64_t n = 0;
    std::memcpy(&n, b.data() + at, sizeof n);
    at += sizeof n;
    std::string s(b.data() + at, n);
    at += n;
    return s;
}

std::vector<char> encode(Kind kind, const std::string& message, const InputError* input = nullptr) {
    std::vector<char> b{static_cast<char>(kind)};
    if (input) {
        putText(b, input->file());
        putText(b, std::to_string(input->line()));
        putText(b, input->key());
        putText(b, input->reason());
    } else {
        putText(b, message);
    }
    return b;
}

[[noreturn]] void rethrow(const std::vector<char>& b) {
    std::size_t at = 1;
    switch (static_cast<Kind>(b[0])) {
    case Kind::input: {
        std::string file = getText(b, at);
        const int line = std::stoi(getText(b, at));
        std::string key = getText(b, at);
        throw InputError(std::move(file), line, std::move(key), getText(b, at));
    }
    case Kind::run: throw RunError(getText(b, at));
    default: throw std::runtime_error(getText(b, at));
    }
}
} // namespace

void onRootAlone(const Communicator& comm, const std::function<void()>& work, std::chrono::milliseconds rootEndsWithin) {
    if (!comm.distributed()) {
        work();
        return;
    }
    std::vector<char> outcome;
    if (comm.root()) {
        // The broadcast happens on every path out of the work, then the root's own error goes on.
        try {
            work();
        } catch (const InputError& e) {
            outcome = encode(Kind::input, {}, &e);
            comm.broadcast(outcome);
            throw;
        } catch (const RunError& e) {
            outcome = encode(Kind::run, e.what());
            comm.broadcast(outcome);
            throw;
        } catch (const std::exception& e) {
            outcome = encode(Kind::other, e.what());
            comm.broadcast(outcome);
            throw;
        } catch (...) {
            outcome = encode(Kind::other, "unknown error on the first process");
            comm.broadcast(outcome);
            throw;
        }
    }
    comm.broadcast(outcome);
    if (outcome.empty()) return;
    // The root reports and ends the run (MPI_Abort ends this process too, wherever it waits).
    std::this_thread::sleep_for(rootEndsWithin);
    rethrow(outcome);
}

} // namespace shizuku::parallel
