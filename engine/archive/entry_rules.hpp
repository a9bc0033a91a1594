#pragma once
// What a pipeline archive may hold: safe relative entry paths and data, never executable code.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace pdk::archive {

/// Why `name` cannot be the path of an archive entry, or nothing when it can. A good path is
/// relative and '/'-separated, at most `maxLength` bytes, with no '..', '.' or empty component,
/// no backslash, drive letter, ':' or control character.
std::optional<std::string> entryPathProblem(std::string_view name, std::size_t maxLength = 255);

/// What kind of executable code a file name announces ("a shared library", "Python code", ...),
/// or nothing for a data file name.
std::optional<std::string> executableNameKind(std::string_view name);

/// What kind of executable code the first bytes of a file are (ELF, PE, Mach-O, WebAssembly,
/// a '#!' script), or nothing for data. `head` should hold the first 4 KiB when there are that
/// many.
std::optional<std::string> executableContentKind(std::span<const std::uint8_t> head);

/// Bytes of content executableContentKind() looks at.
inline constexpr std::size_t kExecutableHeadSize = 4096;

}  // namespace pdk::archive
