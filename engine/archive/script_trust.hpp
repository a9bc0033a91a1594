#pragma once
// An archive's pipeline script (pipeline.py): the one entry that is code. It runs only when the
// user trusts that very script, named by its SHA-256.

#include <optional>
#include <string>
#include <string_view>

#include "engine/archive/manifest.hpp"
#include "engine/core/error.hpp"

namespace pdk::archive {

/// The one code entry an archive may hold, at its root beside pipeline.json.
inline constexpr std::string_view kScriptEntry = "pipeline.py";

/// The SHA-256 (lower-case hex, as manifest.json lists it) of the archive's pipeline script, or
/// nothing when the archive holds none.
std::optional<std::string> scriptSha256(const Manifest& manifest);

/// Whether the archive's script may run: ok when `trusted` is the script's SHA-256 (upper or
/// lower case). Otherwise an error naming `archive`, pipeline.py, its SHA-256 and how to trust it
/// (`trustHow` + the hash, e.g. "pass --trust-script "): InvalidInput when nothing is trusted or
/// the archive holds no script, InvalidParameter when the hash differs (the script changed since
/// it was trusted, or the hash is mistyped).
Status checkScriptTrusted(const Manifest& manifest, std::string_view archive,
                          const std::optional<std::string>& trusted, std::string_view trustHow);

}  // namespace pdk::archive
