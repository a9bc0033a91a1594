#include "engine/archive/entry_rules.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstring>
#include <regex>

namespace pdk::archive {

std::optional<std::string> entryPathProblem(std::string_view name, std::size_t maxLength) {
  if (name.empty()) return "has an empty name";
  if (name.size() > maxLength)
    return "is " + std::to_string(name.size()) + " bytes long, more than the limit of " +
           std::to_string(maxLength);
  for (unsigned char c : name)
    if (c < 0x20 || c == 0x7f) return std::string("contains a control character");
  if (name.find('\\') != std::string_view::npos)
    return std::string("contains a backslash (archive paths separate folders with '/')");
  if (name.size() >= 2 && std::isalpha(static_cast<unsigned char>(name[0])) && name[1] == ':')
    return "starts with the drive letter '" + std::string(name.substr(0, 2)) +
           "' (archive paths are relative)";
  if (name.front() == '/') return std::string("is an absolute path (archive paths are relative)");
  if (name.find(':') != std::string_view::npos)
    return std::string("contains ':' (a drive letter or a Windows stream name)");
  std::size_t start = 0;
  while (start <= name.size()) {
    const auto end = std::min(name.find('/', start), name.size());
    const auto part = name.substr(start, end - start);
    if (part == "..")
      return std::string("has a '..' component, which could escape the folder it is unpacked in");
    if (part.empty() || part == ".")
      return std::string("has an empty or '.' path component (the path is not normalised)");
    start = end + 1;
  }
  return std::nullopt;
}

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool startsWith(std::span<const std::uint8_t> head, std::initializer_list<std::uint8_t> magic) {
  return head.size() >= magic.size() && std::equal(magic.begin(), magic.end(), head.begin());
}

}  // namespace

std::optional<std::string> executableNameKind(std::string_view name) {
  const auto slash = name.rfind('/');
  const std::string file = lower(slash == std::string_view::npos ? name : name.substr(slash + 1));
  static const std::regex sharedObject(R"(.*\.so(\.[0-9]+)*)");
  if (std::regex_match(file, sharedObject)) return "a shared library";
  struct Kind {
    const char* extension;
    const char* kind;
  };
  static constexpr std::array kinds{
      Kind{".dll", "a Windows library"}, Kind{".exe", "a Windows program"},
      Kind{".com", "a Windows program"}, Kind{".msi", "a Windows installer"},
      Kind{".dylib", "a macOS library"}, Kind{".bundle", "a macOS plugin"},
      Kind{".py", "Python code"},        Kind{".pyc", "Python code"},
      Kind{".pyo", "Python code"},       Kind{".pyd", "a Python extension"},
      Kind{".sh", "a shell script"},     Kind{".bash", "a shell script"},
      Kind{".zsh", "a shell script"},    Kind{".bat", "a Windows script"},
      Kind{".cmd", "a Windows script"},  Kind{".ps1", "a PowerShell script"},
      Kind{".vbs", "a Windows script"},  Kind{".jar", "Java code"},
      Kind{".class", "Java code"},       Kind{".wasm", "WebAssembly code"},
      Kind{".js", "JavaScript code"},    Kind{".lua", "Lua code"}};
  for (const auto& k : kinds) {
    const std::string_view ext = k.extension;
    if (file.size() > ext.size() && file.ends_with(ext)) return std::string(k.kind);
  }
  return std::nullopt;
}

std::optional<std::string> executableContentKind(std::span<const std::uint8_t> head) {
  if (startsWith(head, {0x7f, 'E', 'L', 'F'})) return "an ELF executable or shared library";
  for (auto magic : {std::array<std::uint8_t, 4>{0xfe, 0xed, 0xfa, 0xce},
                     std::array<std::uint8_t, 4>{0xfe, 0xed, 0xfa, 0xcf},
                     std::array<std::uint8_t, 4>{0xce, 0xfa, 0xed, 0xfe},
                     std::array<std::uint8_t, 4>{0xcf, 0xfa, 0xed, 0xfe}})
    if (head.size() >= 4 && std::equal(magic.begin(), magic.end(), head.begin()))
      return "a Mach-O executable or library";
  if (startsWith(head, {0xca, 0xfe, 0xba, 0xbe})) return "a Mach-O universal binary or Java class";
  if (startsWith(head, {0x00, 'a', 's', 'm'})) return "WebAssembly code";
  if (startsWith(head, {'#', '!'})) return "a script (it starts with '#!')";
  if (startsWith(head, {'M', 'Z'}) && head.size() >= 0x40) {
    std::uint64_t offset = 0;
    for (int i = 3; i >= 0; --i) offset = (offset << 8) | head[0x3c + i];
    if (offset + 4 <= head.size() && std::memcmp(head.data() + offset, "PE\0\0", 4) == 0)
      return "a Windows (PE) executable or library";
  }
  return std::nullopt;
}

}  // namespace pdk::archive
