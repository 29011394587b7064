#pragma once
// Names of the particle fields that more than one library uses. Fields that are written to VTK
// carry the names ParaView users see (doc/architecture.md, "Output and restart").
namespace shizuku::field {
inline constexpr const char* position = "Position";
inline constexpr const char* velocity = "Velocity";
inline constexpr const char* acceleration = "Acceleration";
inline constexpr const char* mass = "Mass";
inline constexpr const char* density = "Density";
inline constexpr const char* pressure = "Pressure";
inline constexpr const char* internalEnergy = "InternalEnergy";
inline constexpr const char* energyRate = "InternalEnergyRate"; // du/dt
inline constexpr const char* smoothingLength = "SmoothingLength";
inline constexpr const char* soundSpeed = "SoundSpeed";
inline constexpr const char* signalVelocity = "SignalVelocity";   // max over neighbours
inline constexpr const char* gradHFactor = "GradHFactor";         // Springel & Hernquist f_i
inline constexpr const char* kernelSum = "KernelSum";             // Σ w_j W_ij of the h solve
inline constexpr const char* kernelSumDh = "KernelSumDh";         // ∂(KernelSum)/∂h at fixed positions
inline constexpr const char* volume = "Volume";
inline constexpr const char* volumeRate = "VolumeRate";
inline constexpr const char* pressureVolume = "Y";                // Y = p V
inline constexpr const char* pressureVolumeRate = "YRate";
inline constexpr const char* energyDensity = "q";                 // DISPH q = Σ U_j W_ij
inline constexpr const char* velocityDivergence = "VelocityDivergence";
inline constexpr const char* velocityCurl = "VelocityCurl";       // |∇×v|
inline constexpr const char* balsara = "BalsaraSwitch";
// Σ m_j W_ij(h_i), where a formulation whose own density is not a mass sum provides it for the
// artificial viscosity (formulations/common/MassDensity.hpp says why)
inline constexpr const char* massDensity = "MassDensity";
inline constexpr const char* viscosityAlpha = "ViscosityAlpha"; // time-dependent α_i
// Individual time steps (integrators/BlockTimeSteps.hpp)
inline constexpr const char* timeBin = "TimeBin";               // k: the step is Δt_max / 2^k
inline constexpr const char* timeStepActive = "TimeStepActive"; // 1 while the particle is evaluated
} // namespace shizuku::field
