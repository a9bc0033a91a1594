#include "engine/archive/manifest.hpp"

#include "engine/archive/sha256.hpp"
#include "engine/core/json_io.hpp"

namespace pdk::archive {

using json_io::Json;
using json_io::Reader;

Result<Manifest> manifestFromJson(const Json& json) {
  Reader root(json, "");
  Manifest m;
  m.format = root.at("format").integer(0);
  if (auto status = root.status(); !status) return std::unexpected(status.error());
  if (m.format != kArchiveFormat)
    return fail(ErrorCode::FormatError, "format: archive format " + std::to_string(m.format) +
                                            " is not supported (this engine reads format " +
                                            std::to_string(kArchiveFormat) +
                                            "); open it with the PickingDK version that wrote it");
  m.creator = root.at("creator").string();

  for (auto r : root.optional("required_plugins").elements()) {
    RequiredPlugin plugin;
    auto serviceReader = r.at("service");
    const auto key = serviceReader.string();
    if (serviceReader.status()) {
      if (auto type = serviceTypeFromKey(key))
        plugin.service = *type;
      else
        serviceReader.error(type.error().message);
    }
    plugin.implementation = r.at("implementation").string();
    if (r.status() && plugin.implementation.empty())
      r.at("implementation").error("must not be empty");
    plugin.version = r.optional("version").string("*");
    m.requiredPlugins.push_back(plugin);
  }

  auto entries = root.at("entries");
  if (entries.json().is_object()) {
    for (const auto& [name, value] : entries.json().items()) {
      auto entry = entries.at(name);
      const auto hex = entry.string();
      if (entry.status() && !isSha256Hex(hex))
        entry.error("must be a SHA-256 digest of 64 lower-case hex characters");
      m.entries[name] = hex;
    }
  } else if (!entries.isNull()) {
    entries.error("must be an object mapping each entry path to its SHA-256");
  }

  if (auto status = root.status(); !status) return std::unexpected(status.error());
  return m;
}

Json toJson(const Manifest& m) {
  Json plugins = Json::array();
  for (const auto& p : m.requiredPlugins)
    plugins.push_back({{"service", std::string(toKey(p.service))},
                       {"implementation", p.implementation},
                       {"version", p.version}});
  Json entries = Json::object();
  for (const auto& [name, hex] : m.entries) entries[name] = hex;
  return Json{{"format", m.format},
              {"creator", m.creator},
              {"required_plugins", plugins},
              {"entries", entries}};
}

bool versionSatisfies(std::string_view required, std::string_view loaded) {
  return required.empty() || required == "*" || required == loaded;
}

}  // namespace pdk::archive
