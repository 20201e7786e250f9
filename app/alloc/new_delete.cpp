// The program's operator new and delete on per-thread free lists: a freed block of at
// most 256 bytes is kept on its thread's list for its size (rounded up to 16 bytes) and
// handed out again by the next new of that size; larger blocks go to malloc and free.
// The exact computations and the JSON and report writers make and drop millions of
// small objects (CGAL's rational handles, vectors, strings), and a list's push and pop
// cost a fraction of malloc's. Each list holds at most kMaxListed blocks, the others go
// back to malloc: blocks made on one thread and freed on another (a certified region's
// certifier threads hand their results to the thread that asked) would otherwise pile
// up on the freeing thread's lists without end (a batch over certified regions grew by
// 6 MB a part). When a thread ends, its lists go back to malloc too.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

namespace {

// Every block carries a 16-byte header holding its list (0: not from a list), so that
// unsized deletes find it and the memory after it keeps malloc's 16-byte alignment.
constexpr std::size_t kHeader = 16;
constexpr std::size_t kStep = 16;
constexpr std::size_t kLists = 16;  // payloads of 16, 32, ..., 256 bytes
constexpr std::size_t kMaxListed = 1 << 15;  // blocks per list: at most 8 MB in all a thread

struct Block {
  Block* next;
};

// Zero-initialised and trivially destructible: usable by the first allocation of the
// process and by the last deletes of static destruction.
thread_local Block* free_lists[kLists + 1];
thread_local std::size_t listed[kLists + 1];  // the length of each list

// Returns the thread's lists to malloc when the thread ends. A separate object, so that
// the lists stay trivially destructible: a delete after it ran (in the main thread's
// static destruction) starts a new list, which the process's end reclaims.
struct Drain {
  ~Drain() {
    for (std::size_t k = 1; k <= kLists; ++k)
      while (Block* b = free_lists[k]) {
        free_lists[k] = b->next;
        std::free(reinterpret_cast<char*>(b) - kHeader);
      }
    for (std::size_t& n : listed) n = 0;
  }
};
thread_local bool drain_armed = false;  // trivial: a plain load on the hot path

inline void arm_drain() {
  static thread_local Drain drain;  // constructed, and its destructor registered, once per thread
  (void)drain;
  drain_armed = true;
}

inline void* from_lists(std::size_t n) {
  if (n > SIZE_MAX - kHeader) return nullptr;
  const std::size_t k = n == 0 ? 1 : (n + kStep - 1) / kStep;
  if (k <= kLists) {
    if (Block* b = free_lists[k]) {  // a payload; its header still names list k
      free_lists[k] = b->next;
      --listed[k];
      return b;
    }
    char* raw = static_cast<char*>(std::malloc(kHeader + k * kStep));
    if (!raw) return nullptr;
    *reinterpret_cast<std::size_t*>(raw) = k;
    return raw + kHeader;
  }
  char* raw = static_cast<char*>(std::malloc(kHeader + n));
  if (!raw) return nullptr;
  *reinterpret_cast<std::size_t*>(raw) = 0;
  return raw + kHeader;
}

inline void to_lists(void* p) {
  if (!p) return;
  char* raw = static_cast<char*>(p) - kHeader;
  const std::size_t k = *reinterpret_cast<std::size_t*>(raw);
  if (k == 0 || listed[k] >= kMaxListed) {
    std::free(raw);
    return;
  }
  if (!drain_armed) arm_drain();
  ++listed[k];
  Block* b = static_cast<Block*>(p);  // the link lives in the payload, the header stays
  b->next = free_lists[k];
  free_lists[k] = b;
}

inline void* must_allocate(std::size_t n) {
  for (;;) {
    if (void* p = from_lists(n)) return p;
    std::new_handler h = std::get_new_handler();
    if (!h) throw std::bad_alloc();
    h();
  }
}

}  // namespace

void* operator new(std::size_t n) { return must_allocate(n); }
void* operator new[](std::size_t n) { return must_allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return from_lists(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return from_lists(n); }
void operator delete(void* p) noexcept { to_lists(p); }
void operator delete[](void* p) noexcept { to_lists(p); }
void operator delete(void* p, std::size_t) noexcept { to_lists(p); }
void operator delete[](void* p, std::size_t) noexcept { to_lists(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { to_lists(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { to_lists(p); }
