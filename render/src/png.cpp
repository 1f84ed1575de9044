// PNG encoding and the writer thread (png.hpp).
#include "versor/render/png.hpp"

#include <png.h>

#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <mutex>
#include <thread>

namespace versor::render {
namespace {

void on_error(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

void append(png_structp png, png_bytep data, png_size_t n) {
  auto* out = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + n);
}
void flush(png_structp) {}

}  // namespace

std::vector<unsigned char> encode_png(const Image& picture) {
  std::vector<unsigned char> out;
  out.reserve(picture.rgba.size() / 8);  // most frames fit: no regrowth while zlib writes
  std::string error;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, on_error, on_warning);
  if (!png) throw RenderError("render: libpng could not start");
  png_infop info = png_create_info_struct(png);
  std::vector<unsigned char> row(3 * static_cast<std::size_t>(picture.width));
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw RenderError("render: PNG encoding failed: " + error);
  }
  png_set_write_fn(png, &out, append, flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(picture.width), static_cast<png_uint_32>(picture.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // fixed settings: the bytes depend only on the picture (and zlib's version). Level 1 and the Up
  // filter alone: rendered pictures are mostly flat runs, which these compress nearly as well as level 6
  // with the adaptive filters, at a fraction of the time (bench/render: BM_EncodePng).
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_write_info(png, info);
  for (int y = 0; y < picture.height; ++y) {
    const std::uint8_t* src = picture.pixel(0, y);
    for (int x = 0; x < picture.width; ++x) std::memcpy(&row[3 * static_cast<std::size_t>(x)], src + 4 * x, 3);
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

void write_png(const std::filesystem::path& file, const Image& picture) {
  const auto bytes = encode_png(picture);
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (!f) throw RenderError("render: cannot write " + file.string() + ": " + std::strerror(errno));
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) throw RenderError("render: writing " + file.string() + " failed: " + std::strerror(errno));
}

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
  bool stopping = false;
  std::string error;
  long long written = 0;
  std::vector<std::thread> threads;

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
        write_png(job.file, job.picture);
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

PngWriter::PngWriter(int depth, int threads) : impl_(std::make_unique<Impl>()) {
  impl_->depth = std::max(1, depth);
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
  s.changed.wait(lock, [&] { return static_cast<int>(s.queue.size()) + s.busy < s.depth; });
  Image buffer;
  if (!s.spare.empty()) {
    buffer = std::move(s.spare.back());
    s.spare.pop_back();
  }
  lock.unlock();
  buffer.width = picture.width;
  buffer.height = picture.height;
  buffer.rgba.assign(picture.rgba.begin(), picture.rgba.end());
  lock.lock();
  s.queue.push_back({file, std::move(buffer)});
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
