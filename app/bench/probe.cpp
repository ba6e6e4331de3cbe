#include "bench/probe.hpp"

#include <malloc.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <thread>

namespace lfapp::bench {
namespace {

long status_kb(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const size_t n = std::strlen(key);
  while (std::getline(in, line))
    if (line.compare(0, n, key) == 0 && line.size() > n && line[n] == ':')
      return std::atol(line.c_str() + n + 1);
  return 0;
}

bool reset_peak() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  out.flush();
  return bool(out);
}

}  // namespace

Timing summarize(std::vector<double> t) {
  Timing r;
  if (t.empty()) return r;
  std::sort(t.begin(), t.end());
  const size_t n = t.size();
  r.median = n % 2 ? t[n / 2] : (t[n / 2 - 1] + t[n / 2]) / 2;
  r.min = t.front();
  r.max = t.back();
  r.spread_pct = r.median > 0 ? 100.0 * (r.max - r.min) / r.median : 0;
  return r;
}

bool PeakMemory::resettable() {
  static const bool ok = reset_peak();
  return ok;
}

const char* PeakMemory::method() {
  return resettable() ? "VmHWM after the call minus VmRSS before it (VmHWM reset through "
                        "/proc/self/clear_refs; "
                        "pixel buffers of 2 MiB and more are mapped and unmapped, the heap trimmed "
                        "before each call)"
                      : "growth of VmHWM during the call (clear_refs unavailable: a lower bound)";
}

void PeakMemory::start() {
  malloc_trim(0);
  if (resettable()) reset_peak();
  rss0_kb_ = status_kb("VmRSS");
  hwm0_kb_ = status_kb("VmHWM");
}

double PeakMemory::stop_mb() {
  const long hwm = status_kb("VmHWM");
  const long base = resettable() ? rss0_kb_ : hwm0_kb_;
  return std::max(0L, hwm - base) / 1024.0;
}

double copy_once_ms(size_t read_bytes, size_t write_bytes) {
  static std::vector<uint8_t> src, dst;
  if (src.size() < read_bytes) src.assign(read_bytes, 1);  // assign touches every page
  if (dst.size() < write_bytes) dst.assign(write_bytes, 0);
  static int run = 0;
  ++run;
  const size_t common = std::min(read_bytes, write_bytes);
  const size_t chunk = size_t(1) << 20;
  volatile uint64_t sink = 0;
  const auto t0 = Clock::now();
  tbb::parallel_for(size_t(0), (common + chunk - 1) / chunk, [&](size_t k) {
    const size_t b = k * chunk, n = std::min(chunk, common - b);
    std::memcpy(dst.data() + b, src.data() + b, n);
  });
  if (write_bytes > common) {
    tbb::parallel_for(size_t(0), (write_bytes - common + chunk - 1) / chunk, [&](size_t k) {
      const size_t b = common + k * chunk, n = std::min(chunk, write_bytes - b);
      std::memset(dst.data() + b, run & 0xff, n);
    });
  } else if (read_bytes > common) {
    sink =
        sink + tbb::parallel_reduce(
                   tbb::blocked_range<size_t>(common / 8, read_bytes / 8, chunk / 8), uint64_t(0),
                   [&](const tbb::blocked_range<size_t>& r, uint64_t acc) {
                     const uint64_t* p = reinterpret_cast<const uint64_t*>(src.data());
                     for (size_t i = r.begin(); i != r.end(); ++i) acc += p[i];
                     return acc;
                   },
                   [](uint64_t a, uint64_t b) { return a + b; });
  }
  return elapsed_ms(t0);
}

double memory_floor_ms(size_t read_bytes, size_t write_bytes) {
  copy_once_ms(read_bytes, write_bytes);  // warm: buffers faulted, threads started
  double best = HUGE_VAL;
  for (int k = 0; k < kFloorCopies; ++k)
    best = std::min(best, copy_once_ms(read_bytes, write_bytes));
  return best;
}

std::string machine_description() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) +
         " hardware threads, TBB uses " + std::to_string(tbb::info::default_concurrency());
}

}  // namespace lfapp::bench
