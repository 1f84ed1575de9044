// mDNS/DNS-SD advertisement of the control surface (RFC 6762, RFC 6763) through Avahi's client library:
// the OSCQuery server as `_oscjson._tcp` (the OSCQuery proposal's service type) and the OSC port as
// `_osc._udp`, under one name (another is chosen, "name #2", if it is taken). When avahi-daemon is not
// running the advertiser says so once through `log` and waits for it (AVAHI_CLIENT_NO_FAIL), so the
// server goes on either way.
//
//     versor::osc::Advertiser mdns("versor twist_line", 57131, 57130, [](const std::string& s) { std::cerr << s; });
#pragma once

#include <functional>
#include <memory>
#include <string>

namespace versor::osc {

class Advertiser {
 public:
  Advertiser(std::string name, int http_port, int osc_port, std::function<void(const std::string&)> log);
  ~Advertiser();
  Advertiser(const Advertiser&) = delete;
  Advertiser& operator=(const Advertiser&) = delete;
  // The name the services are registered under once established ("" until then).
  [[nodiscard]] std::string name() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace versor::osc
