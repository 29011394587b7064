#include "physics/Effect.hpp"

namespace shizuku {

EffectRegistry& effectRegistry() {
    static EffectRegistry registry("effect");
    return registry;
}

} // namespace shizuku
