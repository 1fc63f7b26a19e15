#include "core/util/fs.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "core/util/errors.h"
#include "core/util/logging.h"

namespace ppc {
namespace fs = std::filesystem;
namespace {

fs::file_type TypeOf(const std::string& path) {
  std::error_code ec;
  const fs::file_status s = fs::status(path, ec);
  return ec ? fs::file_type::not_found : s.type();
}

// IoError for what cannot be replaced by a file: a directory, a socket.
void RefuseNonFile(const std::string& path, fs::file_type type) {
  if (type == fs::file_type::directory) throw IoError(path + " is a directory; expected a file name for this output");
  if (type == fs::file_type::socket) throw IoError(path + " is a socket; ppc cannot write its output there");
}

bool IsDeviceOrFifo(fs::file_type type) {
  return type == fs::file_type::character || type == fs::file_type::block || type == fs::file_type::fifo;
}

// Writes to an existing device or FIFO in place: no temporary, nothing replaced.
void WriteDirect(const std::string& path, const std::string& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) throw IoError("cannot open " + path + " for writing: " + std::strerror(errno));
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      throw IoError("failed writing " + path + ": " + why);
    }
    done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0) throw IoError("failed writing " + path + ": " + std::strerror(errno));
}

void WriteStdout(const std::string& bytes) {
  std::fwrite(bytes.data(), 1, bytes.size(), stdout);
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) throw IoError("failed writing to standard output");
}

// True unless kill(pid, 0) says that no such process exists.
bool ProcessRuns(long pid) {
  if (pid <= 0 || pid > 1L << 30) return false;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH;
}

// The pid of "<base>.tmp.<digits>", else -1; `base` gets the name without the suffix.
long TempPid(const std::string& name, std::string* base) {
  const size_t at = name.rfind(".tmp.");
  if (at == std::string::npos || at == 0 || at + 5 >= name.size() || name.size() - at > 5 + 10) return -1;
  for (size_t i = at + 5; i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9') return -1;
  }
  *base = name.substr(0, at);
  return std::stol(name.substr(at + 5));
}

// Temporaries seen in each directory, by target name: each directory is listed once per process
// (at its first write), so that writing many files into one folder stays linear.
class StaleTemps {
 public:
  void Remove(const fs::path& target) {
    const std::string dir = target.parent_path().empty() ? "." : target.parent_path().string();
    std::lock_guard<std::mutex> lock(mutex_);
    if (!listed_.count(dir)) List(dir);
    const std::string name = target.filename().string();
    const auto range = temps_.equal_range(dir + "/" + name);
    for (auto it = range.first; it != range.second; ++it) {
      std::error_code ec;
      if (fs::remove(it->second.path, ec)) {
        PPC_LOG_WARN("removed {}, a temporary file left by process {} (no longer running) while writing {}",
                     it->second.path, it->second.pid, target.string());
      }
    }
    temps_.erase(range.first, range.second);
  }

 private:
  struct Temp {
    std::string path;
    long pid;
  };
  void List(const std::string& dir) {
    listed_.insert(dir);
    std::error_code ec;
    fs::directory_iterator it(dir, ec), end;
    for (; !ec && it != end; it.increment(ec)) {
      std::string base;
      const long pid = TempPid(it->path().filename().string(), &base);
      if (pid < 0 || pid == ::getpid() || ProcessRuns(pid)) continue;
      std::error_code type_ec;
      if (!it->is_regular_file(type_ec)) continue;
      temps_.emplace(dir + "/" + base, Temp{it->path().string(), pid});
    }
  }
  std::mutex mutex_;
  std::set<std::string> listed_;
  std::multimap<std::string, Temp> temps_;
};

StaleTemps& GlobalStaleTemps() {
  static StaleTemps temps;
  return temps;
}

void WriteBytes(const std::string& path, const std::string& bytes, bool allow_stdout) {
  if (IsStdout(path) && allow_stdout) return WriteStdout(bytes);
  // stat follows links as open does, also /proc's magic ones (/dev/stdout -> /proc/self/fd/1 -> a pipe).
  if (!IsStdout(path) && IsDeviceOrFifo(TypeOf(path))) return WriteDirect(path, bytes);
  AtomicWrite write(path);
  {
    std::ofstream out(write.temp(), std::ios::binary);
    if (!out) throw IoError("cannot write " + write.temp() + "; is the output directory writable?");
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) throw IoError("failed writing " + write.temp() + " (disk full?)");
  }
  write.Commit();
}

}  // namespace

bool IsStdout(const std::string& path) { return path == "-"; }

std::string TempPathFor(const std::string& path) { return path + ".tmp." + std::to_string(::getpid()); }

std::string FollowSymlinks(const std::string& path) {
  fs::path p(path);
  for (int hops = 0; hops < 40; ++hops) {
    std::error_code ec;
    if (fs::symlink_status(p, ec).type() != fs::file_type::symlink || ec) return p.string();
    const fs::path link = fs::read_symlink(p, ec);
    if (ec) throw IoError("cannot read the symbolic link " + p.string() + ": " + ec.message());
    p = link.is_absolute() ? link : p.parent_path() / link;
  }
  throw IoError(path + ": too many levels of symbolic links");
}

void RemoveStaleTemps(const std::string& path) { GlobalStaleTemps().Remove(fs::path(path)); }

AtomicWrite::AtomicWrite(const std::string& path) : path_(path) {
  if (IsStdout(path)) {
    throw IoError("'-' (standard output) cannot take this output: it is not a single stream; give a file name");
  }
  target_ = FollowSymlinks(path);
  const fs::file_type type = TypeOf(target_);
  RefuseNonFile(path, type);
  if (IsDeviceOrFifo(type)) throw IoError(path + " is a device or FIFO; this output needs a regular file");
  const fs::path parent = fs::path(target_).parent_path();
  if (!parent.empty()) EnsureDirectory(parent.string());
  RemoveStaleTemps(target_);
  temp_ = TempPathFor(target_);
}

AtomicWrite::~AtomicWrite() {
  if (committed_) return;
  std::error_code ec;
  fs::remove(temp_, ec);
}

void AtomicWrite::Commit() {
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec) throw IoError("cannot rename " + temp_ + " to " + target_ + ": " + ec.message());
  committed_ = true;
}

void WriteFileAtomic(const std::string& path, const std::string& bytes) { WriteBytes(path, bytes, false); }

void WriteOutput(const std::string& path, const std::string& bytes) { WriteBytes(path, bytes, true); }

void CheckInputFile(const std::string& path, const std::string& what) {
  const fs::file_type type = TypeOf(path);
  if (type == fs::file_type::not_found) throw IoError(path + ": no such file; expected " + what);
  if (type == fs::file_type::directory) throw IoError(path + " is a directory; expected " + what);
}

void EnsureDirectory(const std::string& dir) {
  if (dir.empty()) return;
  const fs::file_type type = TypeOf(dir);
  if (type == fs::file_type::directory) return;
  if (type != fs::file_type::not_found)
    throw IoError("cannot create directory " + dir + ": it exists and is not a directory");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError("cannot create directory " + dir + ": " + ec.message());
}

std::string ReadFile(const std::string& path) {
  if (TypeOf(path) == fs::file_type::directory) throw IoError(path + " is a directory; expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read " + path + "; does the file exist?");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw IoError("failed reading " + path);
  return ss.str();
}

}  // namespace ppc
