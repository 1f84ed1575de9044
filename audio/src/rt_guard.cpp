// The depth of AudioCallbackScope on this thread; read by the test build's allocation hook.
#include <versor/audio/rt_guard.hpp>

namespace versor::audio::rt {
namespace {
thread_local int g_depth = 0;
}
bool in_audio_callback() noexcept { return g_depth > 0; }
void enter_audio_callback() noexcept { ++g_depth; }
void leave_audio_callback() noexcept { --g_depth; }
}  // namespace versor::audio::rt
