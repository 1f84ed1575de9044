// A MIDI channel message, decoded (MIDI 1.0 Detailed Specification, the channel voice messages): what
// the decoder makes of the bytes a port delivers and the MIDI input's queue carries to the render thread.
// Eight bytes, trivially copyable.
//
//     control      Bn cc v        number = cc, value = v; for cc 0–63 also `wide`, the 14-bit value of the
//                                 pair MSB cc n / LSB cc n + 32 (n = cc mod 32): (msb << 7) | lsb, the LSB
//                                 taken as 0 when the MSB arrives (so a controller sending only MSBs gives
//                                 msb · 128)
//     note_on      9n k v, v > 0  number = k, value = v (a note on with velocity 0 is a note off)
//     note_off     8n k v, 9n k 0 number = k, value = the release velocity (0 for 9n k 0)
//     poly         An k p         number = k, value = p (the note's aftertouch)
//     program      Cn p           value = p
//     aftertouch   Dn p           value = p (the channel's)
//     bend         En l m         value = (m << 7) | l, 0 … 16383, centre 8192
//
//     versor::midi::Event e{.kind = versor::midi::EventKind::control, .channel = 0, .number = 7, .value = 64};
#pragma once

#include <cstdint>

namespace versor::midi {

enum class EventKind : std::uint8_t { note_off, note_on, poly, control, program, aftertouch, bend };

struct Event {
  EventKind kind = EventKind::control;
  std::uint8_t channel = 0;  // 0–15 (channel 1 is 0)
  std::uint8_t number = 0;   // the controller or the note
  std::uint8_t port = 0;     // the MIDI input's port it came from
  std::uint16_t value = 0;   // 0–127; bend 0–16383
  std::uint16_t wide = 0;    // control 0–63: the 14-bit value of its MSB/LSB pair
};

}  // namespace versor::midi
