#include "app/large_pages.h"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>

namespace pushcert::cli {

void use_large_pages() {
  // Every allocation from the main heap (none mapped apart), the heap grown 256 MiB at
  // a time and never trimmed: one region to advise, and freed memory is reused rather
  // than returned and faulted in again. The reservation is virtual: untouched pages
  // cost nothing.
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 256 << 20);
  // More than the heap that static initialisation left has room for: malloc grows the
  // heap now, by the pad.
  void* first = std::malloc(std::size_t{1} << 20);
  if (!first) return;
  const std::uintptr_t huge = std::uintptr_t{2} << 20;
  const std::uintptr_t from = (reinterpret_cast<std::uintptr_t>(first) + huge - 1) & ~(huge - 1);
  const std::uintptr_t to = reinterpret_cast<std::uintptr_t>(sbrk(0)) & ~(huge - 1);
  if (to > from) madvise(reinterpret_cast<void*>(from), to - from, MADV_HUGEPAGE);
  std::free(first);
}

}  // namespace pushcert::cli
