// The changes-only halo exchange of individual time steps (parallel/HaloChanges.hpp): after a
// build the receiver holds every value; an encode sends exactly the values whose bits changed
// since the last send, and decoding them leaves the receiver's copies equal to the sender's.
#include "parallel/HaloChanges.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>

namespace shizuku::test {
namespace {
using parallel::HaloChanges;

Particles withFields(std::size_t n) {
    Particles p(2);
    p.addScalar("a");
    p.addVector("v");
    p.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        p.scalar("a")[i] = 1.5 * static_cast<double>(i);
        for (int k = 0; k < 3; ++k) p.component("v", k)[i] = static_cast<double>(10 * k + i);
    }
    return p;
}

// The receiver's slots [0, slots.size()) hold the sender's slots `slots`.
void copyInto(const Particles& from, const std::vector<std::uint32_t>& slots, Particles& to) {
    for (std::size_t k = 0; k < slots.size(); ++k) {
        to.scalar("a")[k] = from.scalar("a")[slots[k]];
        for (int c = 0; c < 3; ++c) to.component("v", c)[k] = from.component("v", c)[slots[k]];
    }
}

bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

TEST(HaloChanges, SendsExactlyTheValuesWhoseBitsChangedAndTheReceiverEndsEqual) {
    Particles sender = withFields(10);
    const std::vector<std::vector<std::uint32_t>> sendTo = {{}, {1, 3, 5, 7}};
    const std::vector<std::string> names = {"a", "v"};
    Particles receiver = withFields(4);
    copyInto(sender, sendTo[1], receiver); // what a halo build leaves
    HaloChanges sent;
    sent.reset(sender, sendTo);
    // The message: one bit per slot sent (4 slots: one byte), then for each changed slot one byte
    // of bits over its 4 components (a, v.x, v.y, v.z) and the changed values.
    const std::size_t slotBits = 1, componentBits = 1;

    std::vector<char> message;
    sent.encode(sender, names, 1, sendTo[1], message);
    EXPECT_EQ(message.size(), slotBits) << "nothing changed: only the slots' bits";

    sender.scalar("a")[3] = -7.25;      // slot 3 is the receiver's 1
    sender.component("v", 1)[7] = 0.5;  // the receiver's 3
    sender.scalar("a")[1] = 1.5;        // written again, the same bits: not sent
    sender.scalar("a")[9] = 99;         // not sent to this receiver at all
    message.clear();
    sent.encode(sender, names, 1, sendTo[1], message);
    EXPECT_EQ(message.size(), slotBits + 2 * (componentBits + sizeof(double)));
    HaloChanges::decode(receiver, names, 0, sendTo[1].size(), message);
    for (std::size_t k = 0; k < sendTo[1].size(); ++k) {
        EXPECT_TRUE(sameBits(receiver.scalar("a")[k], sender.scalar("a")[sendTo[1][k]])) << k;
        for (int c = 0; c < 3; ++c) EXPECT_TRUE(sameBits(receiver.component("v", c)[k], sender.component("v", c)[sendTo[1][k]]));
    }

    // -0 differs from +0 in its bits: sent, so the copy is bitwise the owner's.
    for (const double zero : {0.0, -0.0}) {
        sender.scalar("a")[1] = zero;
        message.clear();
        sent.encode(sender, names, 1, sendTo[1], message);
        EXPECT_EQ(message.size(), slotBits + componentBits + sizeof(double)) << zero;
        HaloChanges::decode(receiver, names, 0, sendTo[1].size(), message);
    }
    EXPECT_TRUE(std::signbit(receiver.scalar("a")[0]));

    // Remembered after a whole send: the next encode sends nothing.
    sender.component("v", 0)[5] = 3;
    sent.remember(sender, {"v"}, sendTo);
    message.clear();
    sent.encode(sender, names, 1, sendTo[1], message);
    EXPECT_EQ(message.size(), slotBits);
}

} // namespace
} // namespace shizuku::test
