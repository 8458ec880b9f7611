// SHA-256 (FIPS 180-4), self-contained: the kernels shipped with a program and those cached on
// disk are matched to a model by it, so a crafted URDF must not be able to collide with another
// robot's (a 64-bit non-cryptographic hash could be made to).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace safemotion::codegen {

/// The 32-byte digest of DATA.
std::array<std::uint8_t, 32> sha256(std::string_view data);

/// The digest of DATA as 64 lower-case hex digits.
std::string sha256_hex(std::string_view data);

}  // namespace safemotion::codegen
