#pragma once
// Typed parameter descriptors: every plugin declares its parameters with one of these schemas,
// the engine validates values against it and the GUIs render forms from it.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pdk::params {

using Json = nlohmann::json;

/// The value type of a parameter, and the widget a form uses for it.
enum class Type { Bool, Int, Double, String, Enum, Path, Vec3, Pose, List, Group };

/// Stable name of a type as it appears in `pdk plugins --json`.
std::string_view toString(Type type);

/// One parameter. Build with the helpers below: `real("voxel_size").unit("mm").range(0.1, 50)`.
struct Descriptor {
  std::string key;
  Type type = Type::Double;
  std::string label;  ///< short human name; defaults to the key
  std::string doc;    ///< one or two sentences for tooltips
  std::string group;  ///< form section
  std::string unit;   ///< printed next to the value ("mm", "deg", "s", "%")
  Json defaultValue;  ///< null when the parameter has no default
  std::optional<double> min, max, step;
  std::vector<std::string> choices;    ///< Enum: allowed values
  std::vector<Descriptor> children;    ///< Group: its fields; List: one element descriptor
  std::optional<std::size_t> minItems, maxItems;  ///< List bounds
  bool required = false;
  bool advanced = false;

  Descriptor& withLabel(std::string v) { label = std::move(v); return *this; }
  Descriptor& withDoc(std::string v) { doc = std::move(v); return *this; }
  Descriptor& inGroup(std::string v) { group = std::move(v); return *this; }
  Descriptor& withUnit(std::string v) { unit = std::move(v); return *this; }
  Descriptor& defaults(Json v) { defaultValue = std::move(v); return *this; }
  Descriptor& range(double lo, double hi) { min = lo; max = hi; return *this; }
  Descriptor& atLeast(double lo) { min = lo; return *this; }
  Descriptor& stepBy(double v) { step = v; return *this; }
  Descriptor& items(std::size_t lo, std::size_t hi) { minItems = lo; maxItems = hi; return *this; }
  Descriptor& isRequired() { required = true; return *this; }
  Descriptor& isAdvanced() { advanced = true; return *this; }
};

/// A plugin's parameters, in form order.
using Schema = std::vector<Descriptor>;

Descriptor boolean(std::string key);
Descriptor integer(std::string key);
Descriptor real(std::string key);
Descriptor text(std::string key);
Descriptor choice(std::string key, std::vector<std::string> choices);
Descriptor path(std::string key);
Descriptor vec3(std::string key);
/// A pose value: {"position": [x, y, z] in m, "rpy": [r, p, y] in rad}.
Descriptor pose(std::string key);
Descriptor list(std::string key, Descriptor element);
Descriptor group(std::string key, std::vector<Descriptor> fields);

/// One validation problem: dotted path of the value and what is wrong with it.
struct Issue {
  std::string path;
  std::string message;
  /// "path: message", the form printed to users.
  std::string describe() const { return path + ": " + message; }
};

/// Checks `values` (a JSON object) against `schema` and returns every problem found, each with
/// its dotted path under `prefix` (e.g. "localization.voxel_size: 0 is below the minimum 0.1 mm").
/// Unknown keys are problems too: they are almost always typos.
std::vector<Issue> validate(const Schema& schema, const Json& values, const std::string& prefix = "");

/// `values` with every missing parameter that has a default filled in (recursively in groups).
Json withDefaults(const Schema& schema, const Json& values);

/// The schema as JSON, the format of `pdk plugins --json` that the wizard and Python read.
Json toJson(const Schema& schema);
Json toJson(const Descriptor& descriptor);

/// Joins issues into one message, one issue per line.
std::string describe(const std::vector<Issue>& issues);

}  // namespace pdk::params
