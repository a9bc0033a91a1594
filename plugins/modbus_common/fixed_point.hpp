#pragma once
// Joint values as 32-bit fixed point in pairs of 16-bit Modbus registers.

#include <cstdint>
#include <span>
#include <vector>

namespace pdk::plugins::modbus {

/// Which register of a pair holds the high 16 bits. PLCs differ: Beckhoff TwinCAT lays a DINT
/// out low word first, many others high word first.
enum class WordOrder { HighFirst, LowFirst };

/// Each value times `countsPerUnit`, rounded, as a signed 32-bit number in two registers.
/// False when a value does not fit in 32 bits.
bool encodeFixed(std::span<const double> values, double countsPerUnit, WordOrder order,
                 std::vector<std::uint16_t>& registers);
/// The inverse of encodeFixed for `registers.size() / 2` values.
std::vector<double> decodeFixed(std::span<const std::uint16_t> registers, double countsPerUnit,
                                WordOrder order);

}  // namespace pdk::plugins::modbus
