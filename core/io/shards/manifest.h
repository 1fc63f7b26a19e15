// The manifest of a shard directory: DIR/manifest.json lists the finished shards,
//   {"schema_version": 1, "shards": [{"file": "shard_00000.h5", "shard_index": 0, "count": 250,
//    "obj_id": 1, "config_hash": "...", "base_seed": 1}, ...]}
// sorted by shard index, so the same set of shards gives the same bytes whatever the build order.
// Updates are atomic (temporary file + rename) under an exclusive flock on DIR/manifest.json.lock, so
// array jobs finishing at the same time do not lose each other's entries. The lock file is removed
// by its holder before unlocking; waiters re-check that they locked the file the path names (see
// manifest.cc), so nothing is left behind after a run and no two writers ever hold the lock.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ppc {

struct ManifestEntry {
  std::string file;  // file name inside the shard directory
  int shard_index = 0;
  int count = 0;   // samples in the shard
  int obj_id = 0;  // target object of its samples
  std::string config_hash;
  uint64_t base_seed = 0;
};

// The entries of DIR/manifest.json (empty if there is none); IoError if it is malformed.
std::vector<ManifestEntry> ReadManifest(const std::string& dir);

// Adds or replaces (same file name) `entry` in DIR/manifest.json, atomically and under the lock.
void AddToManifest(const std::string& dir, const ManifestEntry& entry);

// What a listing does with a shard that DIR/manifest.json lists but that cannot be used: missing
// from disk, 0 bytes, truncated, random bytes, without `complete`, or of another object. ppc_datagen
// lists a shard only once it is complete, so such a shard was damaged afterwards; training on the
// rest would be a silently smaller data set (kError, ppc_train). A preview may go on (kWarn: one
// `warning:` line per shard with the reason, the contact-sheet tool).
enum class BadShards { kError, kWarn };

// Full paths of the shards that DIR/manifest.json lists, in shard order, each checked (opened as
// ShardReader does); a bad one is an IoError naming it and the reason, or (kWarn) skipped with a
// warning. `obj_id` > 0: DIR is that object's folder, an entry of another object is bad too.
// Shard files in DIR that the manifest does not list (a run killed between its rename and the
// manifest update) are not used, with a `warning:` line each. IoError with a hint if DIR has no
// manifest.json (ppc_datagen writes one folder per object: pass OUT/obj_000001, see ShardDirForObject).
std::vector<std::string> ListCompleteShards(const std::string& dir, BadShards bad = BadShards::kError, int obj_id = 0);

// The shards of object `obj_id` under `dir`, which is either a ppc_datagen --out folder (then
// OUT/obj_XXXXXX is used, checked as ListCompleteShards with `obj_id`) or a shard folder of several
// objects itself (then only the entries with that obj_id, checked). IoError with a hint if neither
// holds a manifest, and for bad shards as ListCompleteShards.
std::vector<std::string> ListCompleteShardsForObject(const std::string& dir,
                                                     int obj_id,
                                                     BadShards bad = BadShards::kError);

// The shard folder of one object under a ppc_datagen --out folder: OUT/obj_XXXXXX (six digits).
std::string ShardDirForObject(const std::string& out_dir, int obj_id);

// The file name of shard `index`: shard_XXXXX.h5 (five digits).
std::string ShardFileName(int shard_index);

}  // namespace ppc
