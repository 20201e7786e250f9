// The program's operator new and delete on per-thread free lists: a freed block of at
// most 256 bytes is kept on its thread's list for its size (rounded up to 16 bytes) and
// handed out again by the next new of that size; larger blocks go to malloc and free.
// The exact computations and the JSON and report writers make and drop millions of
// small objects (CGAL's rational handles, vectors, strings), and a list's push and pop
// cost a fraction of malloc's. Lists are never returned to malloc: a thread keeps at most
// the small blocks it had in use at its peak.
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

struct Block {
  Block* next;
};

// Zero-initialised and trivially destructible: usable by the first allocation of the
// process and by the last deletes of static destruction.
thread_local Block* free_lists[kLists + 1];

inline void* from_lists(std::size_t n) {
  if (n > SIZE_MAX - kHeader) return nullptr;
  const std::size_t k = n == 0 ? 1 : (n + kStep - 1) / kStep;
  if (k <= kLists) {
    if (Block* b = free_lists[k]) {  // a payload; its header still names list k
      free_lists[k] = b->next;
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
  if (k == 0) {
    std::free(raw);
    return;
  }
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
