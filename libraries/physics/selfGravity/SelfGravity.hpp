#pragma once
// The selfGravity effect: the Newtonian gravity of the particles on each other, by a Barnes–Hut
// octree (Octree.hpp, TreeWalk.hpp) with kernel-softened pairs (Softening.hpp). 3D, isolated
// boundaries only. README.md has the method, the parameters and the measured accuracy and cost.
#include "physics/Effect.hpp"
#include "physics/selfGravity/Octree.hpp"
#include "physics/selfGravity/Softening.hpp"

#include <optional>
#include <vector>

namespace shizuku::gravity {

struct SelfGravitySettings {
    double G = 1;        // gravitational constant, in the case's units
    double theta = 0.5;  // opening angle of the geometric criterion
    double epsilon = 0;  // > 0: fixed softening support for every particle; 0: H = γ h (the kernel's)
    bool hTerms = true;  // with H = γ h: the ∂φ/∂h terms that make the forces conservative
};

class SelfGravity final : public Effect {
public:
    SelfGravity(const SelfGravitySettings& s, Dictionary where);
    std::string type() const override { return "selfGravity"; }
    std::string describe() const override;
    // The A_i of the h terms (AdaptiveSoftening.hpp), a field that ghosts carry: the h terms of
    // a pair read both particles' A, and in a distributed run a neighbour may be another
    // process's particle.
    void declareFields(Particles& p) const override;
    std::vector<std::string> ghostFields() const override;
    void prepare(StepContext& ctx) override;
    // The tree's forces; in a distributed run (libraries/parallel) those of the other processes'
    // trees too (DistributedGravity.hpp).
    void addRates(StepContext& ctx) override;
    // ½ Σ m_i φ_i over the current positions (a tree walk of its own, at the same θ). Local: a
    // distributed run calls it on the root with every particle (Simulation::totals).
    double potentialEnergy(const Particles& p) const override;
    void restored(const StepContext& ctx) override { useKernel(ctx); }
    // Periodic domains are refused (an InputError at this entry), not warned about.
    std::string domainCaveat(const Domain& domain) const override;
    // The tree is built over every particle (all of them are drifted every step) and walked for
    // the active ones only.
    std::string individualTimeStepsLimitation() const override { return ""; }

    double selfGravityConstant() const override { return settings_.G; }
    const SelfGravitySettings& settings() const { return settings_; }

private:
    // The softening table for the case's kernel, and the support ratio γ (H = γ h).
    void useKernel(const StepContext& ctx);
    // Builds `tree` over the real particles of p with their softening supports (into `support`).
    void buildTree(const Particles& p, Octree& tree, std::vector<double>& support) const;

    SelfGravitySettings settings_;
    Dictionary where_;
    std::optional<SoftenedGravity> softening_;
    double supportRatio_ = 0;
    Octree tree_;
    std::vector<double> support_;
    bool usesHTerms() const { return settings_.epsilon == 0 && settings_.hTerms; }
};

} // namespace shizuku::gravity
