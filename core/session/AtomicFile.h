#pragma once
// Saves that leave nothing behind (POSIX).
//
// writeFileAtomically(path, content) (declared in PoseCsv.h, defined here) writes
// `content` to a temporary file `.<name>.<random>.tmp` in the target's folder, created
// with O_CREAT | O_EXCL | O_NOFOLLOW (a planted file or symlink at that name is never
// followed or reused), fsyncs it, renames it over the target and fsyncs the folder. While it
// writes, it holds the target's lock (FileLock); a writer in another process gets "in use by
// another process". With the lock held, stale temporaries of a killed save
// (`.<name>.*.tmp`) are removed. Every failure path removes its temporary file.
//
// Targets that are not regular files:
//   - a symbolic link is refused (replacing it would turn it into a regular file, writing
//     through it would let whoever planted it choose the file overwritten), except a link
//     that ends at a character device or a FIFO (/dev/stdout -> /proc/self/fd/1);
//   - a character device or a FIFO (/dev/null, /dev/stdout, a pipe) is written through, with
//     no temporary file: there is nothing to keep atomic, and replacing a device node by a
//     regular file (the old behaviour, as root) breaks the system;
//   - a folder, a block device or a socket is refused.

#include "base/Status.h"

#include <memory>
#include <string>

namespace hew::session {

// An advisory lock (flock) on `<folder>/.<name>.lock` for the file `target`. Exclusive
// between processes; re-entrant within one process (the same target may be locked by a
// command for its whole load-modify-save and again by the save itself). The lock file
// holds the owner's pid and is removed when the last holder releases it.
class FileLock {
 public:
  // Never blocks: another process holding the lock gives an IoError "'<target>' is in use
  // by another process (pid N): ...".
  static Expected<FileLock> acquire(const std::string& target);
  FileLock(FileLock&&) noexcept = default;
  FileLock& operator=(FileLock&& other) noexcept;
  ~FileLock();

  struct Held;

 private:
  FileLock() = default;
  std::shared_ptr<Held> held_;
};

// The name of the lock file of `target` (`<folder>/.<name>.lock`).
std::string lockPathFor(const std::string& target);

// Removes `.<name>.*.tmp` regular files next to `target` left by a killed save, unless
// another process holds the target's lock (then nothing is removed). Returns how many were
// removed.
int removeStaleTemporaries(const std::string& target);

namespace detail {
// Tests only: replaces rename(2) in writeFileAtomically (to make it fail); returns the old one.
using RenameFunction = int (*)(const char* from, const char* to);
RenameFunction setRenameForTest(RenameFunction f);
}  // namespace detail

}  // namespace hew::session
