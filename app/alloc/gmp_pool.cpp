#include "app/alloc/gmp_pool.h"

#include <gmp.h>

#include <cstddef>
#include <cstring>

namespace pushcert::cli {

namespace {

// Sizes are what GMP asks for: limb counts times 8 bytes, a few other sizes for strings.
constexpr std::size_t kGranule = 8;
constexpr std::size_t kLists = 64;  // 8, 16, ..., 512 bytes
// Blocks per list; the others go back to GMP's previous functions, so that numbers made
// on one thread and cleared on another do not pile up on the clearing thread's lists.
constexpr std::size_t kMaxListed = 1 << 13;

struct Block {
  Block* next;
};

// Trivially destructible, so that numbers freed during static destruction still find
// their list.
thread_local Block* free_lists[kLists + 1];
thread_local std::size_t listed[kLists + 1];  // the length of each list

void* (*previous_allocate)(std::size_t);
void* (*previous_reallocate)(void*, std::size_t, std::size_t);
void (*previous_free)(void*, std::size_t);

// The list for blocks of exactly n bytes, or kLists + 1 (none).
inline std::size_t list_of(std::size_t n) {
  return (n % kGranule == 0 && n != 0 && n <= kLists * kGranule) ? n / kGranule : kLists + 1;
}

void* allocate(std::size_t n) {
  const std::size_t k = list_of(n);
  if (k <= kLists) {
    if (Block* b = free_lists[k]) {
      free_lists[k] = b->next;
      --listed[k];
      return b;
    }
  }
  return previous_allocate(n);
}

// Returns the thread's lists to GMP's previous functions when the thread ends (a
// short-lived thread would otherwise leak its blocks), a separate object so that the
// lists stay trivially destructible.
struct Drain {
  ~Drain() {
    for (std::size_t k = 1; k <= kLists; ++k)
      while (Block* b = free_lists[k]) {
        free_lists[k] = b->next;
        previous_free(b, k * kGranule);
      }
    for (std::size_t& n : listed) n = 0;
  }
};
thread_local bool drain_armed = false;

void arm_drain() {
  static thread_local Drain drain;
  (void)drain;
  drain_armed = true;
}

void release(void* p, std::size_t n) {
  const std::size_t k = list_of(n);
  if (k > kLists || p == nullptr || listed[k] >= kMaxListed) {
    previous_free(p, n);
    return;
  }
  if (!drain_armed) arm_drain();
  ++listed[k];
  Block* b = static_cast<Block*>(p);
  b->next = free_lists[k];
  free_lists[k] = b;
}

void* reallocate(void* p, std::size_t old_size, std::size_t new_size) {
  const std::size_t from = list_of(old_size), to = list_of(new_size);
  if (from == to && from <= kLists) return p;
  if (from > kLists && to > kLists) return previous_reallocate(p, old_size, new_size);
  void* q = allocate(new_size);
  std::memcpy(q, p, old_size < new_size ? old_size : new_size);
  release(p, old_size);
  return q;
}

}  // namespace

void use_gmp_pool() {
#ifdef PUSHCERT_NO_FREE_LISTS
  return;  // a sanitizer build: GMP keeps its own functions
#endif
  mp_get_memory_functions(&previous_allocate, &previous_reallocate, &previous_free);
  mp_set_memory_functions(allocate, reallocate, release);
}

}  // namespace pushcert::cli
