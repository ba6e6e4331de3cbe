#pragma once
// LFVIEW_THREADS=N caps the threads lfview computes with (oneTBB's parallelism).
// The ThreadSanitizer run sets it to 1 because libtbb is not instrumented
// (docs/sanitizers.md); users may set it to leave cores free.
#include <tbb/global_control.h>

#include <memory>

namespace lf {

// The limit LFVIEW_THREADS asks for, held while the returned object lives;
// null when the variable is unset or empty. Throws InputError unless it is 1..4096.
std::unique_ptr<tbb::global_control> thread_limit_from_environment();

}  // namespace lf
