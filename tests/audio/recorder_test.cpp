// Recording under load: every pushed frame reaches the file, in order, none lost; and the device
// layer refuses an unknown device with the list of the available ones.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <thread>
#include <vector>
#include <versor/audio/ambisonics.hpp>
#include <versor/audio/device.hpp>
#include <versor/audio/engine.hpp>
#include <versor/audio/recorder.hpp>
#include <versor/audio/rt_guard.hpp>
#include <versor/audio/sound_file.hpp>

namespace va = versor::audio;

namespace {

TEST(Recorder, UnderLoadEverySampleArrivesInOrder) {
  const auto path =
      (std::filesystem::temp_directory_path() / ("versor_recorder_test_" + std::to_string(::getpid()) + ".wav"))
          .string();
  va::Engine e({.max_voices = 64}, std::make_unique<va::AmbisonicEncoder>(3));
  for (std::uint32_t id = 0; id < 64; ++id)
    (void)e.command_queue(0).try_enqueue(
        va::Command::voice_on(id, 0, {.frequency = 100.0f + 7 * id, .gain_db = -30}, {float(id % 5) - 2, 0, -3}));
  const int blocks = 5 * 375;  // 5 s of 16 channels, pushed 4× faster than real time
  std::uint64_t checksum_in = 0;
  {
    va::Recorder rec(path, 16, 48000, 1.0);
    rec.start();
    std::vector<float> storage(16 * 128);
    std::vector<float*> out(16);
    for (int c = 0; c < 16; ++c) out[c] = &storage[c * 128];
    auto next = std::chrono::steady_clock::now();
    for (int b = 0; b < blocks; ++b) {
      {
        va::rt::AudioCallbackScope scope;  // push is audio-thread work: the hook watches it
        e.process(out.data(), 128);
        rec.push(out.data(), 128);
      }
      checksum_in += static_cast<std::uint64_t>(std::fabs(storage[5 * 128 + 17]) * 1e6f);
      next += std::chrono::microseconds(667);  // a quarter of a 128-frame period
      std::this_thread::sleep_until(next);
    }
    rec.stop();
    EXPECT_EQ(rec.frames_pushed(), static_cast<std::uint64_t>(blocks) * 128);
    EXPECT_EQ(rec.frames_lost(), 0u);
    EXPECT_EQ(rec.frames_written(), static_cast<std::uint64_t>(blocks) * 128);
  }
  const auto f = va::read_sound_file(path);
  EXPECT_EQ(f.channels, 16);
  EXPECT_EQ(f.frames(), static_cast<std::int64_t>(blocks) * 128);
  std::uint64_t checksum_out = 0;
  for (int b = 0; b < blocks; ++b)
    checksum_out += static_cast<std::uint64_t>(std::fabs(f.samples[(b * 128 + 17) * 16 + 5]) * 1e6f);
  EXPECT_EQ(checksum_in, checksum_out);  // the same samples, in the same places
  std::filesystem::remove(path);
}

TEST(Recorder, AFullRingCountsWhatItLoses) {
  const auto path =
      (std::filesystem::temp_directory_path() / ("versor_recorder_full_" + std::to_string(::getpid()) + ".wav"))
          .string();
  va::Recorder rec(path, 2, 48000, 0.01);  // 480 frames of ring, writer not started
  std::vector<float> a(128, 0.5f), b(128, -0.5f);
  float* out[2] = {a.data(), b.data()};
  for (int i = 0; i < 5; ++i) rec.push(out, 128);
  EXPECT_EQ(rec.frames_pushed(), 480u);
  EXPECT_EQ(rec.frames_lost(), 160u);
  rec.start();
  rec.stop();
  EXPECT_EQ(rec.frames_written(), 480u);
  std::filesystem::remove(path);
}

// A recording switched on and off while an audio thread pushes (under the allocation hook): each take holds
// whole blocks, consecutive, each block in exactly one take or in none; the audio thread never waits.
TEST(RecordingTap, TakesSwitchedWhileTheAudioRunsHoldConsecutiveBlocks) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string stem = "versor_tap_" + std::to_string(::getpid()) + "_";
  va::RecordingTap tap;
  std::atomic<bool> running{true};
  std::atomic<int> blocks{0};
  std::thread audio([&] {
    std::vector<float> a(64), b(64);
    float* out[2] = {a.data(), b.data()};
    for (int k = 0; running.load(); ++k) {
      {
        va::rt::AudioCallbackScope scope;
        std::fill(a.begin(), a.end(), static_cast<float>(k) / 1024);  // every sample of block k is k/1024 (exact)
        std::fill(b.begin(), b.end(), -static_cast<float>(k) / 1024);
        tap.push(out, 64);
      }
      blocks.store(k + 1);
      std::this_thread::sleep_for(std::chrono::microseconds(300));
    }
  });
  std::vector<std::string> takes;
  for (int t = 0; t < 4; ++t) {
    takes.push_back((dir / (stem + std::to_string(t) + ".wav")).string());
    auto rec = std::make_unique<va::Recorder>(takes.back(), 2, 48000);
    rec->start();
    EXPECT_EQ(tap.attach(rec.get()), nullptr);
    const int at = blocks.load();
    while (blocks.load() < at + 50) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    EXPECT_EQ(tap.attach(nullptr), rec.get());
    rec->stop();  // safe: attach returned it, so no push into it is in flight
    EXPECT_EQ(rec->frames_lost(), 0u);
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
  }
  running = false;
  audio.join();
  float last = -1;
  for (const auto& path : takes) {
    const auto f = va::read_sound_file(path);
    ASSERT_EQ(f.channels, 2);
    ASSERT_GE(f.frames(), 50 * 64);
    ASSERT_EQ(f.frames() % 64, 0);
    const float first = f.samples[0];
    EXPECT_GT(first, last);  // after the previous take's blocks
    for (std::int64_t i = 0; i < f.frames(); ++i) {
      const float v = first + static_cast<float>(i / 64) / 1024;
      ASSERT_EQ(f.samples[static_cast<std::size_t>(2 * i)], v) << path << " " << i;
      ASSERT_EQ(f.samples[static_cast<std::size_t>(2 * i + 1)], -v);
    }
    last = f.samples[static_cast<std::size_t>(2 * (f.frames() - 1))];
    std::filesystem::remove(path);
  }
}

TEST(Device, AnUnknownDeviceFailsListingTheAvailableOnes) {
  va::Engine e({}, std::make_unique<va::AmbisonicEncoder>(1));
  try {
    va::DeviceStream s(e, "no such device, surely", "");
    FAIL();
  } catch (const std::runtime_error& err) {
    const std::string m = err.what();
    EXPECT_NE(m.find("audio: no output device 'no such device, surely'"), std::string::npos) << m;
    EXPECT_NE(m.find("available output devices:"), std::string::npos) << m;
  }
  try {
    va::DeviceStream s(e, "0", "No Such Host API");
    FAIL();
  } catch (const std::runtime_error& err) {
    EXPECT_NE(std::string(err.what()).find("no output devices on host API 'No Such Host API'"), std::string::npos)
        << err.what();
  }
}

}  // namespace
