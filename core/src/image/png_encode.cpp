// PNG encoding: rows filtered in parallel, one zlib stream by libdeflate.
// libdeflate compresses a whole buffer in one call and cannot end a stream
// segment without marking it final, so the deflate step stays on one thread
// (pigz-style joined segments would need zlib, which is slower per core than
// libdeflate is alone on this project's two-core machines).
#include <libdeflate.h>
#include <tbb/parallel_for.h>

#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include "image/codecs.hpp"
#include "image/image_file.hpp"
#include "image/png_paeth.hpp"
#include "lfview/util/error.hpp"

namespace lf::detail {
namespace {

void put32(uint8_t* p, uint32_t v) {
  p[0] = uint8_t(v >> 24);
  p[1] = uint8_t(v >> 16);
  p[2] = uint8_t(v >> 8);
  p[3] = uint8_t(v);
}

void write_chunk(const ByteSink& sink, const char* type, const uint8_t* data, size_t size) {
  uint8_t head[8];
  put32(head, uint32_t(size));
  std::memcpy(head + 4, type, 4);
  uint32_t crc = libdeflate_crc32(0, head + 4, 4);
  if (size) crc = libdeflate_crc32(crc, data, size);  // (NULL would reset it to 0)
  uint8_t tail[4];
  put32(tail, crc);
  sink(head, 8);
  if (size) sink(data, size);
  sink(tail, 4);
}

// The row in PNG byte order (16-bit samples big-endian).
void png_row(const Image& image, int y, uint8_t* out) {
  const size_t n = size_t(image.width()) * image.channels();
  if (image.bits() == 8) {
    std::memcpy(out, image.data8() + size_t(y) * n, n);
    return;
  }
  const uint16_t* in = image.data16() + size_t(y) * n;
  for (size_t i = 0; i < n; ++i) {
    out[2 * i] = uint8_t(in[i] >> 8);
    out[2 * i + 1] = uint8_t(in[i]);
  }
}

// Sum of the filtered bytes as signed values: the specification's heuristic.
size_t cost(const uint8_t* f, size_t n) {
  size_t sum = 0;
  for (size_t i = 0; i < n; ++i) sum += size_t(std::abs(int(int8_t(f[i]))));
  return sum;
}

// Filters row `cur` (previous row `prev`, zeros for the first) into out[0]
// (the filter type) and out[1..n]: the best of the five filters, or None.
void filter_row(const uint8_t* __restrict cur, const uint8_t* __restrict prev, size_t n, size_t bpp,
                bool adaptive, uint8_t* __restrict out, uint8_t* __restrict trial) {
  out[0] = 0;
  std::memcpy(out + 1, cur, n);
  if (!adaptive) return;
  size_t best = cost(out + 1, n);
  auto consider = [&](uint8_t type) {
    const size_t c = cost(trial, n);
    if (c < best) {
      best = c;
      out[0] = type;
      std::memcpy(out + 1, trial, n);
    }
  };
  // Each filter in two loops (the first pixel, then the rest) so that the
  // compiler vectorises them: encoding reads raw rows only.
  const size_t head = std::min(bpp, n);
  for (size_t i = 0; i < head; ++i) trial[i] = cur[i];
  for (size_t i = head; i < n; ++i) trial[i] = uint8_t(cur[i] - cur[i - bpp]);
  consider(1);
  for (size_t i = 0; i < n; ++i) trial[i] = uint8_t(cur[i] - prev[i]);
  consider(2);
  for (size_t i = 0; i < head; ++i) trial[i] = uint8_t(cur[i] - (prev[i] >> 1));
  for (size_t i = head; i < n; ++i) trial[i] = uint8_t(cur[i] - ((cur[i - bpp] + prev[i]) >> 1));
  consider(3);
  for (size_t i = 0; i < head; ++i) trial[i] = uint8_t(cur[i] - prev[i]);
  for (size_t i = head; i < n; ++i)
    trial[i] = uint8_t(cur[i] - paeth(cur[i - bpp], prev[i], prev[i - bpp]));
  consider(4);
}

}  // namespace

void encode_png(const Image& image, int level, const ByteSink& sink) {
  if (level < 0 || level > 12)
    throw InputError("--png-level " + std::to_string(level) + ": must be 0 (stored) to 12");
  static const uint8_t kColorType[5] = {0, 0, 4, 2, 6};
  const size_t w = size_t(image.width()), h = size_t(image.height());
  const size_t bpp = size_t(image.channels()) * size_t(image.bits() / 8), row = w * bpp;
  const size_t filtered_size = h * (row + 1);
  ByteBuffer filtered(filtered_size);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, h, 16), [&](const tbb::blocked_range<size_t>& r) {
    std::vector<uint8_t> rows(3 * row);
    uint8_t *prev = rows.data(), *cur = prev + row, *trial = cur + row;
    if (r.begin() == 0)
      std::memset(prev, 0, row);
    else
      png_row(image, int(r.begin() - 1), prev);
    for (size_t y = r.begin(); y < r.end(); ++y) {
      png_row(image, int(y), cur);
      filter_row(cur, prev, row, bpp, level > 0, filtered.data() + y * (row + 1), trial);
      std::swap(prev, cur);
    }
  });
  std::unique_ptr<libdeflate_compressor, void (*)(libdeflate_compressor*)> c(
      libdeflate_alloc_compressor(level), libdeflate_free_compressor);
  if (!c) throw std::bad_alloc();
  const size_t bound = libdeflate_zlib_compress_bound(c.get(), filtered_size);
  ByteBuffer compressed(bound);
  const size_t size =
      libdeflate_zlib_compress(c.get(), filtered.data(), filtered_size, compressed.data(), bound);
  if (size == 0) throw std::runtime_error("libdeflate: the compression bound was too small");

  static const uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  sink(kSignature, 8);
  uint8_t ihdr[13];
  put32(ihdr, uint32_t(w));
  put32(ihdr + 4, uint32_t(h));
  ihdr[8] = uint8_t(image.bits());
  ihdr[9] = kColorType[image.channels()];
  ihdr[10] = ihdr[11] = ihdr[12] = 0;  // deflate, adaptive filtering, not interlaced
  write_chunk(sink, "IHDR", ihdr, 13);
  // IDAT chunks of at most 1 GiB (the format allows 2^31 - 1 bytes).
  constexpr size_t kChunk = size_t(1) << 30;
  for (size_t at = 0; at < size; at += kChunk)
    write_chunk(sink, "IDAT", compressed.data() + at, std::min(kChunk, size - at));
  write_chunk(sink, "IEND", nullptr, 0);
}

}  // namespace lf::detail
