#include "plugins/modbus_common/link_settings.hpp"

namespace pdk::plugins::modbus {

params::Schema linkSchema() {
  using namespace params;
  return {
      text("host")
          .withLabel("Address")
          .defaults("127.0.0.1")
          .inGroup("Link")
          .withDoc("IP address or host name of the PLC or bus coupler (Modbus TCP server)."),
      integer("port").withLabel("Port").range(1, 65535).defaults(502).inGroup("Link"),
      integer("unit_id")
          .withLabel("Unit id")
          .range(0, 255)
          .defaults(1)
          .inGroup("Link")
          .withDoc("Modbus unit (slave) id the PLC answers to."),
      real("connect_timeout")
          .withLabel("Connect time-out")
          .withUnit("ms")
          .range(10, 30000)
          .defaults(1000.0)
          .inGroup("Link")
          .isAdvanced(),
      real("response_timeout")
          .withLabel("Response time-out")
          .withUnit("ms")
          .range(10, 10000)
          .defaults(500.0)
          .inGroup("Link")
          .isAdvanced()
          .withDoc("How long one request may wait for the device's answer; past it the link "
                   "counts as lost."),
  };
}

LinkSettings linkSettings(const nlohmann::json& p, std::string device) {
  LinkSettings s;
  s.device = std::move(device);
  s.host = p.at("host").get<std::string>();
  s.port = p.at("port").get<int>();
  s.unitId = p.at("unit_id").get<int>();
  s.connectTimeout = p.at("connect_timeout").get<double>() * 1e-3;
  s.responseTimeout = p.at("response_timeout").get<double>() * 1e-3;
  return s;
}

}  // namespace pdk::plugins::modbus
