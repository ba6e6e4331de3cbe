#pragma once
// The SIMD targets every dispatched kernel is compiled for; included before
// any Highway header by each kernel file and by util/simd.cpp, so they all
// agree. Highway's default set minus SSSE3 (SSE4 covers the same machines
// better): baseline x86-64 (SSE2), SSE4, AVX2 and AVX-512.
#ifndef HWY_DISABLED_TARGETS
#define HWY_DISABLED_TARGETS HWY_SSSE3
#endif
