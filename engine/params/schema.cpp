#include "engine/params/schema.hpp"

#include <cmath>
#include <sstream>

namespace pdk::params {
namespace {

Descriptor make(std::string key, Type type) {
  Descriptor d;
  d.label = key;
  d.key = std::move(key);
  d.type = type;
  return d;
}

std::string join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string withUnit(double v, const std::string& unit) {
  return unit.empty() ? number(v) : number(v) + " " + unit;
}

std::string jsonTypeName(const Json& v) { return v.type_name(); }

void checkNumber(const Descriptor& d, const Json& v, const std::string& path,
                 std::vector<Issue>& out) {
  const double x = v.get<double>();
  if (!std::isfinite(x)) {
    out.push_back({path, "must be a finite number"});
    return;
  }
  if (d.min && x < *d.min)
    out.push_back({path, number(x) + " is below the minimum " + withUnit(*d.min, d.unit)});
  if (d.max && x > *d.max)
    out.push_back({path, number(x) + " is above the maximum " + withUnit(*d.max, d.unit)});
}

bool isNumberArray(const Json& v, std::size_t n) {
  if (!v.is_array() || v.size() != n) return false;
  for (const auto& e : v)
    if (!e.is_number() || !std::isfinite(e.get<double>())) return false;
  return true;
}

void checkValue(const Descriptor& d, const Json& v, const std::string& path,
                std::vector<Issue>& out);

void checkObject(const Schema& schema, const Json& values, const std::string& prefix,
                 std::vector<Issue>& out) {
  if (!values.is_object()) {
    out.push_back({prefix.empty() ? "(parameters)" : prefix,
                   "must be an object of parameters, got " + jsonTypeName(values)});
    return;
  }
  for (const auto& d : schema) {
    const auto it = values.find(d.key);
    const std::string path = join(prefix, d.key);
    if (it == values.end() || it->is_null()) {
      if (d.required && d.defaultValue.is_null()) out.push_back({path, "is required but missing"});
      continue;
    }
    checkValue(d, *it, path, out);
  }
  for (const auto& [key, value] : values.items()) {
    bool known = false;
    for (const auto& d : schema) known = known || d.key == key;
    if (!known) out.push_back({join(prefix, key), "is not a known parameter"});
  }
}

void checkValue(const Descriptor& d, const Json& v, const std::string& path,
                std::vector<Issue>& out) {
  switch (d.type) {
    case Type::Bool:
      if (!v.is_boolean()) out.push_back({path, "must be true or false, got " + jsonTypeName(v)});
      return;
    case Type::Int:
      if (!v.is_number_integer()) {
        out.push_back({path, "must be an integer, got " + v.dump()});
        return;
      }
      checkNumber(d, v, path, out);
      return;
    case Type::Double:
      if (!v.is_number()) {
        out.push_back({path, "must be a number, got " + jsonTypeName(v)});
        return;
      }
      checkNumber(d, v, path, out);
      return;
    case Type::String:
    case Type::Path:
      if (!v.is_string()) {
        out.push_back({path, "must be a string, got " + jsonTypeName(v)});
      } else if (d.required && v.get<std::string>().empty()) {
        out.push_back({path, "must not be empty"});
      }
      return;
    case Type::Enum: {
      if (!v.is_string()) {
        out.push_back({path, "must be one of the listed choices, got " + jsonTypeName(v)});
        return;
      }
      const auto s = v.get<std::string>();
      for (const auto& c : d.choices)
        if (c == s) return;
      std::string all;
      for (const auto& c : d.choices) all += (all.empty() ? "" : ", ") + c;
      out.push_back({path, "'" + s + "' is not one of: " + all});
      return;
    }
    case Type::Vec3:
      if (!isNumberArray(v, 3)) {
        out.push_back({path, "must be an array of 3 finite numbers"});
        return;
      }
      for (std::size_t i = 0; i < 3; ++i)
        checkNumber(d, v[i], path + "[" + std::to_string(i) + "]", out);
      return;
    case Type::Pose:
      if (!v.is_object()) {
        out.push_back({path, "must be an object {\"position\": [x, y, z], \"rpy\": [r, p, y]}"});
        return;
      }
      if (!isNumberArray(v.value("position", Json()), 3))
        out.push_back({path + ".position", "must be an array of 3 finite numbers (metres)"});
      if (!isNumberArray(v.value("rpy", Json()), 3))
        out.push_back({path + ".rpy", "must be an array of 3 finite numbers (radians)"});
      for (const auto& [key, value] : v.items())
        if (key != "position" && key != "rpy")
          out.push_back({path + "." + key, "is not a known field of a pose"});
      return;
    case Type::List: {
      if (!v.is_array()) {
        out.push_back({path, "must be a list, got " + jsonTypeName(v)});
        return;
      }
      if (d.minItems && v.size() < *d.minItems)
        out.push_back({path, "has " + std::to_string(v.size()) + " items, needs at least " +
                                 std::to_string(*d.minItems)});
      if (d.maxItems && v.size() > *d.maxItems)
        out.push_back({path, "has " + std::to_string(v.size()) + " items, allows at most " +
                                 std::to_string(*d.maxItems)});
      if (d.children.empty()) return;
      for (std::size_t i = 0; i < v.size(); ++i)
        checkValue(d.children.front(), v[i], path + "[" + std::to_string(i) + "]", out);
      return;
    }
    case Type::Group:
      checkObject(d.children, v, path, out);
      return;
  }
}

}  // namespace

std::string_view toString(Type type) {
  switch (type) {
    case Type::Bool: return "bool";
    case Type::Int: return "int";
    case Type::Double: return "double";
    case Type::String: return "string";
    case Type::Enum: return "enum";
    case Type::Path: return "path";
    case Type::Vec3: return "vec3";
    case Type::Pose: return "pose";
    case Type::List: return "list";
    case Type::Group: return "group";
  }
  return "string";
}

Descriptor boolean(std::string key) { return make(std::move(key), Type::Bool); }
Descriptor integer(std::string key) { return make(std::move(key), Type::Int); }
Descriptor real(std::string key) { return make(std::move(key), Type::Double); }
Descriptor text(std::string key) { return make(std::move(key), Type::String); }
Descriptor path(std::string key) { return make(std::move(key), Type::Path); }
Descriptor vec3(std::string key) { return make(std::move(key), Type::Vec3); }
Descriptor pose(std::string key) { return make(std::move(key), Type::Pose); }

Descriptor choice(std::string key, std::vector<std::string> choices) {
  auto d = make(std::move(key), Type::Enum);
  d.choices = std::move(choices);
  return d;
}

Descriptor list(std::string key, Descriptor element) {
  auto d = make(std::move(key), Type::List);
  d.children.push_back(std::move(element));
  return d;
}

Descriptor group(std::string key, std::vector<Descriptor> fields) {
  auto d = make(std::move(key), Type::Group);
  d.children = std::move(fields);
  return d;
}

std::vector<Issue> validate(const Schema& schema, const Json& values, const std::string& prefix) {
  std::vector<Issue> issues;
  checkObject(schema, values.is_null() ? Json::object() : values, prefix, issues);
  return issues;
}

Json withDefaults(const Schema& schema, const Json& values) {
  Json out = values.is_object() ? values : Json::object();
  for (const auto& d : schema) {
    const bool missing = !out.contains(d.key) || out[d.key].is_null();
    if (d.type == Type::Group) {
      const Json base = missing ? (d.defaultValue.is_object() ? d.defaultValue : Json::object())
                                : out[d.key];
      out[d.key] = withDefaults(d.children, base);
    } else if (missing && !d.defaultValue.is_null()) {
      out[d.key] = d.defaultValue;
    }
  }
  return out;
}

Json toJson(const Descriptor& d) {
  Json j{{"key", d.key}, {"type", std::string(toString(d.type))}, {"label", d.label}};
  if (!d.doc.empty()) j["doc"] = d.doc;
  if (!d.group.empty()) j["group"] = d.group;
  if (!d.unit.empty()) j["unit"] = d.unit;
  if (!d.defaultValue.is_null()) j["default"] = d.defaultValue;
  if (d.min) j["min"] = *d.min;
  if (d.max) j["max"] = *d.max;
  if (d.step) j["step"] = *d.step;
  if (!d.choices.empty()) j["choices"] = d.choices;
  if (d.minItems) j["min_items"] = *d.minItems;
  if (d.maxItems) j["max_items"] = *d.maxItems;
  if (d.type == Type::Group) j["fields"] = toJson(d.children);
  if (d.type == Type::List && !d.children.empty()) j["element"] = toJson(d.children.front());
  j["required"] = d.required;
  j["advanced"] = d.advanced;
  return j;
}

Json toJson(const Schema& schema) {
  Json j = Json::array();
  for (const auto& d : schema) j.push_back(toJson(d));
  return j;
}

std::string describe(const std::vector<Issue>& issues) {
  std::string out;
  for (const auto& issue : issues) out += (out.empty() ? "" : "\n") + issue.describe();
  return out;
}

}  // namespace pdk::params
