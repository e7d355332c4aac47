// The documented caps on input files (docs/input_limits.md): every reader
// refuses what lies beyond them with an InputError that names the cap, so that
// no file, however written, makes a load run for minutes or take gigabytes.
#pragma once

#include <cstdint>

namespace eigenhand::io::limits {

// Any YAML file (pools, designs, specs): its size in bytes, read whole.
inline constexpr std::uint64_t kMaxYamlFileBytes = 256ull << 20;  // 256 MiB
// Maps and lists inside one another: the pool format needs 7 levels.
inline constexpr int kMaxNestingDepth = 64;
// Nodes that aliases (*a) add to a document, each alias counting every node
// of what it repeats (aliases inside it included).
inline constexpr std::uint64_t kMaxAliasNodes = 1000000;

// Pools (format eigenhand-pool/1).
inline constexpr std::uint64_t kMaxGraspsPerPool = 1000000;
inline constexpr std::uint64_t kMaxContactsPerGrasp = 1000;
// Friction coefficient mu: 0 (frictionless) to 10. The linearized cone's
// half-angle atan(mu) is 84.3 degrees at 10; a larger mu changes no verdict
// that 10 would not give, while rounding grows with it.
inline constexpr double kMaxFriction = 10.0;
// Positions (contact points in their link's frame, object origins in the
// base frame), each coordinate in metres: hands are decimetres across.
inline constexpr double kMaxPositionMetres = 10.0;
// Torsion e_z (metres): the soft contact's torsional moment per newton of
// normal force; a patch radius, millimetres in practice.
inline constexpr double kMaxTorsionMetres = 1.0;

}  // namespace eigenhand::io::limits
