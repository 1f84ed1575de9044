// The decoder on byte sequences, against the MIDI 1.0 Detailed Specification's message table: every
// channel message, note on with velocity 0, the 14-bit controller pairs, running status (within and
// across deliveries), real-time bytes inside messages, SysEx, system common, truncated messages and
// stray data bytes.
#include <gtest/gtest.h>

#include <initializer_list>
#include <vector>
#include <versor/midi/decoder.hpp>

namespace {

using versor::midi::Decoder;
using versor::midi::Event;
using versor::midi::EventKind;

std::vector<Event> decode(Decoder& d, std::initializer_list<std::uint8_t> bytes) {
  std::vector<Event> out;
  const std::vector<std::uint8_t> v(bytes);
  d.decode(v, [&](const Event& e) { out.push_back(e); });
  return out;
}

void expect_event(const Event& e, EventKind kind, int channel, int number, int value) {
  EXPECT_EQ(e.kind, kind);
  EXPECT_EQ(e.channel, channel);
  EXPECT_EQ(e.number, number);
  EXPECT_EQ(e.value, value);
}

TEST(Decoder, EveryChannelMessage) {
  Decoder d(3);
  const auto e = decode(
      d, {0x80, 60, 64, 0x91, 61, 100, 0x92, 62, 0, 0xA3, 63, 77, 0xB4, 74, 127, 0xC5, 12, 0xD6, 99, 0xE7, 0x00, 0x40});
  ASSERT_EQ(e.size(), 8u);
  expect_event(e[0], EventKind::note_off, 0, 60, 64);
  expect_event(e[1], EventKind::note_on, 1, 61, 100);
  expect_event(e[2], EventKind::note_off, 2, 62, 0);  // note on with velocity 0 is a note off
  expect_event(e[3], EventKind::poly, 3, 63, 77);
  expect_event(e[4], EventKind::control, 4, 74, 127);
  expect_event(e[5], EventKind::program, 5, 0, 12);
  expect_event(e[6], EventKind::aftertouch, 6, 0, 99);
  expect_event(e[7], EventKind::bend, 7, 0, 8192);  // LSB 0, MSB 0x40: the centre
  for (const Event& x : e) EXPECT_EQ(x.port, 3);
  EXPECT_EQ(d.counts().messages, 8u);
  EXPECT_EQ(d.counts().truncated + d.counts().stray + d.counts().sysex, 0u);
}

TEST(Decoder, BendIsLsbThenMsb) {
  Decoder d;
  EXPECT_EQ(decode(d, {0xE0, 0x7F, 0x7F})[0].value, 16383);
  EXPECT_EQ(decode(d, {0xE0, 0x01, 0x00})[0].value, 1);
  EXPECT_EQ(decode(d, {0xE0, 0x00, 0x01})[0].value, 128);
}

TEST(Decoder, FourteenBitPairs) {
  Decoder d;
  // MSB CC 1 = 0x40, LSB CC 33 = 0: 0x2000; then LSB 0x7F: 0x207F.
  auto e = decode(d, {0xB0, 1, 0x40, 33, 0});
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].wide, 0x2000);
  EXPECT_EQ(e[1].number, 33);
  EXPECT_EQ(e[1].wide, 0x2000);
  e = decode(d, {0xB0, 33, 0x7F});
  EXPECT_EQ(e[0].wide, 0x207F);
  // A new MSB sets the LSB back to 0 (the specification's rule for a receiver).
  e = decode(d, {0xB0, 1, 0x41});
  EXPECT_EQ(e[0].wide, 0x41 << 7);
  // Pairs are per channel and per controller.
  e = decode(d, {0xB1, 33, 5, 0xB0, 2, 3});
  EXPECT_EQ(e[0].wide, 5);  // channel 2 has no MSB for CC 1
  EXPECT_EQ(e[1].wide, 3 << 7);
  // Above 63 a controller has no pair.
  EXPECT_EQ(decode(d, {0xB0, 64, 127})[0].wide, 0);
}

TEST(Decoder, RunningStatus) {
  Decoder d;
  auto e = decode(d, {0x90, 60, 100, 62, 90, 60, 0});
  ASSERT_EQ(e.size(), 3u);
  expect_event(e[1], EventKind::note_on, 0, 62, 90);
  expect_event(e[2], EventKind::note_off, 0, 60, 0);
  // Across deliveries: data bytes alone take the last status.
  e = decode(d, {64, 80});
  ASSERT_EQ(e.size(), 1u);
  expect_event(e[0], EventKind::note_on, 0, 64, 80);
  // One data byte messages too.
  e = decode(d, {0xC2, 5, 6, 7});
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[2].value, 7);
}

TEST(Decoder, RealTimeBytesAnywhereChangeNothing) {
  Decoder d;
  // Clock inside a message, start, active sensing between running-status messages.
  const auto e = decode(d, {0xB0, 0xF8, 7, 0xF8, 100, 0xFA, 7, 0xFE, 101, 0xFC, 0xFF});
  ASSERT_EQ(e.size(), 2u);
  expect_event(e[0], EventKind::control, 0, 7, 100);
  expect_event(e[1], EventKind::control, 0, 7, 101);
  EXPECT_EQ(d.counts().realtime, 6u);
  EXPECT_EQ(d.counts().truncated, 0u);
}

TEST(Decoder, SysExIsSkippedAndCounted) {
  Decoder d;
  auto e = decode(d, {0xF0, 0x7E, 0x7F, 0x06, 0x01, 0xF7, 0x90, 60, 1});
  ASSERT_EQ(e.size(), 1u);
  expect_event(e[0], EventKind::note_on, 0, 60, 1);
  EXPECT_EQ(d.counts().sysex, 1u);
  // A SysEx cancels the running status: data bytes after it are stray.
  decode(d, {0x90, 60, 1, 0xF0, 1, 2, 0xF7, 61, 2});
  EXPECT_EQ(d.counts().stray, 2u);
  // Across deliveries (a long SysEx in parts), with a clock byte inside.
  e = decode(d, {0xF0, 1, 2, 3});
  EXPECT_TRUE(e.empty());
  e = decode(d, {4, 0xF8, 5, 0xF7, 0xB0, 7, 9});
  ASSERT_EQ(e.size(), 1u);
  expect_event(e[0], EventKind::control, 0, 7, 9);
  EXPECT_EQ(d.counts().sysex, 3u);
  EXPECT_EQ(d.counts().truncated, 0u);
  // A status byte ends an unterminated SysEx, and is itself decoded.
  e = decode(d, {0xF0, 1, 2, 0x80, 60, 0});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].kind, EventKind::note_off);
}

TEST(Decoder, SystemCommonIsSkippedWithItsData) {
  Decoder d;
  // Song position (2 data), song select (1), MTC quarter frame (1), tune request (0).
  const auto e = decode(d, {0xF2, 0x10, 0x20, 0xF3, 5, 0xF1, 0x31, 0xF6, 0xB0, 1, 2});
  ASSERT_EQ(e.size(), 1u);
  expect_event(e[0], EventKind::control, 0, 1, 2);
  EXPECT_EQ(d.counts().system, 4u);
  EXPECT_EQ(d.counts().stray, 0u);
  // They cancel the running status.
  decode(d, {0xB0, 1, 2, 0xF6, 1, 3});
  EXPECT_EQ(d.counts().stray, 2u);
}

TEST(Decoder, TruncatedMessages) {
  Decoder d;
  // Cut short by the end of the delivery: dropped, counted; the running status stays.
  EXPECT_TRUE(decode(d, {0x90, 60}).empty());
  EXPECT_EQ(d.counts().truncated, 1u);
  auto e = decode(d, {61, 70});
  ASSERT_EQ(e.size(), 1u);
  expect_event(e[0], EventKind::note_on, 0, 61, 70);
  // Cut short by a status byte.
  e = decode(d, {0xB0, 7, 0xE0, 0, 0x40});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].kind, EventKind::bend);
  EXPECT_EQ(d.counts().truncated, 2u);
  // A status byte alone is a message cut short too; a running status is not (it waits for its data).
  EXPECT_TRUE(decode(d, {0xB0}).empty());
  EXPECT_EQ(d.counts().truncated, 3u);
  EXPECT_TRUE(decode(d, {0xF8}).empty());
  EXPECT_EQ(d.counts().truncated, 3u);
  // A system common message cut short.
  EXPECT_TRUE(decode(d, {0xF2, 1}).empty());
  EXPECT_EQ(d.counts().truncated, 4u);
}

TEST(Decoder, StrayDataAndStrayEnd) {
  Decoder d;
  EXPECT_TRUE(decode(d, {1, 2, 3, 0xF7}).empty());
  EXPECT_EQ(d.counts().stray, 4u);
  EXPECT_EQ(d.counts().messages, 0u);
}

}  // namespace
