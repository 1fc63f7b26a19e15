#include "core/io/shards/manifest.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "core/io/shards/shard_reader.h"
#include "core/util/errors.h"
#include "core/util/fs.h"
#include "core/util/logging.h"

namespace ppc {
namespace {

std::string ManifestPath(const std::string& dir) { return dir + "/manifest.json"; }

// An exclusive lock on DIR/manifest.json.lock that leaves no file behind. The holder unlinks the
// lock file before releasing it. A waiter that opened the same file before the unlink then wakes
// holding a lock on an inode no longer reachable by name, while a newcomer may create and lock a
// fresh file: so, after flock returns, the waiter checks that the path still names the inode it
// locked (fstat vs stat) and otherwise closes and starts again. Only the holder of the inode the path
// names may touch the manifest, and at most one process can hold that one. A process killed while
// holding leaves the file (its flock is released by the kernel); the next writer locks and removes it.
class DirLock {
 public:
  explicit DirLock(std::string path) : path_(std::move(path)) {
    for (;;) {
      fd_ = ::open(path_.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
      if (fd_ < 0 || ::flock(fd_, LOCK_EX) != 0) {
        if (fd_ >= 0) ::close(fd_);
        throw IoError("cannot lock " + path_ + " (" + std::strerror(errno) + "); is the shard directory writable?");
      }
      struct stat locked {
      }, named{};
      if (::fstat(fd_, &locked) == 0 && ::stat(path_.c_str(), &named) == 0 && locked.st_dev == named.st_dev &&
          locked.st_ino == named.st_ino) {
        return;  // the path names the locked inode: ours
      }
      ::close(fd_);  // unlinked (or replaced) by the previous holder: try again
    }
  }
  ~DirLock() {
    ::unlink(path_.c_str());  // while holding the lock: waiters on this inode will retry
    ::close(fd_);
  }
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace

std::vector<ManifestEntry> ReadManifest(const std::string& dir) {
  const std::string path = ManifestPath(dir);
  std::vector<ManifestEntry> entries;
  if (!std::filesystem::exists(path)) return entries;
  try {
    const nlohmann::json j = nlohmann::json::parse(ReadFile(path));
    for (const auto& s : j.at("shards")) {
      ManifestEntry e;
      e.file = s.at("file").get<std::string>();
      e.shard_index = s.at("shard_index").get<int>();
      e.count = s.at("count").get<int>();
      e.obj_id = s.at("obj_id").get<int>();
      e.config_hash = s.at("config_hash").get<std::string>();
      e.base_seed = s.at("base_seed").get<uint64_t>();
      entries.push_back(e);
    }
  } catch (const nlohmann::json::exception& e) {
    throw IoError(path + ": malformed manifest (" + e.what() + "); delete it and rerun ppc_datagen");
  }
  return entries;
}

void AddToManifest(const std::string& dir, const ManifestEntry& entry) {
  EnsureDirectory(dir);
  DirLock lock(ManifestPath(dir) + ".lock");
  std::vector<ManifestEntry> entries = ReadManifest(dir);
  entries.erase(
      std::remove_if(entries.begin(), entries.end(), [&](const ManifestEntry& e) { return e.file == entry.file; }),
      entries.end());
  entries.push_back(entry);
  std::sort(entries.begin(), entries.end(), [](const ManifestEntry& a, const ManifestEntry& b) {
    return a.shard_index != b.shard_index ? a.shard_index < b.shard_index : a.file < b.file;
  });
  nlohmann::json shards = nlohmann::json::array();
  for (const ManifestEntry& e : entries) {
    shards.push_back({{"file", e.file},
                      {"shard_index", e.shard_index},
                      {"count", e.count},
                      {"obj_id", e.obj_id},
                      {"config_hash", e.config_hash},
                      {"base_seed", e.base_seed}});
  }
  const nlohmann::json j = {{"schema_version", 1}, {"shards", shards}};
  WriteFileAtomic(ManifestPath(dir), j.dump(2) + "\n");
}

namespace {

// Why the shard of `e` at `path` cannot be used ("" if it can): ShardReader's own message.
std::string ShardProblem(const std::string& path, const ManifestEntry& e, int obj_id) {
  if (obj_id > 0 && e.obj_id != obj_id) {
    return "manifest.json lists it as a shard of object " + std::to_string(e.obj_id) + ", not of object " +
           std::to_string(obj_id) + " (a foreign shard)";
  }
  if (!std::filesystem::exists(path)) return "the file is missing";
  if (std::filesystem::is_regular_file(path) && std::filesystem::file_size(path) == 0)
    return "the file is empty (0 bytes)";
  try {
    const ShardReader reader(path);
    if (reader.size() != e.count) {
      return "it holds " + std::to_string(reader.size()) + " samples, manifest.json says " + std::to_string(e.count);
    }
  } catch (const IoError& error) {
    return error.what();
  }
  return "";
}

// Warns about shard files in `dir` that `entries` do not list.
void WarnUnlisted(const std::string& dir, const std::vector<ManifestEntry>& entries) {
  for (const auto& f : std::filesystem::directory_iterator(dir)) {
    const std::string name = f.path().filename().string();
    if (name.rfind("shard_", 0) != 0 || f.path().extension() != ".h5") continue;
    if (std::none_of(entries.begin(), entries.end(), [&](const ManifestEntry& e) { return e.file == name; })) {
      PPC_LOG_WARN(
          "{}/{} is not in manifest.json (its ppc_datagen run did not finish?): not used; rerun ppc_datagen "
          "with the same arguments to list it",
          dir, name);
    }
  }
}

// The usable shards among `entries` (those `take` accepts) of `dir`, bad ones handled as `bad` says.
std::vector<std::string> CheckedShards(const std::string& dir,
                                       const std::vector<ManifestEntry>& entries,
                                       BadShards bad,
                                       int obj_id,
                                       const std::function<bool(const ManifestEntry&)>& take) {
  std::vector<std::string> paths;
  for (const ManifestEntry& e : entries) {
    if (!take(e)) continue;
    const std::string path = dir + "/" + e.file;
    const std::string problem = ShardProblem(path, e, obj_id);
    if (problem.empty()) {
      paths.push_back(path);
    } else if (bad == BadShards::kError) {
      throw IoError(
          path + ": listed in manifest.json but cannot be used: " + problem +
          "; rebuild it (delete it, rerun ppc_datagen with the same arguments) or remove it from manifest.json");
    } else {
      PPC_LOG_WARN("{}: skipped, listed in manifest.json but cannot be used: {}", path, problem);
    }
  }
  WarnUnlisted(dir, entries);
  return paths;
}

}  // namespace

std::vector<std::string> ListCompleteShards(const std::string& dir, BadShards bad, int obj_id) {
  if (!std::filesystem::exists(ManifestPath(dir))) {
    throw IoError("no manifest.json in " + dir +
                  "; is it a shard folder of ppc_datagen (one per object: "
                  "OUT/obj_000001)?");
  }
  return CheckedShards(dir, ReadManifest(dir), bad, obj_id, [](const ManifestEntry&) { return true; });
}

std::vector<std::string> ListCompleteShardsForObject(const std::string& dir, int obj_id, BadShards bad) {
  const std::string sub = ShardDirForObject(dir, obj_id);
  if (std::filesystem::exists(ManifestPath(sub))) return ListCompleteShards(sub, bad, obj_id);
  if (!std::filesystem::exists(ManifestPath(dir))) {
    throw IoError("no shards of object " + std::to_string(obj_id) + " in " + dir + " (neither " + ManifestPath(sub) +
                  " nor " + ManifestPath(dir) + "); run ppc_datagen --obj " + std::to_string(obj_id) + " --out " + dir);
  }
  return CheckedShards(dir, ReadManifest(dir), bad, 0, [obj_id](const ManifestEntry& e) { return e.obj_id == obj_id; });
}

std::string ShardDirForObject(const std::string& out_dir, int obj_id) {
  char name[32];
  std::snprintf(name, sizeof(name), "obj_%06d", obj_id);
  return out_dir + "/" + name;
}

std::string ShardFileName(int shard_index) {
  char name[32];
  std::snprintf(name, sizeof(name), "shard_%05d.h5", shard_index);
  return name;
}

}  // namespace ppc
