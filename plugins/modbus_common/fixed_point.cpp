#include "plugins/modbus_common/fixed_point.hpp"

#include <cmath>
#include <limits>

namespace pdk::plugins::modbus {

bool encodeFixed(std::span<const double> values, double countsPerUnit, WordOrder order,
                 std::vector<std::uint16_t>& registers) {
  registers.clear();
  for (const double v : values) {
    const double counts = std::round(v * countsPerUnit);
    if (!std::isfinite(counts) || counts > std::numeric_limits<std::int32_t>::max() ||
        counts < std::numeric_limits<std::int32_t>::min())
      return false;
    const auto bits = static_cast<std::uint32_t>(static_cast<std::int32_t>(counts));
    const auto high = static_cast<std::uint16_t>(bits >> 16);
    const auto low = static_cast<std::uint16_t>(bits & 0xFFFFu);
    registers.push_back(order == WordOrder::HighFirst ? high : low);
    registers.push_back(order == WordOrder::HighFirst ? low : high);
  }
  return true;
}

std::vector<double> decodeFixed(std::span<const std::uint16_t> registers, double countsPerUnit,
                                WordOrder order) {
  std::vector<double> values;
  for (std::size_t i = 0; i + 1 < registers.size(); i += 2) {
    const std::uint32_t high = order == WordOrder::HighFirst ? registers[i] : registers[i + 1];
    const std::uint32_t low = order == WordOrder::HighFirst ? registers[i + 1] : registers[i];
    const auto counts = static_cast<std::int32_t>((high << 16) | low);
    values.push_back(counts / countsPerUnit);
  }
  return values;
}

}  // namespace pdk::plugins::modbus
