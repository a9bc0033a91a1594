#pragma once
// A localizer's account of one answer: per stage how many pose hypotheses were made, screened,
// refined and rejected, and why the best rejected one was rejected. The Localization interface
// returns only poses, so a localizer that explains itself logs the account through
// ServiceContext::log as one Debug line "<Plugin>: explanation: {json}" (next to a one-line
// summary at Info): a pipeline run keeps both in its event log, and `pdk localize` reads the JSON
// back into its answer. The JSON object holds at least "summary" (one sentence).

#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace pdk {

inline constexpr std::string_view kExplanationMarker = ": explanation: ";

/// The log line that carries `explanation` for `plugin`.
inline std::string explanationLine(std::string_view plugin, const nlohmann::json& explanation) {
  return std::string(plugin) + std::string(kExplanationMarker) + explanation.dump();
}

/// The explanation a log line carries; nullopt for any other line.
inline std::optional<nlohmann::json> parseExplanationLine(const std::string& line) {
  const auto at = line.find(kExplanationMarker);
  if (at == std::string::npos) return std::nullopt;
  auto json = nlohmann::json::parse(line.substr(at + kExplanationMarker.size()), nullptr, false);
  if (!json.is_object()) return std::nullopt;
  return json;
}

}  // namespace pdk
