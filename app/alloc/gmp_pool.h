#pragma once
// GMP's memory on per-thread free lists.

namespace pushcert::cli {

/// Makes GMP (and everything built on it: CGAL's rationals, MPFR) allocate the limbs of
/// its numbers from per-thread lists of freed blocks, one list per size up to 512 bytes,
/// falling back to GMP's previous functions for other sizes and empty lists. Exact
/// computations create and destroy millions of small numbers, and a list's push and pop
/// cost a fraction of malloc and free. Blocks on the lists are kept for reuse, never
/// returned. Memory that GMP allocated before the call is freed correctly afterwards
/// (each block on a list is a malloc'd block of at least its list's size). Call once,
/// first thing in main, before any thread starts. Does nothing in a build with
/// PUSHCERT_FREE_LISTS off (sanitizers).
void use_gmp_pool();

}  // namespace pushcert::cli
