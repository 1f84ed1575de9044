// PNG encoding and the writer thread (png.hpp).
#include "versor/render/png.hpp"

#include <libdeflate.h>
#include <png.h>

#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

namespace versor::render {
namespace {

// libdeflate at level 2: on rendered pictures faster than its level 1 and than zlib's level 1, and smaller
// than both (bench/render: BM_EncodePng); one compressor per thread, made on first use.
struct FreeCompressor {
  void operator()(libdeflate_compressor* c) const noexcept { libdeflate_free_compressor(c); }
};
using Compressor = std::unique_ptr<libdeflate_compressor, FreeCompressor>;
const Compressor& compressor() {
  thread_local const Compressor c(libdeflate_alloc_compressor(2));
  if (!c) throw RenderError("render: PNG encoding failed: no memory for the compressor");
  return c;
}

void put32(unsigned char* p, std::uint32_t v) noexcept {
  p[0] = static_cast<unsigned char>(v >> 24), p[1] = static_cast<unsigned char>(v >> 16);
  p[2] = static_cast<unsigned char>(v >> 8), p[3] = static_cast<unsigned char>(v);
}
// Closes the chunk of `n` data bytes already at out[at + 8 …]: its length, type and CRC; returns its end.
std::size_t seal(std::vector<unsigned char>& out, std::size_t at, const char* type, std::size_t n) {
  put32(out.data() + at, static_cast<std::uint32_t>(n));
  std::memcpy(out.data() + at + 4, type, 4);
  put32(out.data() + at + 8 + n, libdeflate_crc32(0, out.data() + at + 4, 4 + n));
  return at + 12 + n;
}
std::size_t chunk(std::vector<unsigned char>& out, std::size_t at, const char* type, const unsigned char* data,
                  std::size_t n) {
  if (n > 0) std::memcpy(out.data() + at + 8, data, n);
  return seal(out, at, type, n);
}

}  // namespace

// PNG (ISO/IEC 15948): the signature, IHDR, one IDAT of the zlib stream of the rows, IEND; each chunk is
// its length (big-endian), type, data and the CRC-32 of type and data. Every row is filtered with None
// (filter byte 0, the RGB bytes as they are): on rendered pictures — flat runs, thin lines — it compresses
// better than Up and costs no pass (bench/render: BM_EncodePng).
std::vector<unsigned char> encode_png(const Image& picture) {
  if (picture.width <= 0 || picture.height <= 0 ||
      picture.rgba.size() < 4 * static_cast<std::size_t>(picture.width) * static_cast<std::size_t>(picture.height))
    throw RenderError("render: PNG encoding failed: a picture of " + std::to_string(picture.width) + "x" +
                      std::to_string(picture.height) + " with " + std::to_string(picture.rgba.size()) + " bytes");
  const std::size_t w = static_cast<std::size_t>(picture.width), h = static_cast<std::size_t>(picture.height);
  const std::size_t stride = 1 + 3 * w;
  // the rows as PNG holds them, one buffer per thread (no allocation once it has the size)
  thread_local std::vector<unsigned char> rows;
  rows.resize(stride * h);
  for (std::size_t y = 0; y < h; ++y) {
    unsigned char* out = rows.data() + y * stride;
    const std::uint8_t* src = picture.pixel(0, static_cast<int>(y));
    *out++ = 0;  // None
    for (std::size_t x = 0; x < w; ++x, src += 4, out += 3) out[0] = src[0], out[1] = src[1], out[2] = src[2];
  }
  const Compressor& z = compressor();
  std::vector<unsigned char> out(8 + 25 + 12 + libdeflate_zlib_compress_bound(z.get(), rows.size()) + 12);
  static constexpr unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::memcpy(out.data(), signature, 8);
  std::size_t at = 8;
  unsigned char ihdr[13];
  put32(ihdr, static_cast<std::uint32_t>(w));
  put32(ihdr + 4, static_cast<std::uint32_t>(h));
  ihdr[8] = 8;   // bits a sample
  ihdr[9] = 2;   // RGB
  ihdr[10] = 0;  // deflate
  ihdr[11] = 0;  // adaptive filtering (each row names its filter)
  ihdr[12] = 0;  // not interlaced
  at = chunk(out, at, "IHDR", ihdr, sizeof ihdr);
  const std::size_t idat = at;  // the compressed rows go straight into the chunk's data
  const std::size_t n =
      libdeflate_zlib_compress(z.get(), rows.data(), rows.size(), out.data() + idat + 8, out.size() - idat - 8 - 12);
  if (n == 0) throw RenderError("render: PNG encoding failed: the compressed rows did not fit");
  at = seal(out, idat, "IDAT", n);
  at = chunk(out, at, "IEND", nullptr, 0);
  out.resize(at);
  return out;
}

namespace {
void write_bytes(const std::filesystem::path& file, const std::vector<unsigned char>& bytes) {
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (!f) throw RenderError("render: cannot write " + file.string() + ": " + std::strerror(errno));
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) throw RenderError("render: writing " + file.string() + " failed: " + std::strerror(errno));
}
}  // namespace

void write_png(const std::filesystem::path& file, const Image& picture) { write_bytes(file, encode_png(picture)); }

Image read_png(const std::filesystem::path& file) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, file.c_str()))
    throw RenderError("render: " + file.string() + " is not a PNG file: " + image.message);
  image.format = PNG_FORMAT_RGBA;
  Image out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.rgba.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.rgba.data(), 0, nullptr)) {
    png_image_free(&image);
    throw RenderError("render: " + file.string() + ": " + image.message);
  }
  return out;
}

// --- the writer thread ------------------------------------------------------------------------------

struct PngWriter::Impl {
  struct Job {
    std::filesystem::path file;
    Image picture;
  };
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<Job> queue;     // pushed, not yet written
  std::vector<Image> spare;  // buffers to copy the next pictures into
  int depth = 4, busy = 0;
  PngEncoder encode = encode_png;
  bool stopping = false;
  std::string error;
  long long written = 0;
  std::vector<std::thread> threads;

  // Waits (lock held) until the queue has room, then gives a spare buffer, or an empty one.
  Image wait_for_room(std::unique_lock<std::mutex>& lock) {
    changed.wait(lock, [&] { return static_cast<int>(queue.size()) + busy < depth; });
    Image buffer;
    if (!spare.empty()) {
      buffer = std::move(spare.back());
      spare.pop_back();
    }
    return buffer;
  }

  void run() {
    std::unique_lock lock(mutex);
    for (;;) {
      changed.wait(lock, [&] { return stopping || !queue.empty(); });
      if (queue.empty()) return;
      Job job = std::move(queue.front());
      queue.pop_front();
      ++busy;
      lock.unlock();
      std::string failure;
      try {
        write_bytes(job.file, encode(job.picture));
      } catch (const RenderError& e) {
        failure = e.what();
      }
      lock.lock();
      --busy;
      if (failure.empty())
        ++written;
      else if (error.empty())
        error = failure;
      spare.push_back(std::move(job.picture));
      changed.notify_all();
    }
  }
};

PngWriter::PngWriter(int depth, int threads, PngEncoder encode) : impl_(std::make_unique<Impl>()) {
  impl_->depth = std::max(1, depth);
  if (encode) impl_->encode = encode;
  for (int k = 0; k < std::max(1, threads); ++k) impl_->threads.emplace_back([s = impl_.get()] { s->run(); });
}

PngWriter::~PngWriter() {
  {
    std::lock_guard lock(impl_->mutex);
    impl_->stopping = true;
  }
  impl_->changed.notify_all();
  for (auto& t : impl_->threads) t.join();
}

void PngWriter::push(const std::filesystem::path& file, const Image& picture) {
  Impl& s = *impl_;
  std::unique_lock lock(s.mutex);
  Image buffer = s.wait_for_room(lock);
  lock.unlock();
  buffer.width = picture.width;
  buffer.height = picture.height;
  buffer.rgba.assign(picture.rgba.begin(), picture.rgba.end());
  lock.lock();
  s.queue.push_back({file, std::move(buffer)});
  s.changed.notify_all();
}

void PngWriter::exchange(const std::filesystem::path& file, Image& picture) {
  Impl& s = *impl_;
  std::unique_lock lock(s.mutex);
  Image buffer = s.wait_for_room(lock);
  s.queue.push_back({file, std::move(picture)});
  picture = std::move(buffer);
  s.changed.notify_all();
}

void PngWriter::finish() {
  Impl& s = *impl_;
  std::unique_lock lock(s.mutex);
  s.changed.wait(lock, [&] { return s.queue.empty() && s.busy == 0; });
  if (!s.error.empty()) {
    std::string e = std::move(s.error);
    s.error.clear();
    throw RenderError(e);
  }
}

long long PngWriter::written() const noexcept {
  std::lock_guard lock(impl_->mutex);
  return impl_->written;
}

}  // namespace versor::render
