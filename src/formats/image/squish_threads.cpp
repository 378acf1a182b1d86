#include "formats/image/squish_threads.h"

#include <dlfcn.h>

namespace lx::image {

bool set_squish_threads(int n) {
  // Looked up at run time: libgomp comes in as libsquish's dependency, and
  // naming it at link time would tie lxengine to one OpenMP runtime.
  using SetThreads = void (*)(int);
  auto fn = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "omp_set_num_threads"));
  if (!fn) return false;
  fn(n);
  return true;
}

}  // namespace lx::image
