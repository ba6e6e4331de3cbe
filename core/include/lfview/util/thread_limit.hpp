#pragma once
// How many threads lfview computes with (oneTBB's parallelism): `--threads N`
// on every command, or LFVIEW_THREADS=N. The ThreadSanitizer run sets the
// variable to 1 because libtbb is not instrumented (docs/sanitizers.md); users
// may set either to leave cores free or to compare 1 with 2 cores. While both
// are held, oneTBB uses the smaller.
#include <tbb/global_control.h>

#include <memory>

namespace lf {

inline constexpr int kMaxThreads = 4096;  // the largest N either accepts

// At most n threads (1..kMaxThreads) while the returned object lives.
std::unique_ptr<tbb::global_control> thread_limit(int n);

// The limit LFVIEW_THREADS asks for, held while the returned object lives;
// null when the variable is unset or empty. Throws InputError unless it is 1..kMaxThreads.
std::unique_ptr<tbb::global_control> thread_limit_from_environment();

}  // namespace lf
