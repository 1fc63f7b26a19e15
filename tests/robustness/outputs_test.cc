// Output paths (core/util/fs.h): regular files by temporary name and rename, "-" as standard
// output, devices and FIFOs written in place, directories and sockets refused, symlinks written
// through, and no temporary file outliving its process. Every special file is made under a
// temporary directory (never the machine's /dev/null).
#include "core/model/checkpoint.h"  // first: libtorch brings glog's CHECK, catch.hpp replaces it

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <future>
#include <sstream>

#include "core/io/bop/results_csv.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "core/util/logging.h"
#include "tests/robustness/robustness_support.h"
#include "tests/support/log_capture.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {
namespace fs = std::filesystem;
using testing::WriteBytes;

// The entries of `dir` (names only).
std::vector<std::string> Entries(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The pid of a process that has exited (and been reaped): no process runs with it now.
long DeadPid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

TEST_CASE("Outputs.RegularFileReplacedWithoutTemporaries", "[robustness]") {
  testing::TempDir dir;
  WriteFileAtomic(dir.File("sub/a.json"), "old");
  WriteFileAtomic(dir.File("sub/a.json"), "new");
  CHECK(ReadFile(dir.File("sub/a.json")) == "new");
  CHECK(Entries(dir.File("sub")) == std::vector<std::string>{"a.json"});
}

TEST_CASE("Outputs.DashIsStandardOutputForStreams", "[robustness]") {
  testing::TempDir dir;
  REQUIRE_THROWS_WITH(WriteFileAtomic("-", "x"), Catch::Contains("standard output") && Catch::Contains("file name"));
  // Standard output redirected to a file for the call.
  fflush(stdout);
  const int saved = ::dup(1);
  const int fd = ::open(dir.File("stdout.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ::dup2(fd, 1);
  WriteResultsCsv({}, "-");
  fflush(stdout);
  ::dup2(saved, 1);
  ::close(fd);
  ::close(saved);
  CHECK(ReadFile(dir.File("stdout.txt")) == "scene_id,im_id,obj_id,score,R,t,time\n");
  CHECK_FALSE(fs::exists("-"));
}

TEST_CASE("Outputs.FifoWrittenInPlace", "[robustness]") {
  testing::TempDir dir;
  const std::string fifo = dir.File("out.fifo");
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  std::future<std::string> reader = std::async(std::launch::async, [fifo] { return ReadFile(fifo); });
  WriteFileAtomic(fifo, "through the pipe\n");
  CHECK(reader.get() == "through the pipe\n");
  CHECK(fs::is_fifo(fifo));
  CHECK(Entries(dir.path()) == std::vector<std::string>{"out.fifo"});
  // A pipe reached through /dev/fd (as /dev/stdout is, when standard output is a pipe).
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  WriteOutput("/dev/fd/" + std::to_string(fds[1]), "via /dev/fd\n");
  ::close(fds[1]);
  char buffer[64] = {};
  CHECK(std::string(buffer, ::read(fds[0], buffer, sizeof(buffer))) == "via /dev/fd\n");
  ::close(fds[0]);
}

TEST_CASE("Outputs.DeviceNodeStaysADevice", "[robustness]") {
  testing::TempDir dir;
  const std::string node = dir.File("null_device");
  // A character device node with /dev/null's numbers (1, 3), made here: needs root (CAP_MKNOD).
  if (::mknod(node.c_str(), S_IFCHR | 0666, ::makedev(1, 3)) != 0) {
    WARN("mknod not permitted here (not root?): device case not run");
    return;
  }
  WriteFileAtomic(node, "discarded");
  WriteOutput(node, "discarded too");
  CHECK(fs::is_character_file(node));
  CHECK(Entries(dir.path()) == std::vector<std::string>{"null_device"});
  // Writers that need a regular file (HDF5, libtorch) refuse it rather than replace it.
  REQUIRE_THROWS_WITH(AtomicWrite(node), Catch::Contains("device or FIFO") && Catch::Contains("regular file"));
  CHECK(fs::is_character_file(node));
}

TEST_CASE("Outputs.DirectoryAndSocketRefused", "[robustness]") {
  testing::TempDir dir;
  EnsureDirectory(dir.File("taken"));
  REQUIRE_THROWS_WITH(WriteFileAtomic(dir.File("taken"), "x"), Catch::Contains("taken is a directory"));
  REQUIRE_THROWS_AS(WriteResultsCsv({}, dir.File("taken")), IoError);
  CHECK(Entries(dir.path()) == std::vector<std::string>{"taken"});  // no NAME.tmp.PID left
  CHECK(Entries(dir.File("taken")).empty());
  const std::string socket_path = dir.File("s.sock");
  const int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::snprintf(address.sun_path, sizeof(address.sun_path), "%s", socket_path.c_str());
  REQUIRE(::bind(s, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0);
  REQUIRE_THROWS_WITH(WriteFileAtomic(socket_path, "x"), Catch::Contains("is a socket"));
  ::close(s);
  CHECK(fs::is_socket(socket_path));
}

TEST_CASE("Outputs.SymlinkWrittenThrough", "[robustness]") {
  testing::TempDir dir;
  EnsureDirectory(dir.File("real"));
  WriteFileAtomic(dir.File("real/target.csv"), "old");
  fs::create_symlink("real/target.csv", dir.File("link.csv"));      // relative
  fs::create_symlink(dir.File("link.csv"), dir.File("link2.csv"));  // a chain, absolute
  WriteFileAtomic(dir.File("link2.csv"), "new");
  CHECK(fs::is_symlink(dir.File("link.csv")));
  CHECK(fs::is_symlink(dir.File("link2.csv")));
  CHECK(ReadFile(dir.File("real/target.csv")) == "new");
  CHECK(Entries(dir.File("real")) == std::vector<std::string>{"target.csv"});
  // A dangling link: its target is created, the link kept.
  fs::create_symlink("real/later.csv", dir.File("dangling.csv"));
  WriteFileAtomic(dir.File("dangling.csv"), "made");
  CHECK(fs::is_symlink(dir.File("dangling.csv")));
  CHECK(ReadFile(dir.File("real/later.csv")) == "made");
  // A link to a directory is refused like the directory.
  fs::create_directory_symlink("real", dir.File("dirlink"));
  REQUIRE_THROWS_WITH(WriteFileAtomic(dir.File("dirlink"), "x"), Catch::Contains("is a directory"));
}

TEST_CASE("Outputs.StaleTemporariesOfDeadProcessesRemoved", "[robustness]") {
  testing::TempDir dir;
  const long dead = DeadPid(), alive = ::getppid();
  const std::string stale = dir.File("out.json.tmp." + std::to_string(dead));
  const std::string busy = dir.File("out.json.tmp." + std::to_string(alive));
  const std::string other = dir.File("other.json.tmp." + std::to_string(dead));
  for (const std::string& p : {stale, busy, other}) WriteBytes(p, "partial");
  testing::LogCapture warnings;
  WriteFileAtomic(dir.File("out.json"), "{}");
  CHECK_FALSE(fs::exists(stale));
  CHECK(fs::exists(busy));   // its process runs: perhaps a writer of its own
  CHECK(fs::exists(other));  // another target's: removed by that target's next writer
  CHECK_THAT(warnings.text(), Catch::Contains("warning") && Catch::Contains(stale) &&
                                  Catch::Contains("process " + std::to_string(dead)));
}

TEST_CASE("Outputs.UncommittedWriteLeavesNothing", "[robustness]") {
  testing::TempDir dir;
  {
    AtomicWrite write(dir.File("shard_000000.h5"));
    WriteBytes(write.temp(), "half a shard");
    // no Commit(): an exception between writing and renaming
  }
  CHECK(Entries(dir.path()).empty());
}

TEST_CASE("Outputs.KilledCheckpointWriteIsNotKept", "[robustness]") {
  testing::TempDir dir;
  CriticOptions o;
  o.input_size = 64, o.width = 0.125, o.fc_hidden = 8;
  Critic critic(o);
  const auto state = [&o](int64_t epoch) {
    return CheckpointState{epoch, 10 * epoch, "rng", "cfg", o.Patches(1.2, 512)};
  };
  SaveCheckpoint(dir.File("first/last.pt"), critic, nullptr, state(3));
  // A run killed while writing its next checkpoint left a partial temporary beside last.pt; this
  // process has not written into that folder yet, as a new run would not have.
  const std::string last = dir.File("checkpoints/last.pt");
  EnsureDirectory(dir.File("checkpoints"));
  fs::rename(dir.File("first/last.pt"), last);
  const std::string partial = last + ".tmp." + std::to_string(DeadPid());
  WriteBytes(partial, ReadFile(last).substr(0, 1000));
  CHECK(LoadCheckpoint(last, critic, nullptr).epoch == 3);  // the finished one is what a resume sees
  SaveCheckpoint(last, critic, nullptr, state(4));
  CHECK(Entries(dir.File("checkpoints")) == std::vector<std::string>{"last.pt"});
  CHECK(LoadCheckpoint(last, critic, nullptr).epoch == 4);
}

}  // namespace
}  // namespace ppc
