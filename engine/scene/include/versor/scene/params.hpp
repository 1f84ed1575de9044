// Parameters: the named scalars of a Scene that mappings, OSC and MIDI write and the Scene reads every
// frame — a generator's speed, a voice's frequency, the output gain, an entity's colour. Each has a range
// (values are clamped into it), a unit and a one-line description: the address space of the control
// surface is built from this table.
//
//     versor::scene::ParamTable t;
//     int f = t.add({.name = "tone.frequency", .value = 440, .min = 1, .max = 20000, .unit = "Hz"});
//     t.set(f, 30000);            // clamped: 20000
//     auto i = t.find("tone.frequency");
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace versor::scene {

struct Param {
  std::string name;  // "entity.twist.speed", "voice.frequency", "output.gain_db"
  double value = 0;
  double min = 0, max = 1;
  std::string unit;  // "Hz", "dB", "rad/s", "" (a number)
  std::string description;
  bool integer = false;  // 0/1 toggles and counts
  double declared = 0;   // what the patch gave (value may since have been set live)
};

class ParamTable {
 public:
  // Adds p (its value clamped into range) and returns its index; names must be new.
  int add(Param p);
  [[nodiscard]] std::optional<int> find(std::string_view name) const;
  [[nodiscard]] double get(int i) const noexcept { return slots_[static_cast<std::size_t>(i)].value; }
  // Sets the value, clamped into the parameter's range (rounded for integer parameters); a NaN is refused
  // (the value stays) and false returned.
  bool set(int i, double v) noexcept {
    if (v != v) return false;  // NaN
    Slot& s = slots_[static_cast<std::size_t>(i)];
    v = v < s.min ? s.min : (v > s.max ? s.max : v);
    s.value = s.integer ? std::round(v) : v;
    return true;
  }
  [[nodiscard]] const std::string& name(int i) const noexcept { return params_[static_cast<std::size_t>(i)].name; }
  // What the patch gave parameter i (its value may since have been set live).
  [[nodiscard]] double declared(int i) const noexcept { return params_[static_cast<std::size_t>(i)].declared; }
  // Parameter i as added, with its current value.
  [[nodiscard]] Param operator[](int i) const;
  [[nodiscard]] int size() const noexcept { return static_cast<int>(slots_.size()); }
  // Every parameter with its current value (a copy).
  [[nodiscard]] std::vector<Param> all() const;
  [[nodiscard]] std::vector<std::string_view> names() const;

 private:
  // What a frame reads and writes, apart from the names and texts: thousands of them stay in cache.
  struct Slot {
    double value, min, max;
    bool integer;
  };
  std::vector<Slot> slots_;
  std::vector<Param> params_;  // their descriptions; `value` is slots_'s
  std::unordered_map<std::string, int> index_;
};

}  // namespace versor::scene
