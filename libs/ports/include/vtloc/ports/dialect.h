#pragma once
// The YARP wire dialect: 3.x and 4.x number the float tags differently (and 4.x adds vocab64).
// A process talks one dialect, which must match the YARP installation it interoperates with.

#include <cstdint>

namespace vtloc::ports {

enum class Dialect : std::uint8_t { yarp3 = 3, yarp4 = 4 };

// Process-wide default: $VTLOC_YARP_DIALECT ("3" or "4", read once), else yarp3.
Dialect default_dialect();
void set_default_dialect(Dialect d);

// Bottle type tags (YARP os/Bottle.h); the float ones depend on the dialect.
namespace tag {
inline constexpr std::int32_t int8 = 32;
inline constexpr std::int32_t int16 = 64;
inline constexpr std::int32_t int32 = 1;
inline constexpr std::int32_t int64 = 17;
inline constexpr std::int32_t vocab32 = 9;
inline constexpr std::int32_t vocab64 = 18;  // 4.x only
inline constexpr std::int32_t string = 4;
inline constexpr std::int32_t blob = 12;
inline constexpr std::int32_t list = 256;
inline constexpr std::int32_t dict = 512;
inline constexpr std::int32_t float32_v3 = 128;
inline constexpr std::int32_t float64_v3 = 10;
inline constexpr std::int32_t float32_v4 = 10;
inline constexpr std::int32_t float64_v4 = 20;
constexpr std::int32_t float32(Dialect d) { return d == Dialect::yarp3 ? float32_v3 : float32_v4; }
constexpr std::int32_t float64(Dialect d) { return d == Dialect::yarp3 ? float64_v3 : float64_v4; }
}  // namespace tag

}  // namespace vtloc::ports
