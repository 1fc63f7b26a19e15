// The fuzzed entry points (docs/testing.md "Fuzzing"): each takes the bytes of one input file, writes
// them where the reader expects a file and calls the reader as ppc's tools call it. A reader's
// documented failure (ppc::IoError or ppc::ConfigError, whose messages name the file and field) is an
// accepted outcome; anything else escaping (another exception, a crash, a sanitizer report, a hang)
// is a finding. Used by the libFuzzer executables (fuzz_main.cc, clang, PPC_FUZZ=ON) and by the
// corpus replay test of the normal suite (corpus_replay.cc, g++).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ppc::fuzz {

struct FuzzTarget {
  const char* name;       // also the corpus folder: fuzz/corpus/<name>/
  const char* extension;  // of the temporary input file (the mesh loader dispatches on it)
  // Reads the input at `path`; returns normally or throws IoError / ConfigError.
  void (*read)(const std::string& path, const std::string& overrides);
};

// Every target, in a fixed order.
const std::vector<FuzzTarget>& Targets();
// The target called `name`; nullptr if there is none.
const FuzzTarget* FindTarget(const std::string& name);

// Feeds one input to `target`. Returns true if the reader accepted it, false if it rejected it with
// an IoError / ConfigError; other exceptions propagate. The yaml_config target takes the bytes up to
// the first NUL as the file and the lines after it as `--set` overrides; the others take all bytes.
bool RunOne(const FuzzTarget& target, const uint8_t* data, size_t size);

}  // namespace ppc::fuzz
