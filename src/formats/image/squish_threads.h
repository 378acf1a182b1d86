// Debian's libsquish runs CompressImage / DecompressImage on OpenMP threads.
// On a small, shared machine the thread pool's spin-waiting costs more than
// it gains for small images, and benchmarks against squish must run it on
// one thread to be a fair single-thread comparison.
#pragma once

namespace lx::image {

// Sets the OpenMP thread count for squish calls made from this thread.
// Returns false when no OpenMP runtime is loaded (a squish built without
// it, which is single-threaded anyway).
bool set_squish_threads(int n);

}  // namespace lx::image
