#pragma once
// Claims of a run on an output folder, so that two runs never write one folder's files
// at once: a rerun started while the first is still going, or two cluster tasks given
// the same shard, is refused at once instead of corrupting what the first one writes.
//
// A claim is flock(2) on a lock file in the folder, so the kernel releases it when the
// process ends, however it ends (SIGKILL included); a stale lock file is harmless. The
// lock files are never removed (removing a lock file races with a process that has just
// opened it) and are not outputs: a clean release leaves them empty.
//
//   DIR/.pushcert.lock                the folder: exclusive for a run that owns all of
//                                     it (batch without --shard, merge, map), shared by
//                                     the shards of a sharded batch
//   DIR/.pushcert-shard-K-of-N.lock   shard K of N: exclusive for the run doing it
//
// The exclusive holder of a lock file writes "<pid> <what>" into it, so that a refused
// run can name who holds it. Over NFS, Linux maps flock onto the server's byte-range
// locks, so claims hold between machines that share the folder that way too.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace pushcert {

/// One held flock on one lock file; released (and the file emptied, if exclusive) when
/// destroyed. Move-only. A child made by fork() shares the claim until it ends (the
/// descriptor is closed on exec, so programs it starts do not).
class OutputLock final {
 public:
  OutputLock(OutputLock&& other) noexcept;
  OutputLock& operator=(OutputLock&& other) noexcept;
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  ~OutputLock();

  /// Takes the lock on `file` (created, with its folder, if missing) without waiting:
  /// exclusive, writing `holder` ("<pid> <holder>") into the file, or shared (nothing
  /// written). Returns nullopt if another process holds it in a conflicting mode.
  /// Throws std::runtime_error naming the file if it cannot be created or locked for
  /// another reason.
  static std::optional<OutputLock> try_exclusive(const std::string& file, const std::string& holder);
  static std::optional<OutputLock> try_shared(const std::string& file);

 private:
  OutputLock(int fd, bool clear_on_release) : fd_(fd), clear_on_release_(clear_on_release) {}
  void release() noexcept;
  int fd_ = -1;
  bool clear_on_release_ = false;
};

/// A run's claims on its output folders, held together; `refusal` is empty when every
/// claim was taken, and otherwise the message for the user (naming the folder and the
/// holder's pid), with no claim held.
struct FolderClaim {
  std::vector<OutputLock> locks;
  std::string refusal;
};

/// The whole folder `dir` for one run (`what` says which: "batch", "merge", "map"):
/// refused while any other run holds it or any shard of it. Throws std::runtime_error if
/// a lock file cannot be made.
FolderClaim claim_folder(const std::string& dir, const std::string& what);

/// Shard `k` of `n` of `dir` for one run of `batch --shard k/n`: shares the folder with
/// the other shards of the same n, refused while a run owns the whole folder, while
/// another run does this shard, or while a shard of another split (another n, whose
/// parts overlap these) runs there. Throws std::runtime_error if a lock file cannot be
/// made.
FolderClaim claim_shard(const std::string& dir, std::size_t k, std::size_t n);

}  // namespace pushcert
