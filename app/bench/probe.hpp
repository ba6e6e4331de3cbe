#pragma once
// Measuring instruments of `lfview bench`: wall time, peak memory and the
// memory floor (a plain copy of the bytes an algorithm must read and write).
#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

namespace lfapp::bench {

using Clock = std::chrono::steady_clock;

inline double elapsed_ms(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

struct Timing {
  double median = 0, min = 0, max = 0;
  double spread_pct = 0;  // (max - min) / median, in percent
};
Timing summarize(std::vector<double> times_ms);

// Peak resident memory of one call. Method: write "5" to /proc/self/clear_refs
// (resets VmHWM to the current VmRSS), read VmRSS, run, read VmHWM: the peak
// is VmHWM - VmRSS before, i.e. what the call added at its highest point,
// whoever allocated it (threads, libraries, page cache of mmaps). Without
// clear_refs it falls back to the growth of VmHWM, a lower bound. Pixel
// buffers of 2 MiB and more are their own mappings (lf::PixelVector), so
// they always count; smaller ones may reuse freed heap memory and not count.
class PeakMemory {
 public:
  void start();
  double stop_mb();  // the peak since start(), in MiB
  static bool resettable();
  static const char* method();

 private:
  long rss0_kb_ = 0, hwm0_kb_ = 0;
};

// One multi-threaded plain copy that reads `read_bytes` and writes
// `write_bytes` (memcpy of the common part, memset or a summing read of the
// rest), timed, over buffers kept between calls and pre-faulted: one term of
// a floor that the speed rows interleave with the kernel they compare.
double copy_once_ms(size_t read_bytes, size_t write_bytes);
// The memory floor, a lower bound for any algorithm that must move those
// bytes, measured robustly: the minimum of kFloorCopies warm copies (one
// unmeasured copy first).
constexpr int kFloorCopies = 15;
double memory_floor_ms(size_t read_bytes, size_t write_bytes);

// "model name" of /proc/cpuinfo and the thread count TBB uses.
std::string machine_description();

}  // namespace lfapp::bench
