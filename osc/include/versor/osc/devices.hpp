// Device servers, in the AlloSphere's manner: an app tells a device server (which owns the joysticks,
// trackers and tablets of a space) where it listens, and the server sends it what the devices do.
//
// As a client (`versor run --device-server HOST[:PORT]`, port 12000): DeviceClient sends
// `/handshake <name> <in-port>` every `period` until the device server is heard (anything of its
// navigation vocabulary reaching the server), and again once it has been silent for `silence` — a
// device server that restarts is found again; a repeated handshake is harmless. The navigation
// vocabulary drives the navigated entity (the listener, or [osc] navigate = "<entity>"):
//     /mx /my /mz  v     move right, up, forward at v · nav_speed m/s (its own axes)
//     /tx /ty /tz  v     spin about its right, up, forward axes at v · nav_turn rad/s
//     /home              back to where it was at the start, at rest;   /halt   at rest where it is
// The velocity eases toward what was asked, v(t+dt) = v + (v* − v)(1 − e^(−dt/τ)), τ = [osc] nav_smooth
// s (0: at once), and is given to the Scene every frame as set_move and set_spin in the world's axes, so
// that "forward" follows the entity as it turns. Every other sink is a node of the address space.
//
// As a hub: `/handshake <name> <port>` from a controller app subscribes that host's port to the state
// stream, after the address space (a bundle or more of `/handshake.reply <server> <version> <count>` and
// `/node <address> <types> <access> <unit> [lo hi]...`, docs/osc.md); `/handshake/bye` (or
// `/handshake/bye <name> <port>`) from it ends that.
//
// The app's io description (device_config): JSON with its name, port, sources (what it sends), sinks
// (every node: address, OSC types, ranges) and default mappings (a joystick's axes to the navigation).
//
//     versor::osc::DeviceClient c({.server = "10.0.0.2", .name = "versor", .in_port = 57130});
//     c.start();  ...  c.heard();  ...  c.stop();
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>
#include <versor/cga.hpp>
#include <versor/scene/scene.hpp>

#include "versor/osc/commands.hpp"
#include "versor/osc/space.hpp"

namespace versor::osc {

enum class NavPart : int { mx, my, mz, tx, ty, tz, home, halt };

struct NavigationSpec {
  std::string entity = "listener";
  double speed = 1;     // m/s at /mx 1
  double turn = 1;      // rad/s at /tx 1
  double smooth = 0.1;  // s: the easing's time constant
  std::vector<std::string> errors;
};
// The patch's [osc] navigate, nav_speed, nav_turn, nav_smooth (parsed once per text, per thread).
[[nodiscard]] const NavigationSpec& navigation_spec(const scene::Patch& patch);

// The address space's part: /mx … /halt (Action::navigate) and /handshake, /handshake/bye.
void add_device_nodes(const scene::Scene& scene, std::vector<Node>& nodes);
[[nodiscard]] std::vector<double> navigation_read(const Node& n, const scene::Scene& scene);

// Render thread: the navigation's state (what was asked, where it is, home).
class Navigation {
 public:
  bool apply(scene::Scene& scene, const Command& c, std::string& why);
  // Before each step: the easing, and the generators given to the Scene.
  void frame(scene::Scene& scene);
  // Called with every navigation command applied (the device client's sign of life).
  std::function<void()> on_heard;

 private:
  int entity(const scene::Scene& s) const;
  std::array<double, 3> move_{}, turn_{}, move_goal_{}, turn_goal_{};
  bool active_ = false, homed_ = false;
  cga::Mot home_{1, 0, 0, 0, 0, 0, 0, 0};
};

// The hub's answer to /handshake: the address space as bundles (each under 8 KB), every node with its
// ranges and, given the Scene (the render thread's), its value now.
[[nodiscard]] std::vector<std::string> hub_listing(const AddressSpace& space, std::string_view server_name,
                                                   const scene::Scene* scene = nullptr);

// The io description as JSON (versor check --device-config; to be served over HTTP beside OSCQuery).
[[nodiscard]] std::string device_config(const AddressSpace& space, const scene::Scene& scene, std::string_view name,
                                        int port);

struct DeviceClientOptions {
  std::string server;  // HOST or HOST:PORT (12000 when not given)
  std::string name = "versor";
  int in_port = 57130;  // where this server listens (--osc-port)
  std::chrono::milliseconds period{1000}, silence{5000};
};

class DeviceClient {
 public:
  explicit DeviceClient(DeviceClientOptions options);  // throws std::runtime_error: a host not found
  ~DeviceClient();
  DeviceClient(const DeviceClient&) = delete;
  DeviceClient& operator=(const DeviceClient&) = delete;
  void start();
  // Sends /handshake/bye <name> <in-port> and stops.
  void stop();
  // Any thread: the device server was heard from now.
  void heard() noexcept;
  [[nodiscard]] std::uint64_t handshakes() const noexcept { return handshakes_.load(); }

 private:
  void send(const std::string& bytes);
  DeviceClientOptions options_;
  int fd_ = -1;
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<std::int64_t> heard_{-1};  // steady_clock ticks of the last sign of life; −1 never
  std::atomic<std::uint64_t> handshakes_{0};
};

}  // namespace versor::osc
