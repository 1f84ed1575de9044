// The MIDI byte stream to events (event.hpp), as MIDI 1.0 defines it: a status byte 80–EF starts a
// channel message of one data byte (Cn, Dn) or two (the others), and stays the running status, so that
// data bytes without a status repeat it; real-time bytes F8–FF (clock, start, stop, active sensing, ...)
// may come anywhere, even inside another message, and change nothing; F0 … F7 is a system exclusive
// message, skipped (any status byte but a real-time one also ends it); the system common messages F1–F6
// are skipped with their data and cancel the running status. Nothing here allocates, locks or blocks:
// it runs on the port's thread (RtMidi's callback).
//
// Each call is one delivery of the port (RtMidi delivers whole messages): a message still incomplete at
// its end is counted truncated and dropped; the running status, the 14-bit pairs' MSBs and an
// unfinished SysEx carry over to the next delivery.
//
//     versor::midi::Decoder d;
//     const std::uint8_t bytes[] = {0xB0, 7, 100, 7, 101};     // CC 7 = 100, then 101 by running status
//     d.decode(bytes, [](const versor::midi::Event& e) { /* two control events */ });
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "versor/midi/event.hpp"

namespace versor::midi {

// What a decoder has seen (each a count of messages, or of bytes for stray).
struct DecoderCounts {
  std::uint64_t messages = 0;   // channel messages decoded into events
  std::uint64_t sysex = 0;      // system exclusive messages (ignored)
  std::uint64_t realtime = 0;   // clock, start, continue, stop, active sensing, reset (ignored)
  std::uint64_t system = 0;     // system common: time code, song position and select, tune request (ignored)
  std::uint64_t truncated = 0;  // messages cut short, by a status byte or the end of a delivery
  std::uint64_t stray = 0;      // data bytes with no status to give them a meaning
};

class Decoder {
 public:
  explicit Decoder(std::uint8_t port = 0) noexcept : port_(port) {}

  // Decodes one delivery; sink(const Event&) is called for each channel message, in order.
  template <class Sink>
  void decode(std::span<const std::uint8_t> bytes, Sink&& sink) noexcept {
    for (const std::uint8_t b : bytes) {
      if (b >= 0xF8) {  // real time: anywhere, changes nothing
        ++counts_.realtime;
        continue;
      }
      if (b & 0x80) {
        status_byte(b);
        continue;
      }
      if (sysex_) continue;
      if (status_ == 0) {
        ++counts_.stray;
        continue;
      }
      data_[have_++] = b;
      if (have_ < need_) {
        pending_ = true;
        continue;
      }
      have_ = 0;
      pending_ = false;
      if (status_ >= 0xF0) {  // a system common message, complete: nothing more comes of it
        status_ = 0;
        continue;
      }
      ++counts_.messages;
      sink(event());
    }
    if (pending_) {  // a delivery ends inside a message
      ++counts_.truncated;
      have_ = 0;
      pending_ = false;
      if (status_ >= 0xF0) status_ = 0;
    }
  }

  [[nodiscard]] const DecoderCounts& counts() const noexcept { return counts_; }

 private:
  void status_byte(std::uint8_t b) noexcept {
    if (pending_) ++counts_.truncated;  // the message before it was not finished
    have_ = 0;
    pending_ = false;
    if (sysex_) {
      sysex_ = false;  // F7, or any other status byte, ends it
      if (b == 0xF7) return;
    }
    if (b < 0xF0) {
      status_ = b;
      const std::uint8_t kind = b & 0xF0;
      need_ = kind == 0xC0 || kind == 0xD0 ? 1 : 2;
      pending_ = true;
      return;
    }
    status_ = 0;  // system messages cancel the running status
    switch (b) {
      case 0xF0:
        sysex_ = true;
        ++counts_.sysex;
        return;
      case 0xF1:  // MTC quarter frame
      case 0xF3:  // song select
        ++counts_.system;
        status_ = b, need_ = 1, pending_ = true;
        return;
      case 0xF2:  // song position
        ++counts_.system;
        status_ = b, need_ = 2, pending_ = true;
        return;
      case 0xF7:  // an end of SysEx with no start
        ++counts_.stray;
        return;
      default:  // F6 tune request; F4, F5 undefined
        ++counts_.system;
        return;
    }
  }

  [[nodiscard]] Event event() noexcept {
    Event e;
    e.channel = status_ & 0x0F;
    e.port = port_;
    e.number = data_[0];
    e.value = data_[1];
    switch (status_ & 0xF0) {
      case 0x80:
        e.kind = EventKind::note_off;
        break;
      case 0x90:
        e.kind = data_[1] == 0 ? EventKind::note_off : EventKind::note_on;
        break;
      case 0xA0:
        e.kind = EventKind::poly;
        break;
      case 0xB0: {
        e.kind = EventKind::control;
        if (data_[0] < 64) {
          std::uint8_t& msb = msb_[e.channel][data_[0] & 31];
          std::uint8_t& lsb = lsb_[e.channel][data_[0] & 31];
          if (data_[0] < 32)
            msb = data_[1], lsb = 0;  // a new MSB: its LSB starts again from 0
          else
            lsb = data_[1];
          e.wide = static_cast<std::uint16_t>(msb << 7 | lsb);
        }
        break;
      }
      case 0xC0:
        e.kind = EventKind::program, e.number = 0, e.value = data_[0];
        break;
      case 0xD0:
        e.kind = EventKind::aftertouch, e.number = 0, e.value = data_[0];
        break;
      default:  // 0xE0
        e.kind = EventKind::bend, e.number = 0;
        e.value = static_cast<std::uint16_t>(data_[1] << 7 | data_[0]);
        break;
    }
    return e;
  }

  DecoderCounts counts_;
  std::uint8_t status_ = 0;  // the running status (0: none)
  std::uint8_t need_ = 0, have_ = 0;
  std::uint8_t data_[2]{};
  bool pending_ = false;  // a message begun (its status byte given, running or not) and not finished
  bool sysex_ = false;
  std::uint8_t port_;
  std::uint8_t msb_[16][32]{}, lsb_[16][32]{};
};

}  // namespace versor::midi
