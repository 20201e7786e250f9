#pragma once
// The process's heap on transparent huge pages.

namespace pushcert::cli {

/// Sets up malloc so that the heap grows in large steps (and keeps what it frees) and
/// asks the kernel to back it with transparent huge pages, where the kernel offers them
/// on request ("madvise" mode). Large inputs are dominated by first touches of fresh
/// memory: on a virtual machine a 4 KiB page fault costs about 10 microseconds, so a
/// 10^5-vertex case spends more time faulting than computing; one 2 MiB fault replaces
/// 512 of them. Call once, first thing in main. Failures (no huge pages, no sbrk heap)
/// leave ordinary pages and change nothing else.
void use_large_pages();

}  // namespace pushcert::cli
