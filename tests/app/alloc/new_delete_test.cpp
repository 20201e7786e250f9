#define BOOST_TEST_MODULE new_delete
#include <boost/test/unit_test.hpp>

#include <cstdint>
#include <cstring>
#include <malloc.h>
#include <list>
#include <map>
#include <memory>
#include <new>
#include <random>
#include <string>
#include <thread>
#include <vector>

// operator new and delete on free lists (app/alloc/new_delete.cpp, linked into this
// test as into the programs): blocks are aligned and usable over their whole size,
// reused by size, freed by either form of delete and on other threads; the failure
// forms still fail.

BOOST_AUTO_TEST_CASE(BlocksAreAlignedAndWholeAndReusedBySize) {
  for (std::size_t n : {0u, 1u, 15u, 16u, 17u, 100u, 256u, 257u, 4096u, 1000000u}) {
    char* p = static_cast<char*>(::operator new(n));
    BOOST_TEST(reinterpret_cast<std::uintptr_t>(p) % alignof(std::max_align_t) == 0u, "size " << n);
    std::memset(p, 0x5a, n);
    const std::uintptr_t freed = reinterpret_cast<std::uintptr_t>(p);
    ::operator delete(p, n);
    char* q = static_cast<char*>(::operator new(n));
    if (n <= 256)
      BOOST_TEST(reinterpret_cast<std::uintptr_t>(q) == freed, "a freed block of size " << n << " is the next one of that size");
    std::memset(q, 0xa5, n);
    ::operator delete(q);  // unsized
  }
  // Sizes on different lists never share a block.
  void* small = ::operator new(16);
  void* large = ::operator new(32);
  BOOST_TEST(small != large);
  const std::uintptr_t freed_large = reinterpret_cast<std::uintptr_t>(large);
  ::operator delete(large);
  void* again = ::operator new(16);
  BOOST_TEST(reinterpret_cast<std::uintptr_t>(again) != freed_large);
  ::operator delete(again);
  ::operator delete(small);
}

BOOST_AUTO_TEST_CASE(ContainersWorkOnTheLists) {
  std::mt19937 rng(5);
  std::map<int, std::string> m;
  std::list<std::vector<int>> l;
  for (int i = 0; i < 200000; ++i) {
    const int k = static_cast<int>(rng() % 5000);
    if (rng() % 3) m[k] = std::string(rng() % 300, static_cast<char>('a' + k % 26));
    else m.erase(k);
    if (rng() % 2) l.push_back(std::vector<int>(rng() % 70, k));
    else if (!l.empty()) l.pop_front();
  }
  for (const auto& [k, v] : m)
    for (char ch : v) BOOST_TEST_REQUIRE(ch == static_cast<char>('a' + k % 26));
  for (const std::vector<int>& v : l)
    for (int x : v) BOOST_TEST_REQUIRE(x == v.front());
}

BOOST_AUTO_TEST_CASE(BlocksMayBeFreedOnAnotherThread) {
  std::vector<std::unique_ptr<std::string>> made;
  std::thread maker([&] {
    for (int i = 0; i < 10000; ++i) made.push_back(std::make_unique<std::string>(i % 200, 'x'));
  });
  maker.join();
  for (std::size_t i = 0; i < made.size(); ++i) BOOST_TEST_REQUIRE(made[i]->size() == i % 200);
  made.clear();  // freed here, onto this thread's lists
  std::vector<std::thread> threads;
  std::vector<std::size_t> sums(4);
  for (std::size_t t = 0; t < sums.size(); ++t)
    threads.emplace_back([&, t] {
      std::vector<std::unique_ptr<int[]>> v;
      for (int i = 0; i < 50000; ++i) v.push_back(std::make_unique<int[]>(1 + i % 60));
      for (auto& p : v) sums[t] += p[0] == 0;
    });
  for (std::thread& t : threads) t.join();
  for (std::size_t s : sums) BOOST_TEST(s == 50000u);  // make_unique value-initialises
}

BOOST_AUTO_TEST_CASE(FailuresStillFail) {
  // Sizes read at run time, so that the compiler cannot see them as impossible.
  volatile std::size_t near_max = SIZE_MAX - 8, half = SIZE_MAX / 2;
  BOOST_CHECK_THROW(static_cast<void>(::operator new(near_max)), std::bad_alloc);
  BOOST_CHECK_THROW(static_cast<void>(::operator new(half)), std::bad_alloc);
  BOOST_TEST(::operator new(near_max, std::nothrow) == nullptr);
  ::operator delete(nullptr);
  ::operator delete[](nullptr);
}

// A thread's lists go back to malloc when it ends: 40 short-lived threads, each leaving
// 20,000 small blocks on its lists (about 2.5 MB a thread), leave malloc's bytes in use
// (glibc's mallinfo2, all arenas) about where they were; kept, they would be 100 MB.
BOOST_AUTO_TEST_CASE(AnEndingThreadReturnsItsListsToMalloc) {
  const std::size_t before = mallinfo2().uordblks;
  for (int round = 0; round < 40; ++round) {
    std::thread t([] {
      std::vector<std::unique_ptr<char[]>> v;
      for (int i = 0; i < 20000; ++i) v.push_back(std::make_unique<char[]>(16 + i % 100));
    });  // the blocks are freed on the thread, onto its lists
    t.join();
  }
  const std::size_t after = mallinfo2().uordblks;
  BOOST_TEST(after < before + 20'000'000u, "in use before " << before << ", after " << after);
}

// Blocks made on short-lived threads and freed on this one (as a certified region's
// certifier threads hand over their results) do not pile up on this thread's lists:
// each list keeps a bounded number, the rest go back to malloc. 40 rounds of 20,000
// blocks of 64 bytes would keep 64 MB on one list; the bound keeps 2.6 MB.
BOOST_AUTO_TEST_CASE(BlocksFreedOnAnotherThreadDoNotPileUp) {
  const std::size_t before = mallinfo2().uordblks;
  for (int round = 0; round < 40; ++round) {
    std::vector<std::unique_ptr<char[]>> v;
    std::thread t([&v] {
      for (int i = 0; i < 20000; ++i) v.push_back(std::make_unique<char[]>(64));
    });
    t.join();
  }  // freed here, on this thread
  const std::size_t after = mallinfo2().uordblks;
  BOOST_TEST(after < before + 16'000'000u, "in use before " << before << ", after " << after);
}
