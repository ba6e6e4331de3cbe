#include "lfview/util/thread_limit.hpp"

#include <charconv>
#include <cstdlib>
#include <cstring>
#include <string>

#include "lfview/util/error.hpp"

namespace lf {

std::unique_ptr<tbb::global_control> thread_limit(int n) {
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                               static_cast<size_t>(n));
}

std::unique_ptr<tbb::global_control> thread_limit_from_environment() {
  const char* text = std::getenv("LFVIEW_THREADS");
  if (!text || !*text) return nullptr;
  int n = 0;
  const char* end = text + std::strlen(text);
  const auto [ptr, ec] = std::from_chars(text, end, n);
  if (ec != std::errc() || ptr != end || n < 1 || n > kMaxThreads)
    throw InputError(std::string("LFVIEW_THREADS is '") + text + "': must be a whole number 1.." +
                     std::to_string(kMaxThreads));
  return thread_limit(n);
}

}  // namespace lf
