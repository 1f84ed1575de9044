// The mDNS advertiser (mdns.hpp) on Avahi's threaded poll: every callback runs on Avahi's own thread.
#include "versor/osc/mdns.hpp"

#include <avahi-client/client.h>
#include <avahi-client/publish.h>
#include <avahi-common/alternative.h>
#include <avahi-common/error.h>
#include <avahi-common/malloc.h>
#include <avahi-common/thread-watch.h>

#include <mutex>

namespace versor::osc {

struct Advertiser::Impl {
  std::string name;
  int http_port, osc_port;
  std::function<void(const std::string&)> log;
  AvahiThreadedPoll* poll = nullptr;
  AvahiClient* client = nullptr;
  AvahiEntryGroup* group = nullptr;
  bool said_absent = false;
  mutable std::mutex mutex;
  std::string established;

  void say(const std::string& s) {
    if (log) log(s);
  }

  void rename() {
    char* next = avahi_alternative_service_name(name.c_str());
    name = next;
    avahi_free(next);
  }

  void create(AvahiClient* c) {
    if (!group) group = avahi_entry_group_new(c, &Impl::group_changed, this);
    if (!group) return say(std::string("mDNS: no entry group: ") + avahi_strerror(avahi_client_errno(c)));
    if (!avahi_entry_group_is_empty(group)) return;
    for (;;) {
      int r = avahi_entry_group_add_service(group, AVAHI_IF_UNSPEC, AVAHI_PROTO_UNSPEC, AvahiPublishFlags(0),
                                            name.c_str(), "_oscjson._tcp", nullptr, nullptr,
                                            static_cast<std::uint16_t>(http_port), nullptr);
      if (r >= 0)
        r = avahi_entry_group_add_service(group, AVAHI_IF_UNSPEC, AVAHI_PROTO_UNSPEC, AvahiPublishFlags(0),
                                          name.c_str(), "_osc._udp", nullptr, nullptr,
                                          static_cast<std::uint16_t>(osc_port), nullptr);
      if (r == AVAHI_ERR_COLLISION) {
        avahi_entry_group_reset(group);
        rename();
        continue;
      }
      if (r >= 0) r = avahi_entry_group_commit(group);
      if (r < 0) say(std::string("mDNS: cannot advertise: ") + avahi_strerror(r));
      return;
    }
  }

  static void group_changed(AvahiEntryGroup* g, AvahiEntryGroupState state, void* self) {
    auto& m = *static_cast<Impl*>(self);
    m.group = g;
    if (state == AVAHI_ENTRY_GROUP_ESTABLISHED) {
      {
        std::lock_guard lock(m.mutex);
        m.established = m.name;
      }
      m.say("mDNS: advertised as '" + m.name + "' (_oscjson._tcp, _osc._udp)");
    } else if (state == AVAHI_ENTRY_GROUP_COLLISION) {
      m.rename();
      avahi_entry_group_reset(g);
      m.create(avahi_entry_group_get_client(g));
    } else if (state == AVAHI_ENTRY_GROUP_FAILURE) {
      m.say(std::string("mDNS: advertisement failed: ") +
            avahi_strerror(avahi_client_errno(avahi_entry_group_get_client(g))));
    }
  }

  static void client_changed(AvahiClient* c, AvahiClientState state, void* self) {
    auto& m = *static_cast<Impl*>(self);
    switch (state) {
      case AVAHI_CLIENT_S_RUNNING:
        m.create(c);
        break;
      case AVAHI_CLIENT_S_COLLISION:
      case AVAHI_CLIENT_S_REGISTERING:
        if (m.group) avahi_entry_group_reset(m.group);  // the host's name changes: registered again when running
        break;
      case AVAHI_CLIENT_CONNECTING:
        if (!m.said_absent)
          m.say(
              "mDNS: avahi-daemon is not running, so the server is not advertised (clients connect by address); "
              "it will be when the daemon starts");
        m.said_absent = true;
        break;
      case AVAHI_CLIENT_FAILURE:
        m.say(std::string("mDNS: the Avahi client failed (no more advertisement): ") +
              avahi_strerror(avahi_client_errno(c)));
        break;
    }
  }
};

Advertiser::Advertiser(std::string name, int http_port, int osc_port, std::function<void(const std::string&)> log)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.name = std::move(name), m.http_port = http_port, m.osc_port = osc_port, m.log = std::move(log);
  m.poll = avahi_threaded_poll_new();
  if (!m.poll) {
    m.say("mDNS: cannot start Avahi's event loop; not advertised");
    return;
  }
  int error = 0;
  m.client = avahi_client_new(avahi_threaded_poll_get(m.poll), AVAHI_CLIENT_NO_FAIL, &Impl::client_changed, &m, &error);
  if (!m.client) {
    // without D-Bus or the daemon even AVAHI_CLIENT_NO_FAIL gives up at once
    m.say(error == AVAHI_ERR_NO_DAEMON
              ? std::string("mDNS: avahi-daemon is not running, so the server is not advertised (clients connect by "
                            "address)")
              : std::string("mDNS: no Avahi client (") + avahi_strerror(error) + "); not advertised");
    return;
  }
  avahi_threaded_poll_start(m.poll);
}

Advertiser::~Advertiser() {
  Impl& m = *impl_;
  if (m.poll) avahi_threaded_poll_stop(m.poll);
  if (m.client) avahi_client_free(m.client);  // frees the group with it
  if (m.poll) avahi_threaded_poll_free(m.poll);
}

std::string Advertiser::name() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->established;
}

}  // namespace versor::osc
