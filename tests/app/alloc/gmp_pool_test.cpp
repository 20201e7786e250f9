#define BOOST_TEST_MODULE gmp_pool
#include <boost/test/unit_test.hpp>

#include <gmp.h>

#include <cstdint>
#include <cstring>
#include <malloc.h>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "app/alloc/gmp_pool.h"

// The free lists under GMP: blocks are reused by size, resizing keeps the contents,
// sizes without a list go to GMP's previous functions, blocks move between threads, and
// numbers computed with the lists equal those computed without them.

namespace {

using Allocate = void* (*)(std::size_t);
using Reallocate = void* (*)(void*, std::size_t, std::size_t);
using Free = void (*)(void*, std::size_t);

struct Functions {
  Allocate allocate;
  Reallocate reallocate;
  Free release;
};

Functions current() {
  Functions f{};
  mp_get_memory_functions(&f.allocate, &f.reallocate, &f.release);
  return f;
}

// Installed once for the whole test program (as main does), after the reference
// values below were computed with GMP's own functions.
struct Installed {
  Functions before, after;
  std::string reference;
  Installed();
};

// A long seeded computation printed in base 10: sums, products and quotients of
// rationals, whose numerators and denominators grow through every list size and beyond.
std::string computation(unsigned seed) {
  std::mt19937_64 rng(seed);
  mpq_t acc, term;
  mpq_init(acc);
  mpq_init(term);
  std::string out;
  for (int i = 0; i < 3000; ++i) {
    mpq_set_si(term, static_cast<long>(rng() % 2001) - 1000, 1 + rng() % 997);
    mpq_canonicalize(term);
    switch (rng() % 3) {
      case 0: mpq_add(acc, acc, term); break;
      case 1: if (mpq_sgn(term) != 0) mpq_mul(acc, acc, term); break;
      default: if (mpq_sgn(term) != 0) mpq_div(acc, acc, term); break;
    }
    if (mpz_sizeinbase(mpq_numref(acc), 2) > 20000) mpq_set_ui(acc, 1, 3);
    if (i % 500 == 0) {
      char* s = mpq_get_str(nullptr, 10, acc);
      out += s;
      out += '\n';
      current().release(s, std::strlen(s) + 1);
    }
  }
  mpq_clear(acc);
  mpq_clear(term);
  return out;
}

Installed::Installed() {
  before = current();
  reference = computation(7);
  pushcert::cli::use_gmp_pool();
  after = current();
}

Installed& installed() {
  static Installed i;
  return i;
}

}  // namespace

BOOST_AUTO_TEST_CASE(TheListsReplaceGmpsFunctions) {
  const Installed& i = installed();
  BOOST_TEST(i.after.allocate != i.before.allocate);
  BOOST_TEST(i.after.reallocate != i.before.reallocate);
  BOOST_TEST(i.after.release != i.before.release);
}

BOOST_AUTO_TEST_CASE(AFreedBlockIsReusedForItsSizeOnly) {
  const Functions f = installed().after;
  for (std::size_t n : {8u, 16u, 24u, 256u, 512u}) {
    void* p = f.allocate(n);
    std::memset(p, 0xab, n);
    f.release(p, n);
    void* same = f.allocate(n);
    BOOST_TEST(same == p, "size " << n);
    void* other = f.allocate(n + 8);  // another list: not this block
    BOOST_TEST(other != p);
    f.release(other, n + 8);
    f.release(same, n);
  }
}

BOOST_AUTO_TEST_CASE(SizesWithoutAListAreNotKept) {
  const Functions f = installed().after;
  // Odd sizes (strings) and sizes beyond the largest list go to malloc and free; a
  // freed one must not come back from a list of another size.
  for (std::size_t n : {1u, 13u, 520u, 4096u, 100000u}) {
    char* p = static_cast<char*>(f.allocate(n));
    std::memset(p, 1, n);
    f.release(p, n);
  }
  void* small = f.allocate(8);
  void* big = f.allocate(100000);
  BOOST_TEST(small != big);
  std::memset(big, 2, 100000);
  f.release(big, 100000);
  f.release(small, 8);
}

BOOST_AUTO_TEST_CASE(ResizingKeepsTheContents) {
  const Functions f = installed().after;
  std::mt19937 rng(3);
  for (int round = 0; round < 2000; ++round) {
    const std::size_t from = 8 * (1 + rng() % 80), to = 8 * (1 + rng() % 80);  // within and beyond the lists
    unsigned char* p = static_cast<unsigned char*>(f.allocate(from));
    for (std::size_t k = 0; k < from; ++k) p[k] = static_cast<unsigned char>(k * 31 + round);
    unsigned char* q = static_cast<unsigned char*>(f.reallocate(p, from, to));
    bool same = true;
    for (std::size_t k = 0; k < std::min(from, to); ++k) same = same && q[k] == static_cast<unsigned char>(k * 31 + round);
    BOOST_TEST_REQUIRE(same, "resize " << from << " -> " << to);
    std::memset(q, 0, to);  // the whole new size is usable
    f.release(q, to);
  }
}

BOOST_AUTO_TEST_CASE(NumbersAreTheSameWithTheLists) {
  const Installed& i = installed();
  BOOST_TEST(computation(7) == i.reference);
  BOOST_TEST(computation(7) == i.reference);  // now from blocks the first run freed
}

BOOST_AUTO_TEST_CASE(BlocksMayBeFreedOnAnotherThread) {
  const std::string expected = installed().reference;
  // Numbers made on worker threads and cleared on the main thread, and the reverse,
  // while every thread computes.
  std::vector<mpz_t*> made(64);
  std::thread maker([&] {
    for (mpz_t*& z : made) {
      z = new mpz_t[1];
      mpz_init_set_ui(*z, 12345);
      mpz_mul_2exp(*z, *z, 1000);
    }
  });
  maker.join();
  for (mpz_t* z : made) {
    BOOST_TEST(mpz_sizeinbase(*z, 2) == 1014u);
    mpz_clear(*z);
    delete[] z;
  }
  std::vector<std::string> results(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < results.size(); ++t) threads.emplace_back([&, t] { results[t] = computation(7); });
  for (std::thread& t : threads) t.join();
  for (const std::string& r : results) BOOST_TEST(r == expected);
}

// A thread's lists go back to GMP's previous functions when it ends: 40 short-lived
// threads each clearing 20,000 numbers of 4 limbs onto its lists leave malloc's bytes in
// use (mallinfo2, all arenas) about where they were; kept, they would be 25 MB.
BOOST_AUTO_TEST_CASE(AnEndingThreadReturnsItsListsToGmp) {
  installed();
  const std::size_t before = mallinfo2().uordblks;
  for (int round = 0; round < 40; ++round) {
    std::thread t([] {
      std::vector<mpz_t> v(20000);
      for (mpz_t& z : v) {
        mpz_init_set_ui(z, 3);
        mpz_mul_2exp(z, z, 200);  // 4 limbs: a block of 32 bytes, on a list
      }
      for (mpz_t& z : v) mpz_clear(z);
    });
    t.join();
  }
  const std::size_t after = mallinfo2().uordblks;
  BOOST_TEST(after < before + 8'000'000u, "in use before " << before << ", after " << after);
}
