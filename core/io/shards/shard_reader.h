// Reads HDF5 shards written by ShardWriter. A shard without the `complete` attribute (an interrupted
// writer) or with another schema version is refused with an IoError. Safe to use from several
// threads (HDF5 calls are serialised by a process-wide mutex).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/io/shards/shard_sample.h"

namespace ppc {

class ShardReader {
 public:
  // Opens `path` and loads the fixed-shape arrays; images are decoded on Read().
  explicit ShardReader(const std::string& path);
  ~ShardReader();
  ShardReader(const ShardReader&) = delete;
  ShardReader& operator=(const ShardReader&) = delete;

  int size() const;
  const ShardHeader& header() const;
  // Sample i (0 <= i < size()), images decoded; IoError naming the file and sample if corrupt.
  ShardSample Read(int i) const;
  // Sample i without decoding the images (rgb, mask, mask_visib left empty).
  ShardSample ReadMeta(int i) const;
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// True if `path` is an HDF5 file with `complete` set (false for a missing or unfinished file).
bool IsCompleteShard(const std::string& path);

}  // namespace ppc
