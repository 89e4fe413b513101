// A counter-based pseudo-random function (splitmix64's finaliser): the same
// seed and index give the same value on every platform and standard library,
// and any bit's draw is computed without drawing the ones before it.
#pragma once

#include <cstdint>

namespace can {

inline uint64_t splitmix64(uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

inline uint64_t draw(uint64_t seed, uint64_t index, uint64_t stream) {
    return splitmix64(splitmix64(seed ^ splitmix64(stream)) + index);
}

} // namespace can
