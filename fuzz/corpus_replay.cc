// ppc_fuzz_replay [CORPUS_ROOT [REGRESSIONS_ROOT]]: feeds every file of CORPUS_ROOT/<target>/
// (default: fuzz/corpus of the source tree) and of REGRESSIONS_ROOT/<target>/ (default:
// fuzz/regressions, the inputs of past findings, which must now be rejected cleanly) to the fuzz
// target's entry point, as the libFuzzer executables do, in a plain (g++, uninstrumented unless
// PPC_SANITIZE) build: the corpora's regression run in the normal suite.
// Exit 1 if any input makes a reader throw something other than IoError / ConfigError, if a folder
// has no target or a target no corpus, or if a target accepted none of its corpus.
#include <algorithm>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz/fuzz_entries.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  const fs::path root = argc > 1 ? fs::path(argv[1]) : fs::path(PPC_FUZZ_SOURCE_DIR) / "corpus";
  const fs::path regressions = argc > 2 ? fs::path(argv[2]) : fs::path(PPC_FUZZ_SOURCE_DIR) / "regressions";
  if (!fs::is_directory(root)) {
    std::cerr << "ppc_fuzz_replay: no corpus folder " << root << "\n";
    return 1;
  }
  int failures = 0;
  for (const fs::path& r : {root, regressions}) {
    if (!fs::is_directory(r)) continue;
    for (const auto& entry : fs::directory_iterator(r)) {
      if (entry.is_directory() && !ppc::fuzz::FindTarget(entry.path().filename().string())) {
        std::cerr << "FAIL " << entry.path() << ": no fuzz target of that name\n";
        ++failures;
      }
    }
  }
  // Past findings: each must be rejected with the reader's own error or accepted, nothing else.
  for (const ppc::fuzz::FuzzTarget& target : ppc::fuzz::Targets()) {
    const fs::path dir = regressions / target.name;
    if (!fs::is_directory(dir)) continue;
    int count = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
      std::ifstream in(entry.path(), std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      ++count;
      try {
        ppc::fuzz::RunOne(target, reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
      } catch (const std::exception& e) {
        std::cerr << "FAIL " << entry.path() << ": " << target.name
                  << " threw something other than IoError / ConfigError: " << e.what() << "\n";
        ++failures;
      }
    }
    std::cout << target.name << ": " << count << " past findings replayed\n";
  }
  for (const ppc::fuzz::FuzzTarget& target : ppc::fuzz::Targets()) {
    const fs::path dir = root / target.name;
    std::vector<fs::path> files;
    if (fs::is_directory(dir)) {
      for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.is_regular_file()) files.push_back(entry.path());
      }
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) {
      std::cerr << "FAIL " << dir << ": no corpus for fuzz target " << target.name << "\n";
      ++failures;
      continue;
    }
    int accepted = 0;
    for (const fs::path& file : files) {
      std::ifstream in(file, std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      try {
        accepted += ppc::fuzz::RunOne(target, reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
      } catch (const std::exception& e) {
        std::cerr << "FAIL " << file << ": " << target.name
                  << " threw something other than IoError / ConfigError: " << e.what() << "\n";
        ++failures;
      }
    }
    // The seeds are valid files: a reader that rejects all of them has changed its format.
    if (accepted == 0) {
      std::cerr << "FAIL " << dir << ": " << target.name << " rejected all " << files.size() << " inputs\n";
      ++failures;
    }
    std::cout << target.name << ": " << files.size() << " inputs, " << accepted << " accepted, "
              << files.size() - accepted << " rejected with a reader error\n";
  }
  std::cout << (failures == 0 ? "ppc_fuzz_replay: all corpora replayed cleanly" : "ppc_fuzz_replay: failures")
            << std::endl;
  return failures == 0 ? 0 : 1;
}
