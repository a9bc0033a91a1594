#include "engine/archive/script_trust.hpp"

#include <algorithm>
#include <cctype>

namespace pdk::archive {

std::optional<std::string> scriptSha256(const Manifest& manifest) {
  const auto it = manifest.entries.find(std::string(kScriptEntry));
  if (it == manifest.entries.end()) return std::nullopt;
  return it->second;
}

Status checkScriptTrusted(const Manifest& manifest, std::string_view archive,
                          const std::optional<std::string>& trusted, std::string_view trustHow) {
  const std::string name(archive);
  const auto sha = scriptSha256(manifest);
  if (!sha) {
    if (!trusted) return {};
    return fail(ErrorCode::InvalidInput, name + " holds no pipeline script (" +
                                             std::string(kScriptEntry) +
                                             "), so there is nothing to trust: run it without "
                                             "trusting a script");
  }
  if (!trusted)
    return fail(ErrorCode::InvalidInput,
                name + " holds a pipeline script, " + std::string(kScriptEntry) + " (SHA-256 " +
                    *sha +
                    "). Code in an archive runs with your rights, so it runs only when you trust "
                    "it: read it first (pdk unpack " +
                    name + " FOLDER), then " + std::string(trustHow) + *sha);
  std::string given = *trusted;
  std::transform(given.begin(), given.end(), given.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (given != *sha)
    return fail(ErrorCode::InvalidParameter,
                name + ": its " + std::string(kScriptEntry) + " has SHA-256 " + *sha +
                    ", not the trusted " + *trusted +
                    ": the script changed since it was trusted, or the hash is mistyped. Read "
                    "it again and " +
                    std::string(trustHow) + *sha + " only if you trust this version");
  return {};
}

}  // namespace pdk::archive
