#pragma once
// The object a plugin's registration block adds its implementations to.

#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "engine/params/schema.hpp"
#include "engine/services/service.hpp"

namespace pdk::plugin {

/// Everything the registry knows of one implementation of a service.
struct Implementation {
  std::string name;         ///< unique per service type, e.g. "VirtualCapture"
  ServiceType service = ServiceType::Capture3D;
  std::string description;  ///< one sentence shown in the wizard
  std::string pluginName;   ///< library that registered it
  std::string pluginVersion;
  std::string libraryPath;  ///< empty for statically linked plugins
  params::Schema schema;
  std::function<std::shared_ptr<Service>()> create;
};

/// Collects a plugin's registrations; the registry commits them all or none.
class Registrar {
 public:
  /// Registers `Impl` as an implementation of service interface `Interface`.
  template <class Interface, class Impl>
  void add(std::string name, std::string description = {}) {
    static_assert(std::is_base_of_v<Interface, Impl>, "Impl must implement Interface");
    Implementation impl;
    impl.name = std::move(name);
    impl.service = Interface::kType;
    impl.description = std::move(description);
    impl.schema = Impl::schema();
    impl.create = [] { return std::shared_ptr<Service>(std::make_shared<Impl>()); };
    pending_.push_back(std::move(impl));
  }

  /// Registrations collected so far.
  std::vector<Implementation>& pending() { return pending_; }

 private:
  std::vector<Implementation> pending_;
};

}  // namespace pdk::plugin
