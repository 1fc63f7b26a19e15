// File helpers: outputs written so that no reader ever sees a partial file and nothing but the
// target is replaced; inputs read with errors that name the path.
//
// How an output path is treated (WriteFileAtomic, WriteOutput, AtomicWrite):
//   - no file yet or a regular file: written to `<file>.tmp.<pid>` beside it, then renamed over it;
//     the parent directory is created;
//   - a symbolic link: followed (to its final target, also a dangling one); the target is replaced
//     atomically, the link is kept;
//   - an existing character or block device or FIFO: opened and written directly (no temporary, no
//     rename: a device stays a device);
//   - a directory or a socket: IoError "PATH is a directory" / "... is a socket";
//   - `-`: standard output, for outputs that are one stream only (WriteOutput); elsewhere an IoError.
// Temporary files do not outlive their process: a failed write removes its own, and the next
// writer of a target removes `<target>.tmp.<pid>` files of processes that no longer run (one
// `warning:` line each). A process looks at each directory once, at its first write there (so that
// writing many files into one folder stays linear): what a later run left is found by a later run.
#pragma once

#include <string>

namespace ppc {

// Writes `bytes` to `path` as the header describes ("-" is refused: this output is not a stream).
void WriteFileAtomic(const std::string& path, const std::string& bytes);

// As WriteFileAtomic, but "-" writes the bytes to standard output (a CSV, a JSON, a summary).
void WriteOutput(const std::string& path, const std::string& bytes);

// True for "-", the name of standard output.
bool IsStdout(const std::string& path);

// One output written by temporary name (for writers that need a path, e.g. HDF5 and libtorch):
// the constructor resolves symlinks, refuses a directory, a socket, a device or FIFO (these
// writers need a regular file) and "-", creates the parent directory and removes stale
// temporaries; write to temp(), then Commit() renames it over target(). A write not committed
// (an exception) has its temporary removed by the destructor.
class AtomicWrite {
 public:
  explicit AtomicWrite(const std::string& path);
  ~AtomicWrite();
  AtomicWrite(const AtomicWrite&) = delete;
  AtomicWrite& operator=(const AtomicWrite&) = delete;

  const std::string& temp() const { return temp_; }
  const std::string& target() const { return target_; }  // the file replaced (symlinks resolved)
  // Renames temp() over target(); IoError naming both if that fails (the temporary is removed).
  void Commit();

 private:
  std::string path_, target_, temp_;
  bool committed_ = false;
};

// Reads a whole file; IoError naming the path if it is missing, a directory or unreadable.
std::string ReadFile(const std::string& path);

// IoError unless `path` names something that can be read as a file: "PATH is a directory; expected
// WHAT" or "no WHAT PATH". `what` is e.g. "a results CSV".
void CheckInputFile(const std::string& path, const std::string& what);

// Creates `dir` and its parents if needed; IoError if that fails or `dir` is a file.
void EnsureDirectory(const std::string& dir);

// The regular file that writing `path` replaces: `path` with symbolic links followed (at most 40).
std::string FollowSymlinks(const std::string& path);

// Removes `<path>.tmp.<pid>` files beside `path` whose process no longer runs, with a `warning:`
// line each; temporaries of running processes (this one included) are left alone.
void RemoveStaleTemps(const std::string& path);

// `<path>.tmp.<pid>`: the temporary sibling of `path` unique to this process.
std::string TempPathFor(const std::string& path);

}  // namespace ppc
